// Ground actions a run stops using, after the robot kept failing them (the
// failure policy in executor.h). They are compiled into the task rather than
// filtered out of plans: each excluded action gets the precondition
// (not (optio_excluded_<action> ?params)) over a fresh predicate no action
// changes, and the excluded bindings are facts of it. Any PDDL planner, the
// embedded one or an external binary, then plans around them, and a plan
// that needs them is honestly "no plan".
#pragma once

#include <memory>
#include <vector>

#include "pddl/ast.h"
#include "pddl/plan.h"

namespace optio::executor {

struct ExcludedTask {
    std::shared_ptr<const pddl::Domain> domain;  // the original predicates keep their ids
    std::vector<pddl::GroundAtom> atoms;         // add these to every initial state planned from
};

// `steps` may repeat or be empty (then the domain is an unchanged copy).
[[nodiscard]] ExcludedTask exclude_ground_actions(const pddl::Domain& domain,
                                                  const std::vector<pddl::PlanStep>& steps);

}  // namespace optio::executor
