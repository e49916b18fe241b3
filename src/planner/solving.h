// Internal to the planner module: the search-and-check steps shared by the
// one-shot planner (planner.cpp) and the replanner (replanner.cpp).
#pragma once

#include <chrono>
#include <memory>
#include <optional>

#include "planner/planner.h"

namespace optio::planner {

using Clock = std::chrono::steady_clock;

// The absolute deadline of a run started at `start`, if the options set a time limit.
[[nodiscard]] std::optional<Clock::time_point> deadline_of(const PlanOptions& options,
                                                           Clock::time_point start);

// Search (with shortening and anytime improvement), self-check on the ground
// task, then the lifted validator; fills `result`. `prepared`, if it serves
// the task and goal, spares the greedy search rebuilding its parts.
void solve(const GroundTask& task, const State& initial, const Condition& goal, const PlanOptions& options,
           std::optional<Clock::time_point> deadline, const pddl::Domain& domain,
           const pddl::Problem& problem, PlanResult& result,
           std::shared_ptr<PreparedSearch> prepared = nullptr);

void fill_task_statistics(const GroundTask& task, PlanStatistics& s);

// The result of a grounding that failed (time limit or bad input).
[[nodiscard]] PlanResult grounding_failure(const Result<GroundTask>& grounded);

}  // namespace optio::planner
