(define (domain base)
  (:requirements :typing :negative-preconditions :equality :numeric-fluents :action-costs)
  (:types room robot - object
          a - b
          b - a)
  (:constants base - room)
  (:predicates (at ?r - robot ?x - room)
               (connected ?a ?b - room)
               (clean ?x - room))
  (:functions (battery ?r - robot)
              (total-cost) - number)
  (:action move
    :parameters (?r - robot ?from ?to - room)
    :precondition (and (at ?r ?from) (connected ?from ?to) (not (= ?from ?to)) (>= (battery ?r) 1))
    :effect (and (not (at ?r ?from)) (at ?r ?to)
                 (decrease (battery ?r) 1)
                 (increase (total-cost) 1))))
