; A type declared under two parents, and declared twice: accepted with warnings.
; 'area' is a subtype of both 'place' and 'zone' (multiple inheritance): an
; object of type area fits parameters of type place and of type zone.
; The (in-package ...) line and :domain-axioms (IPC-1998) are accepted too.
; Fast Downward's translator (pddl_parser/parsing_functions.py, set_supertypes)
; collects every (type, parent) pair of :types and closes them transitively,
; so 'area' gets both supertypes; it ignores a repeated pair. Metric-FF reads
; a type given under several parents the same way (the issue reports both
; accept this file's pattern; the FD behaviour was read from its source).
(in-package "PDDL")
(define (domain two-parents)
  (:requirements :typing :domain-axioms)
  (:types place zone - object
          area - place
          area - zone
          area - place
          robot)
  (:constants dock - area)
  (:predicates (at ?r - robot ?p - place)
               (lit ?z - zone)
               (link ?a ?b - place))
  (:action go
    :parameters (?r - robot ?from ?to - place)
    :precondition (and (at ?r ?from) (link ?from ?to))
    :effect (and (not (at ?r ?from)) (at ?r ?to)))
  (:action light
    :parameters (?r - robot ?a - area)
    :precondition (at ?r ?a)
    :effect (lit ?a)))
