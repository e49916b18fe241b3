// Plans as typed values: each step is an action id with object arguments.
// Two text formats: IPC ("(move a b)" per line, ';' comments, "; cost = N")
// and the numbered format of the paper's figures ("0: (MOVE A B)"); also
// FF's output style ("step 0: MOVE A B"). read_plan accepts all three, in any
// case, and "0.000: (move a b) [1.000]" lines of temporal planners.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"

namespace optio::pddl {

struct PlanStep {
    ActionId action;
    std::vector<ObjectId> args;
    SourceSpan span;  // where it was read from, if it was read
    bool operator==(const PlanStep& other) const { return action == other.action && args == other.args; }
};

struct Plan {
    std::vector<PlanStep> steps;
    std::optional<double> cost;  // as stated in the file, or computed by the validator
};

enum class PlanFormat { ipc, numbered, ff };

[[nodiscard]] Result<Plan> read_plan(std::string_view text, const Domain& domain, const Problem& problem,
                                     std::string file = "<plan>");
[[nodiscard]] std::string write_plan(const Plan& plan, const Domain& domain, const Problem& problem,
                                     PlanFormat format = PlanFormat::ipc);
// "(move charging_base hall_announce)"
[[nodiscard]] std::string step_to_string(const PlanStep& step, const Domain& domain, const Problem& problem);

}  // namespace optio::pddl
