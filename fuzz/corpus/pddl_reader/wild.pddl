; IPC looseness (tests/pddl/good/domain_ok_type_two_parents.pddl and problem_ok_object_several_types.pddl).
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
(define (problem two-parents-1)
  (:domain two-parents)
  (:objects hall - place p11 - area p11 - zone dock - area r1 - robot r2 - (either robot area))
  (:init (at r1 dock) (link dock p11) (link p11 hall)
         (not (link hall dock)) (not (lit p11)))
  (:goal (and (lit p11) (at r1 hall))))
