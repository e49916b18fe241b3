// Plan validator on the lifted model, independent of any planner: checks each
// step's applicability (numeric conditions, conditional effects included),
// the goal at the end, and computes the plan's cost (metric, else length).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "pddl/ast.h"
#include "pddl/plan.h"

namespace optio::pddl {

struct ValidationReport {
    bool valid = false;
    std::optional<std::size_t> failed_step;  // 0-based index of the first inapplicable step
    std::string reason;                      // which precondition or goal failed, in PDDL text
    double cost = 0.0;                       // metric value if the problem has one, else plan length
    DiagnosticList diagnostics;  // code "plan.precondition-unsatisfied", "plan.goal-unsatisfied", ...
};

[[nodiscard]] ValidationReport validate_plan(const Domain& domain, const Problem& problem, const Plan& plan);

}  // namespace optio::pddl
