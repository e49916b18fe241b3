// Shared by the relaxation heuristics: an action split into relaxed units
// (its unconditional part, and one unit per conditional effect). Ground axioms
// are units too, of cost 0 and marked `axiom` (as Fast Downward relaxes them):
// they belong to no operator, so they are never preferred nor counted.
#pragma once

#include <vector>

#include "planner/task.h"

namespace optio::planner::heuristics {

struct RelaxedUnit {
    OperatorId action;  // invalid for an axiom
    bool axiom = false;
    std::vector<FactId> precondition;
    std::vector<const NumericCondition*> numeric_precondition;
    std::vector<FactId> add;
    std::vector<const NumericEffect*> numeric_effects;
    double cost = 1.0;
};

struct RelaxedTask {
    std::vector<RelaxedUnit> units;
    std::vector<std::vector<std::uint32_t>> precondition_of;  // fact -> units
    std::vector<std::vector<std::uint32_t>> achievers;        // fact -> units adding it
    std::vector<std::vector<std::uint32_t>> numeric_writers;  // numeric var -> units changing it
    std::vector<std::uint32_t> no_precondition;               // units with no fact precondition
};

[[nodiscard]] RelaxedTask build_relaxed_task(const GroundTask& task, bool use_costs);

}  // namespace optio::planner::heuristics
