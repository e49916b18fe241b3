; The PDDL 1.2 ':vars' action part of the IPC-1998 files (mystery, mprime):
; variables the planner chooses like parameters. Optio reads them as further
; parameters after ':parameters', with a warning (a plan names them after the
; parameters). Fast Downward's translator does not read ':vars' (its action
; parser knows ':parameters', ':precondition', ':effect' only); Metric-FF's
; parser (from FF's PDDL 1.2 grammar) accepts ':vars'.
(define (domain vars)
  (:requirements :typing)
  (:types item place)
  (:predicates (at ?i - item ?p - place) (road ?a ?b - place))
  (:action carry
    :parameters (?i - item)
    :vars (?from ?to - place)
    :precondition (and (at ?i ?from) (road ?from ?to))
    :effect (and (not (at ?i ?from)) (at ?i ?to))))
