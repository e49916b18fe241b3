// Plan improvement after the search, at any task size: the bounded A* that
// shortens small tasks (planner.cpp) does not scale past a few thousand ground
// actions, this does. Two greedy passes over the plan found, repeated until
// neither changes it:
//  - shortcuts: where one step (a ground action, or a first and second half,
//    task.h) leads from the state before step i to the very state after step
//    j > i, steps i..j replace by it (a detour hall -> base -> hall becomes
//    hall -> hall), and where a state repeats, the loop between is cut;
//  - action elimination (Nakhost and Mueller, 2010): a step is left out with
//    every later step that is then inapplicable, if the rest still reaches the
//    goal.
// Each change makes the plan strictly cheaper (cost-aware tasks) or shorter.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/task.h"

namespace optio::planner {

struct PlanImprovementOptions {
    // Work, at most, over both passes: each successor state computed counts its size (words of
    // the state, numeric values, ground axioms evaluated, plus one). Deterministic, not a clock;
    // about 50 ms.
    std::uint64_t work_budget = 20'000'000;
};

struct PlanImprovementStatistics {
    std::size_t shortcuts = 0;     // runs of steps replaced by one step (or cut, for a loop)
    std::size_t eliminations = 0;  // steps left out (with the steps that then became inapplicable)
    std::uint64_t work = 0;        // as PlanImprovementOptions::work_budget counts it
};

// `plan` reaches `goal` from `initial` on `task`; the result does too and costs no more.
[[nodiscard]] std::vector<OperatorId> improve_plan(const GroundTask& task,
                                                   const SuccessorGenerator& generator, const State& initial,
                                                   const Condition& goal, std::vector<OperatorId> plan,
                                                   const PlanImprovementOptions& options = {},
                                                   PlanImprovementStatistics* statistics = nullptr);

}  // namespace optio::planner
