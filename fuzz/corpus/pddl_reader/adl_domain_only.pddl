; Every construct of the supported requirement set, in one small domain:
; type hierarchy, either, constants, negative/disjunctive/quantified
; preconditions, equality, conditional and universal effects, numeric
; fluents with all operators and assignment kinds, and action costs.
(define (domain Social-Robot)
  (:requirements :adl :fluents :action-costs)
  (:types point - object
          charging_base hall - point
          patient person - object)
  (:constants CHARGING_BASE - charging_base)
  (:predicates (robot-at ?p - point)
               (announced ?h - hall)
               (in-hall ?x - (either patient person) ?h - hall)
               (called ?x - patient)
               (busy))
  (:functions (battery) (distance ?a ?b - point) (calls ?x - patient) (total-cost) - number)
  (:action MOVE
    :parameters (?from ?to - point)
    :precondition (and (robot-at ?from) (not (= ?from ?to)) (not (busy))
                       (>= (battery) (* 0.5 (distance ?from ?to))))
    :effect (and (not (robot-at ?from)) (robot-at ?to)
                 (decrease (battery) (/ (distance ?from ?to) 2))
                 (increase (total-cost) (distance ?from ?to))))
  (:action announce
    :parameters (?h - hall)
    :precondition (and (robot-at ?h) (or (not (announced ?h)) (busy)))
    :effect (and (announced ?h)
                 (forall (?x - patient) (when (in-hall ?x ?h) (called ?x)))
                 (increase (total-cost) 1)))
  (:action call-all
    :parameters ()
    :precondition (and (exists (?h - hall) (robot-at ?h))
                       (forall (?x - patient) (imply (called ?x) (< (calls ?x) 3))))
    :effect (and (forall (?x - patient) (when (called ?x) (and (increase (calls ?x) 1) (not (called ?x)))))
                 (scale-up (battery) 1) (scale-down (battery) 1)
                 (assign (total-cost) (+ (total-cost) (- 2 1) -1 (- 1))))))
