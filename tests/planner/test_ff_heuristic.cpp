// The FF heuristic: on propositional tasks, relaxed plans through h_add best
// supporters (Fast Downward's hFF); on numeric tasks, Metric-FF's planning graph.
#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "planner/heuristic.h"
#include "support.h"

namespace optio::planner {
namespace {

using Task = testing::GroundedTask;
using testing::ground_task;

std::string action_name(const Task& t, OperatorId op) {
    const GroundAction& a = t.ground.actions[op.index()];
    std::string out = t.loaded.domain.action(a.schema).name;
    for (pddl::ObjectId o : a.args) out += " " + t.loaded.problem.object(o).name;
    return out;
}

TEST(FfHeuristic, RelaxedPlanAndPreferredOperatorsOfATower) {
    const Task t = ground_task(testing::load_fixture("blocks"));
    auto h = make_heuristic(HeuristicKind::ff, t.ground, t.ground.goal, false);
    std::vector<OperatorId> preferred;
    // pick-up a, stack a b, pick-up b, stack b c.
    EXPECT_EQ(h->evaluate(initial_state(t.ground), &preferred), 4.0);
    std::vector<std::string> names;
    for (OperatorId op : preferred) names.push_back(action_name(t, op));
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"pick-up a", "pick-up b"}));
}

TEST(FfHeuristic, GoalStatesAreZeroAndRelaxedUnreachableGoalsDeadEnds) {
    const Task t = ground_task(testing::load_fixture("blocks"));
    auto h = make_heuristic(HeuristicKind::ff, t.ground, t.ground.goal, false);
    State goal = initial_state(t.ground);
    for (std::size_t f = 0; f < t.ground.fact_count(); ++f) goal.clear(FactId(f));
    for (FactId f : t.ground.goal.positive) goal.set(f);
    EXPECT_EQ(h->evaluate(goal, nullptr), 0.0);
    // Nothing to pick up and the hand is busy: no goal is reachable even relaxed.
    State stuck = goal;
    for (std::size_t f = 0; f < t.ground.fact_count(); ++f) stuck.clear(FactId(f));
    EXPECT_EQ(h->evaluate(stuck, nullptr), Heuristic::DEAD_END);
}

TEST(FfHeuristic, GuidesGreedySearchThroughALargeBlocksworld) {
    // Regression: with FF's layer-by-layer relaxed plans, lama-first style
    // search ran out of 60 s on blocksworld instance-50 (1.4 million
    // expansions); with h_add supporters and reasonable orderings it needs
    // about 2,300 (19,000 before natural orderings fed the reasonable ones).
    // The bound is on expansions, so it does not depend on the machine.
    const Task t = ground_task(testing::load(testing::benchmark("blocksworld", "domain.pddl"),
                                             testing::benchmark("blocksworld", "instance-50.pddl")));
    SearchOptions options;
    options.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    SearchResult r = run_search(t.ground, initial_state(t.ground), t.ground.goal, options);
    ASSERT_EQ(r.outcome, SearchOutcome::solved);
    EXPECT_LT(r.statistics.expansions, 10000u);
    EXPECT_TRUE(testing::plan_is_valid(t.loaded, to_plan(t.ground, r.plan)));
}

}  // namespace
}  // namespace optio::planner
