; A cycle through a second parent (a - b, b - a) is an error, as any cycle.
(define (domain base)
  (:requirements :typing)
  (:types a - object a - b b - a)
  (:predicates (p ?x - a))
  (:action noop :parameters () :precondition () :effect ()))
