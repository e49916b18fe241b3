; An IPC-1998 ':axiom' (a derived predicate): refused where it appears, saying
; derived predicates are not supported yet. (Fast Downward's translator reads
; ':derived' only; Metric-FF refuses derived predicates.)
(define (domain base)
  (:requirements :typing :domain-axioms)
  (:types room)
  (:predicates (open ?x - room) (reachable ?x - room))
  (:axiom
    :vars (?x - room)
    :context (open ?x)
    :implies (reachable ?x))
  (:action noop :parameters () :precondition () :effect ()))
