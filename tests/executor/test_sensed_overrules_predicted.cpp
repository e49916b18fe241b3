// The world as observed wins over the action's prediction: a fact or function
// the robot's values set while an action runs (between its first command and
// its completion) is not overwritten by that action's predicted effect.
// examples/usecases/reminder.yaml: wait_confirmation predicts (attended ?r);
// the answer "no" (med_confirmed = false) deletes it.
#include <algorithm>

#include <gtest/gtest.h>

#include "executor/trace_jsonl.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;
using optio::executor::testing::atom_of;
using optio::executor::testing::UseCaseRun;

namespace {

std::vector<std::string> actions_done(const UseCaseRun& run) {
    std::vector<std::string> out;
    for (const auto* event : run.all(EventKind::action_done)) out.push_back(event->action);
    return out;
}

}  // namespace

TEST(SensedOverrulesPredicted, BeliefSkipsThePredictedEffectOnASensedAtom) {
    UseCaseRun run("reminder", "");
    Belief belief(*run.mission.domain, *run.mission.problem);
    const auto reminded = atom_of(run.mission, "reminded", {"resident01"});
    const auto attended = atom_of(run.mission, "attended", {"resident01"});
    belief.add(reminded);
    const pddl::PlanStep wait{
        *run.mission.domain->find_action("wait_confirmation"),
        {*run.mission.problem->find_object("room_101"), *run.mission.problem->find_object("resident01")},
        {}};
    Sensed sensed;
    sensed.note(attended);
    const auto changes = belief.apply(wait, sensed);
    EXPECT_FALSE(belief.holds(attended)) << "the predicted (attended resident01) overwrote the sensed value";
    EXPECT_FALSE(belief.holds(reminded)) << "an effect on an atom nobody sensed still applies";
    ASSERT_EQ(changes.overruled.size(), 1u);
    EXPECT_EQ(belief.to_string(changes.overruled.front()), "(attended resident01)");
    EXPECT_TRUE(changes.added.empty());
    ASSERT_EQ(changes.deleted.size(), 1u);

    Belief predicted(*run.mission.domain, *run.mission.problem);
    predicted.add(reminded);
    predicted.apply(wait);
    EXPECT_TRUE(predicted.holds(attended)) << "without a sensed value the prediction applies";
}

TEST(SensedOverrulesPredicted, ARefusalDuringTheActionDivergesAndReplans) {
    UseCaseRun run("reminder", "reminder-refuses-once.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(result.replans, 1);

    // The first answer, "no", arrives while ask_confirmation runs ...
    const auto* refusal = run.first(EventKind::variable_update);
    ASSERT_NE(refusal, nullptr);
    EXPECT_EQ(refusal->variable, "med_confirmed");
    EXPECT_EQ(refusal->value, "false");
    // ... so wait_confirmation's completion does not make the resident attended,
    const RunEvent* effects = nullptr;
    for (const auto& event : run.events) {
        if (event.kind == EventKind::facts_changed && event.source == "action" &&
            event.action == "(wait_confirmation room_101 resident01)") {
            effects = &event;
            break;
        }
    }
    ASSERT_NE(effects, nullptr);
    EXPECT_EQ(std::count(effects->added.begin(), effects->added.end(), "(attended resident01)"), 0);
    EXPECT_EQ(effects->overruled, std::vector<std::string>{"(attended resident01)"});
    EXPECT_NE(event_to_json(*effects).find(R"J("overruled":["(attended resident01)"])J"), std::string::npos)
        << event_to_json(*effects);
    EXPECT_NE(effects->message.find("(sensed -(attended resident01) overrules the prediction)"),
              std::string::npos)
        << effects->message;
    // ... the rest of the plan no longer reaches the goal: divergence, naming the sensed fact,
    const auto* divergence = run.first(EventKind::divergence);
    ASSERT_NE(divergence, nullptr);
    EXPECT_NE(divergence->reason.find("(attended resident01)"), std::string::npos) << divergence->reason;
    EXPECT_EQ(divergence->deleted, std::vector<std::string>{"(attended resident01)"});
    EXPECT_EQ(divergence->values, std::vector<std::string>{"(refusals resident01) = 1"});
    // ... and the new plan reminds again.
    const auto* replan = run.first(EventKind::replan);
    ASSERT_NE(replan, nullptr);
    ASSERT_GE(replan->plan.size(), 2u);
    EXPECT_EQ(replan->plan[0], "(remind_medication room_101 resident01)");
    EXPECT_EQ(replan->plan[1], "(wait_confirmation room_101 resident01)");

    const std::vector<std::string> expected = {
        "(move charging_base room_101)",           "(remind_medication room_101 resident01)",
        "(wait_confirmation room_101 resident01)", "(remind_medication room_101 resident01)",
        "(wait_confirmation room_101 resident01)", "(move room_101 charging_base)",
    };
    EXPECT_EQ(actions_done(run), expected);
    const auto commands = run.commands();
    EXPECT_EQ(std::count(commands.begin(), commands.end(), "call_staff(\"nurse\")"), 0);
    EXPECT_TRUE(run.holds("attended", {"resident01"}));
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));
}

TEST(SensedOverrulesPredicted, ASensedFunctionKeepsItsValue) {
    const auto mission = optio::executor::testing::fixture_mission("announcer");
    Belief belief(*mission.domain, *mission.problem);
    const auto battery = *mission.domain->find_function("battery_level");
    const pddl::PlanStep move{
        *mission.domain->find_action("move"),
        {*mission.problem->find_object("charging_base"), *mission.problem->find_object("hall_announce")},
        {}};
    // The robot reports 42 % while it moves; the move predicts 5 % less than before.
    belief.set(battery, {}, 42.0);
    Sensed sensed;
    sensed.note(battery, {});
    const auto changes = belief.apply(move, sensed);
    EXPECT_EQ(belief.value(battery, {}), 42.0);
    ASSERT_EQ(changes.overruled_values.size(), 1u);
    EXPECT_EQ(belief.to_string(changes.overruled_values.front()), "(battery_level) = 37");
    EXPECT_TRUE(changes.fluents.empty());
    EXPECT_EQ(changes.added.size(), 1u) << "the move's other effects apply";

    Belief predicted(*mission.domain, *mission.problem);
    predicted.set(battery, {}, 42.0);
    predicted.apply(move);
    EXPECT_EQ(predicted.value(battery, {}), 37.0);
}
