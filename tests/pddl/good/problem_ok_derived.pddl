; For domain_ok_derived.pddl: switching a lights b through the door, then c
; lights d. plan_ok_derived.plan is that plan.
(define (problem lights-1)
  (:domain lights)
  (:objects a b c d - room)
  (:init (door a b) (door c d))
  (:goal (all-lit)))
