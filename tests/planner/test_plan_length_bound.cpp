// h^2's layered lower bound on plan length (mutexes.h: plan_length_bound), and
// the shortening it spares: a greedy plan as short as the bound is returned
// without the bounded A* (the same plan), a longer one is still shortened.
#include <gtest/gtest.h>

#include "planner/mutexes.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::ground_task;
using testing::load_fixture;

TEST(PlanLengthBound, CountsTheStepsAPlanNeedsBesideThePairsItMustUndo) {
    // From the base: move, look, call, and move back. The delete relaxation
    // says 3 (the robot is at the base already); pairs of facts see the way back.
    const auto g = ground_task(load_fixture("search"));
    const State s = initial_state(g.ground);
    EXPECT_EQ(plan_length_bound(g.ground, mutex_units(g.ground), s, g.ground.goal.positive, 10), 4u);
    EXPECT_EQ(plan_length_bound(g.ground, mutex_units(g.ground), s, g.ground.goal.positive, 3), 3u)
        << "counted up to the limit";
}

TEST(PlanLengthBound, UnreachableGoalPairsGiveTheLimit) {
    // The robot at two places at once: each fact is reachable, the pair never.
    const auto g = ground_task(load_fixture("search"));
    const State s = initial_state(g.ground);
    const auto robot_at = *g.loaded.domain.find_predicate("robot_at");
    const auto at_base = g.ground.find_fact(robot_at, {*g.loaded.problem.find_object("base")});
    const auto at_hall1 = g.ground.find_fact(robot_at, {*g.loaded.problem.find_object("hall1")});
    ASSERT_TRUE(at_base && at_hall1);
    EXPECT_EQ(plan_length_bound(g.ground, mutex_units(g.ground), s, {*at_base, *at_hall1}, 7), 7u);
}

TEST(PlanLengthBound, TooMuchWorkGivesNoInformation) {
    const auto g = ground_task(load_fixture("search"));
    const State s = initial_state(g.ground);
    EXPECT_EQ(plan_length_bound(g.ground, mutex_units(g.ground), s, g.ground.goal.positive, 10, 10), 0u);
}

// The fixture planned without shortening, then with it.
std::pair<PlanResult, PlanResult> greedy_and_shortened(const std::string& fixture) {
    const auto t = load_fixture(fixture);
    EmbeddedPlanner planner;
    PlanOptions plain;
    plain.shorten_small_tasks = false;
    plain.improve_plans = false;  // the plan as the greedy search found it
    return {planner.plan(t.domain, t.problem, plain), planner.plan(t.domain, t.problem, PlanOptions{})};
}

TEST(PlanLengthBound, AShortestGreedyPlanIsNotSearchedAgain) {
    const auto [greedy, shortened] = greedy_and_shortened("search");
    ASSERT_EQ(greedy.status, PlanStatus::solved);
    ASSERT_EQ(shortened.status, PlanStatus::solved);
    ASSERT_EQ(greedy.plan->steps.size(), 4u);
    EXPECT_EQ(shortened.plan->steps, greedy.plan->steps);
    EXPECT_EQ(shortened.statistics.expansions, greedy.statistics.expansions) << "no A* expansions";
}

TEST(PlanLengthBound, ALongerGreedyPlanIsStillShortened) {
    // docs: the compiled videocall, where greedy search detours through the base (10 steps, not 9).
    const auto [greedy, shortened] = greedy_and_shortened("detour");
    ASSERT_TRUE(greedy.plan && shortened.plan);
    EXPECT_EQ(greedy.plan->steps.size(), 10u);
    EXPECT_EQ(shortened.plan->steps.size(), 9u);
}

}  // namespace
}  // namespace optio::planner
