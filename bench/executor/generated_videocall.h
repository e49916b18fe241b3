// The videocall of the paper generated at any size (halls, patients), for the
// executor benchmarks: domain, problem and rules as text.
#pragma once

#include <sstream>
#include <string>

namespace optio::bench {

// A videocall domain like the paper's, generated at any size.
inline std::string generated_domain() {
    return R"P((define (domain videocall-generated)
  (:requirements :strips :typing :negative-preconditions :universal-preconditions)
  (:types point patient)
  (:constants charging_base hall_call - point)
  (:predicates (robot_at ?p - point) (in_hall ?x - patient ?p - point) (current_patient ?x - patient)
               (called ?x - patient) (detected ?x - patient) (identified ?x - patient) (in_call ?x - patient)
               (attended ?x - patient) (call_cancelled ?x - patient))
  (:action move :parameters (?point1 ?point2 - point)
    :precondition (and (robot_at ?point1) (forall (?x - patient) (not (call_cancelled ?x))))
    :effect (and (not (robot_at ?point1)) (robot_at ?point2)))
  (:action call_patient :parameters (?point1 - point ?patient1 - patient)
    :precondition (and (robot_at ?point1) (in_hall ?patient1 ?point1) (current_patient ?patient1)
                       (forall (?x - patient) (not (call_cancelled ?x))))
    :effect (called ?patient1))
  (:action detect_patient :parameters (?patient1 - patient)
    :precondition (and (robot_at hall_call) (called ?patient1) (forall (?x - patient) (not (call_cancelled ?x))))
    :effect (detected ?patient1))
  (:action identify_patient :parameters (?patient1 - patient)
    :precondition (and (detected ?patient1) (forall (?x - patient) (not (call_cancelled ?x))))
    :effect (identified ?patient1))
  (:action start_videocall :parameters (?patient1 - patient)
    :precondition (and (identified ?patient1) (forall (?x - patient) (not (call_cancelled ?x))))
    :effect (in_call ?patient1))
  (:action finish_videocall :parameters (?patient1 - patient)
    :precondition (and (in_call ?patient1) (forall (?x - patient) (not (call_cancelled ?x))))
    :effect (and (not (in_call ?patient1)) (attended ?patient1)))
  (:action cancel_call :parameters (?patient1 - patient)
    :precondition (call_cancelled ?patient1)
    :effect (and (not (call_cancelled ?patient1)) (attended ?patient1) (not (called ?patient1))
                 (not (detected ?patient1)) (not (identified ?patient1)))))
)P";
}

inline std::string generated_problem(int halls, int patients) {
    std::ostringstream out;
    out << "(define (problem call-large) (:domain videocall-generated)\n  (:objects";
    for (int h = 0; h < halls; ++h) out << " hall" << h;
    out << " - point\n   ";
    for (int p = 0; p < patients; ++p) out << " patient" << p;
    out << " - patient)\n  (:init (robot_at charging_base) (current_patient patient" << patients / 2 << ")";
    for (int p = 0; p < patients; ++p) out << " (in_hall patient" << p << " hall" << (p * 7) % halls << ")";
    out << ")\n  (:goal (and (attended patient" << patients / 2 << ") (robot_at charging_base))))\n";
    return out.str();
}

inline const char* const GENERATED_RULES = R"R(High: move(point1, point2)
Lows: print("MOVE TO " + $point2)
        move($point2)
High: call_patient(point1, patient1)
Lows: say("call_patient")
High: detect_patient(patient1)
Lows: detect_person()
High: identify_patient(patient1)
Lows: identify_person($patient1)
High: start_videocall(patient1)
Lows: start_videocall($patient1)
High: finish_videocall(patient1)
Lows: finish_videocall()
High: cancel_call(patient1)
Lows: say("call_cancelled")
If: $call_cancelled is true
    add(call_cancelled $patient, state_pddl)
)R";

}  // namespace optio::bench
