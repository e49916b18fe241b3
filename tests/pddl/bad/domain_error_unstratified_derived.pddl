; (p) holds if (q) does not, (q) if (p) does not: a cycle through negation.
(define (domain base)
  (:requirements :strips :negative-preconditions :derived-predicates)
  (:predicates (p) (q))
  (:derived (p) (not (q)))
  (:derived (q) (not (p)))
  (:action noop :parameters () :precondition () :effect ()))
