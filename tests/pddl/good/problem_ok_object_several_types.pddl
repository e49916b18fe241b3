; Objects as IPC files write them, for domain_ok_type_two_parents.pddl:
;  - 'p11' is listed under two types (it has both): FD's current translator
;    refuses duplicate objects ("Found the following duplicate objects");
;    Metric-FF and older translators accept the pattern (as reported in the
;    issue). Optio warns and gives the object every type.
;  - 'dock' repeats a constant of the domain (IPC-2006 pathways does this):
;    it is that constant, with a warning.
;  - 'r2' is of type (either robot area).
;  - (not (lit p11)) in :init: FD's translator checks it against the positive
;    facts and drops it (closed world); Optio warns and drops it.
(in-package "PDDL")
(define (problem two-parents-1)
  (:domain two-parents)
  (:objects hall - place p11 - area p11 - zone dock - area r1 - robot r2 - (either robot area))
  (:init (at r1 dock) (link dock p11) (link p11 hall)
         (not (link hall dock)) (not (lit p11)))
  (:goal (and (lit p11) (at r1 hall))))
