// The prepared search: the greedy search's goal-dependent parts (FF heuristic,
// successor generator) built once per task and goal and reused by replans,
// with the same plans as without; ignored when built for another goal;
// rebuilt after a re-grounding.
#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::atom;
using testing::load_fixture;

// The fluent atoms of the initial state.
std::vector<pddl::GroundAtom> at_base(const testing::Loaded& t) {
    Result<GroundTask> g = ground(t.domain, t.problem);
    std::vector<pddl::GroundAtom> atoms;
    for (FactId f : g->initial_facts)
        atoms.push_back(pddl::GroundAtom{g->facts[f.index()].predicate, g->facts[f.index()].args, {}});
    return atoms;
}

GoalSpec to_hall3(const testing::Loaded& t) {
    GoalSpec goal;
    goal.atoms.push_back(atom(t, "robot-at", {"hall3"}));
    goal.negated.push_back(atom(t, "charging", {}));
    return goal;
}

TEST(PreparedSearch, BuiltOncePerGoalAcrossReplans) {
    auto t = load_fixture("videocall");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    PlanResult first = replanner->plan_from(at_base(t), {});
    ASSERT_EQ(first.status, PlanStatus::solved);
    for (int i = 0; i < 3; ++i) {
        PlanResult again = replanner->plan_from(at_base(t), {});
        ASSERT_EQ(again.status, PlanStatus::solved);
        EXPECT_EQ(again.plan->steps, first.plan->steps);
    }
    EXPECT_EQ(replanner->preparations(), 1u);
    ASSERT_EQ(replanner->plan_from(at_base(t), {}, to_hall3(t)).status, PlanStatus::solved);
    ASSERT_EQ(replanner->plan_from(at_base(t), {}, to_hall3(t)).status, PlanStatus::solved);
    EXPECT_EQ(replanner->preparations(), 2u);  // the new goal's, then kept
    PlanResult back = replanner->plan_from(at_base(t), {});
    EXPECT_EQ(back.plan->steps, first.plan->steps);
    EXPECT_EQ(replanner->preparations(), 3u);  // only the last goal's parts are kept
}

TEST(PreparedSearch, RebuiltAfterARegrounding) {
    auto t = load_fixture("videocall");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    ASSERT_EQ(replanner->plan_from(at_base(t), {}).status, PlanStatus::solved);
    // Maria walked to hall3 on her own: outside the universe, so a new task.
    std::vector<pddl::GroundAtom> atoms = at_base(t);
    atoms.push_back(atom(t, "patient-at", {"maria", "hall3"}));
    PlanResult r = replanner->plan_from(atoms, {});
    ASSERT_EQ(r.status, PlanStatus::solved);
    EXPECT_EQ(replanner->regroundings(), 1u);
    EXPECT_EQ(replanner->preparations(), 2u);
    // The same plan as a replanner that never planned on the old task.
    Result<Replanner> fresh = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(fresh.ok());
    EXPECT_EQ(fresh->plan_from(atoms, {}).plan->steps, r.plan->steps);
}

TEST(PreparedSearch, TheSameSearchWithOrWithoutAndIgnoredForAnotherGoal) {
    testing::GroundedTask t = testing::ground_task(testing::load(
        testing::benchmark("depots", "domain.pddl"), testing::benchmark("depots", "instance-7.pddl")));
    const State initial = initial_state(t.ground);
    SearchOptions plain;
    plain.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    const SearchResult without = run_search(t.ground, initial, t.ground.goal, plain);
    ASSERT_EQ(without.outcome, SearchOutcome::solved);

    SearchOptions reused = plain;
    reused.prepared = std::make_shared<PreparedSearch>(t.ground, t.ground.goal);
    ASSERT_TRUE(reused.prepared->serves(t.ground, t.ground.goal));
    for (int i = 0; i < 2; ++i) {  // the heuristic keeps nothing from one search to the next
        const SearchResult with = run_search(t.ground, initial, t.ground.goal, reused);
        EXPECT_EQ(with.plan, without.plan);
        EXPECT_EQ(with.statistics.expansions, without.statistics.expansions);
    }

    Condition other = t.ground.goal;
    other.positive.pop_back();
    SearchOptions wrong = plain;
    wrong.prepared = std::make_shared<PreparedSearch>(t.ground, other);
    EXPECT_FALSE(wrong.prepared->serves(t.ground, t.ground.goal));
    const SearchResult ignored = run_search(t.ground, initial, t.ground.goal, wrong);
    EXPECT_EQ(ignored.plan, without.plan);
    EXPECT_EQ(ignored.statistics.expansions, without.statistics.expansions);
}

}  // namespace
}  // namespace optio::planner
