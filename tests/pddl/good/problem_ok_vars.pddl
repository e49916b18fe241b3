; For domain_ok_vars.pddl: the plan is (carry box a b) (carry box b c).
(define (problem vars-1)
  (:domain vars)
  (:objects box - item a b c - place)
  (:init (at box a) (road a b) (road b c))
  (:goal (at box c)))
