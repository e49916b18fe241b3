// Use case validation: every name resolves, arities and types fit, edges agree
// with the states they join. Needs no robot (rules against the robot are
// checked by the compiler, which has the profile). Each diagnostic is located
// at the YAML element and names its id.
//
// Errors: usecase.duplicate-id, usecase.reserved-name, usecase.unknown-type,
// usecase.type-cycle, usecase.unknown-object, usecase.unknown-predicate,
// usecase.unknown-function, usecase.wrong-arity, usecase.wrong-argument-type,
// usecase.unknown-state, usecase.unknown-edge, usecase.contradicting-change,
// usecase.event-never-cleared, usecase.no-checkpoint, usecase.unknown-event-predicate.
// Warnings: usecase.no-problem, usecase.empty-state,
// usecase.no-change, usecase.rule-unknown-action.
#pragma once

#include "core/diagnostic.h"
#include "usecase/use_case.h"

namespace optio::usecase {

[[nodiscard]] DiagnosticList validate(const UseCase& use_case);

// The changes an edge stands for: its own when given, otherwise the
// difference between its target and source states (facts of the target not
// in the source are added; facts of the source that the target negates are
// deleted; a negated target fact that the source holds is deleted).
struct Changes {
    std::vector<Fact> add;
    std::vector<Fact> del;
    std::vector<NumericChange> numeric;
};
[[nodiscard]] Changes effective_changes(const UseCase& use_case, const Edge& edge);

}  // namespace optio::usecase
