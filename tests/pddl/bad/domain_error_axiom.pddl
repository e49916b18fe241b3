; An IPC-1998 ':axiom' (the PDDL 1.2 form of a derived predicate): refused
; where it appears, naming ':derived' as the form to write. (Fast Downward's
; translator reads ':derived' only.)
(define (domain base)
  (:requirements :typing :domain-axioms)
  (:types room)
  (:predicates (open ?x - room) (reachable ?x - room))
  (:axiom
    :vars (?x - room)
    :context (open ?x)
    :implies (reachable ?x))
  (:action noop :parameters () :precondition () :effect ()))
