// An observed change to an atom no action changes (a static atom) reaches the
// next plan: the belief is the whole state. A predicate that the low-to-high
// rules set is ground as fluent facts from the start, so such a change is a
// change of the state and needs no grounding.
// examples/usecases/search.yaml: maybe_in is static; looking in a hall where
// nobody is deletes that hall's maybe_in.
#include <algorithm>

#include <gtest/gtest.h>

#include "executor/planner_source.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;
using optio::executor::testing::atom_of;
using optio::executor::testing::step_trace;
using optio::executor::testing::UseCaseRun;

TEST(StaticAtomsObserved, ThePlanFollowsADeletedStaticAtom) {
    UseCaseRun run("search", "");
    auto source = ReplannerSource::create(run.mission);
    ASSERT_TRUE(source.ok()) << format_diagnostics(source.diagnostics());
    Belief belief(*run.mission.domain, *run.mission.problem);
    const GoalSet goals = problem_goals(*run.mission.problem);
    const auto first = (*source)->plan(belief, goals);
    ASSERT_EQ(first.status, PlanStatus::found);
    EXPECT_EQ(belief.to_string(first.plan.steps.at(1)), "(look_for hall_01 resident07)");
    EXPECT_EQ((*source)->replanner().regroundings(), 0u);

    // Nobody in hall_01: the static (maybe_in resident07 hall_01) is false in the belief.
    ASSERT_TRUE(belief.remove(atom_of(run.mission, "maybe_in", {"resident07", "hall_01"})));
    const auto second = (*source)->plan(belief, goals);
    ASSERT_EQ(second.status, PlanStatus::found);
    EXPECT_EQ((*source)->replanner().regroundings(), 0u) << "maybe_in, set by a rule, is state";
    for (const auto& step : second.plan.steps) {
        EXPECT_EQ(belief.to_string(step).find("hall_01 resident07"), std::string::npos)
            << "the new plan still looks in hall_01: " << belief.to_string(step);
    }
    Belief future = belief;
    for (const auto& step : second.plan.steps) {
        ASSERT_TRUE(future.applicable(step)) << belief.to_string(step);
        future.apply(step);
    }
    EXPECT_TRUE(goal_set_holds(goals, future));

    // The atom added back: the state again, the first plan again.
    ASSERT_TRUE(belief.add(atom_of(run.mission, "maybe_in", {"resident07", "hall_01"})));
    const auto third = (*source)->plan(belief, goals);
    ASSERT_EQ(third.status, PlanStatus::found);
    EXPECT_EQ(third.plan.steps, first.plan.steps);
    EXPECT_EQ((*source)->replanner().regroundings(), 0u);
}

TEST(StaticAtomsObserved, ASearchFoundInTheLastHallDetectsOncePerHallAndReplansOncePerMiss) {
    UseCaseRun run("search", "search-found-in-last-hall.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(result.replans, 2);

    const std::vector<std::string> expected = {
        "(move charging_base hall_01)",
        "observed -(maybe_in resident07 hall_01)",
        "(look_for hall_01 resident07)",
        "divergence: step 2 (call_person hall_01 resident07): (maybe_in resident07 hall_01) does not hold",
        "replan",
        "(move hall_01 hall_02)",
        "observed -(maybe_in resident07 hall_02)",
        "(look_for hall_02 resident07)",
        "divergence: step 2 (call_person hall_02 resident07): (maybe_in resident07 hall_02) does not hold",
        "replan",
        "(move hall_02 hall_03)",
        "(look_for hall_03 resident07)",
        "(call_person hall_03 resident07)",
        "(move hall_03 charging_base)",
    };
    EXPECT_EQ(step_trace(run.events), expected);
    const auto commands = run.commands();
    EXPECT_EQ(std::count(commands.begin(), commands.end(), "detect_person()"), 3) << "one detection per hall";
    EXPECT_TRUE(run.holds("person_called", {"resident07"}));
    EXPECT_FALSE(run.holds("maybe_in", {"resident07", "hall_01"}));
    EXPECT_FALSE(run.holds("maybe_in", {"resident07", "hall_02"}));
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));
}
