#include <chrono>

#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

TEST(Limits, TimeLimitStopsSearch) {
    // visitall-1 takes far longer than 0.3 s with A* (more than 15 s).
    auto t = testing::load(testing::benchmark("visitall-sat11", "domain.pddl"),
                           testing::benchmark("visitall-sat11", "instance-1.pddl"));
    PlanOptions options;
    options.algorithm = SearchAlgorithm::astar;
    options.time_limit_seconds = 0.3;
    const auto start = std::chrono::steady_clock::now();
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, PlanStatus::time_limit);
    EXPECT_FALSE(r.plan);
    EXPECT_LT(elapsed, 5.0);  // generous: limits are checked every few expansions
}

TEST(Limits, TimeLimitStopsHillClimbingThatKeepsImproving) {
    // Regression: every climb of EHC started a fresh search space whose limit
    // counter checked the clock only every 128 expansions, so climbs that
    // improve at once never looked at it (a 20 s limit on satellite-numeric
    // instance-17 ran 34 s). Here every step improves and the deadline has passed.
    const testing::GroundedTask t = testing::ground_task(testing::load_fixture("chain"));
    SearchOptions options;
    options.algorithm = SearchAlgorithm::ehc;
    options.deadline = std::chrono::steady_clock::now();
    const SearchResult r = run_search(t.ground, initial_state(t.ground), t.ground.goal, options);
    EXPECT_EQ(r.outcome, SearchOutcome::time_limit);
    EXPECT_LE(r.statistics.evaluations, 1u);
    // Without a limit the same walk succeeds.
    options.deadline.reset();
    EXPECT_EQ(run_search(t.ground, initial_state(t.ground), t.ground.goal, options).outcome,
              SearchOutcome::solved);
}

TEST(Limits, MemoryLimitStopsSearch) {
    auto t = testing::load(testing::benchmark("visitall-sat11", "domain.pddl"),
                           testing::benchmark("visitall-sat11", "instance-1.pddl"));
    PlanOptions options;
    options.algorithm = SearchAlgorithm::astar;
    options.memory_limit_mb = 1;  // any process is bigger than this
    options.time_limit_seconds = 30;
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    EXPECT_EQ(r.status, PlanStatus::memory_limit);
}

}  // namespace
}  // namespace optio::planner
