; Derived predicates (PDDL 2.2 ':derived'): light spreads through open doors
; (a positive recursion), 'dark' and 'all-lit' use 'lit' negatively (under
; 'not' and 'forall'), so they sit in a higher stratum. Fast Downward's
; translator reads ':derived' the same way (axioms, evaluated by layer);
; Metric-FF does not support derived predicates.
(define (domain lights)
  (:requirements :typing :negative-preconditions :universal-preconditions :existential-preconditions
                 :derived-predicates)
  (:types room)
  (:predicates (on ?r - room) (door ?a ?b - room) (lit ?r - room) (dark ?r - room) (all-lit))
  (:derived (lit ?r - room) (on ?r))
  (:derived (lit ?r - room) (exists (?s - room) (and (door ?s ?r) (lit ?s))))
  (:derived (dark ?r - room) (not (lit ?r)))
  (:action switch
    :parameters (?r - room)
    :precondition (dark ?r)
    :effect (on ?r))
  (:derived (all-lit) (forall (?r - room) (lit ?r))))
