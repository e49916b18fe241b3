// Grounding: lifted pddl::Domain + pddl::Problem -> planner::GroundTask.
//
// Relaxed reachability, Datalog style: a fact queue seeded with the initial
// fluent facts; each fact popped triggers only the action schemas that have a
// positive precondition atom on its predicate, and the remaining precondition
// atoms are joined against an index by (predicate, argument position, object),
// so work is proportional to the instantiations found, not to objects^arity.
// Static predicates and functions (never changed by an effect) are folded
// away. After the fixpoint every reached instance is brought to ground form:
// preconditions in disjunctive normal form (quantifiers expanded over typed
// objects; one ground action per alternative), conditional effects kept as
// ground conditional effects, numeric expressions as linear expressions over
// the relevant numeric variables (products become constant once static
// functions are folded, as in Metric-FF; a product of two changing variables
// is reported as planner.nonlinear-expression).
#pragma once

#include <chrono>
#include <optional>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"
#include "planner/task.h"

namespace optio::planner {

struct GroundingOptions {
    std::optional<std::chrono::steady_clock::time_point> deadline;  // gives planner.time-limit
    // A condition whose DNF could exceed this many alternatives has its larger parts compiled to
    // derived predicates (condition_axioms.h) instead of being split.
    std::size_t max_dnf_before_axioms = 256;
    // Resource guard, above the former: never reached unless max_dnf_before_axioms is raised.
    std::size_t max_dnf_alternatives = 4096;
    // Predicates that no action changes but that are ground as fluent facts
    // anyway (not folded away): the replanner's observed static predicates,
    // whose atoms the world changes. Marked in GroundingIndex::promoted_predicate.
    std::vector<pddl::PredicateId> fluent_predicates;
    // A schema whose precondition leaves parameters unread (move ?from ?to: ?to) is ground in two
    // halves (task.h, ActionPart) when those parameters have at least this many bindings: N + N
    // ground actions instead of N * N. 0: never.
    std::size_t split_free_parameters = 64;
};

// Derived predicates (the domain's axioms, and those made for large conditions) become
// GroundTask::axioms, evaluated in every state (axioms.h).
// Diagnostics: planner.time-limit, planner.nonlinear-expression, planner.unstratified-axioms,
// planner.condition-too-deep, planner.dnf-too-large (resource guard), planner.unsupported.
[[nodiscard]] Result<GroundTask> ground(const pddl::Domain& domain, const pddl::Problem& problem,
                                        const GroundingOptions& options = {});

}  // namespace optio::planner
