// Event variables in a run: every report of an event variable reaches the
// low-to-high rules, also a value equal to the last one, so a retry loop sees
// the second refusal. examples/usecases/reminder.yaml with med_confirmed an
// event in the CLARC profile (Variables.csv, column `report`).
#include <algorithm>

#include <gtest/gtest.h>

#include "support.h"

using namespace optio;
using namespace optio::executor;
using optio::executor::testing::UseCaseRun;

TEST(EventVariables, AReminderTheResidentRefusesTwiceEndsWithTheNurseCalled) {
    UseCaseRun run("reminder", "reminder-refuses-twice.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;

    // Both "no" answers reach the rules: two updates, two observed refusals.
    const auto updates = run.all(EventKind::variable_update);
    ASSERT_EQ(updates.size(), 2u);
    for (const auto* update : updates) {
        EXPECT_EQ(update->variable, "med_confirmed");
        EXPECT_EQ(update->value, "false");
    }
    std::vector<std::string> observed;
    for (const auto& event : run.events) {
        if (event.kind == EventKind::facts_changed && event.source == "observation")
            observed.insert(observed.end(), event.values.begin(), event.values.end());
    }
    EXPECT_EQ(observed, (std::vector<std::string>{"(refusals resident01) = 1", "(refusals resident01) = 2"}));

    // Step by step: remind and wait, again after the first "no", the nurse after the second.
    const std::vector<std::string> expected = {
        "(move charging_base room_101)",
        "(remind_medication room_101 resident01)",
        "observed (refusals resident01) = 1",
        "(wait_confirmation room_101 resident01)",
        "divergence: goal (attended resident01) would not hold at the end of the plan",
        "replan",
        "(remind_medication room_101 resident01)",
        "observed (refusals resident01) = 2",
        "(wait_confirmation room_101 resident01)",
        "divergence: goal (attended resident01) would not hold at the end of the plan",
        "replan",
        "(call_nurse room_101 resident01)",
        "(move room_101 charging_base)",
    };
    EXPECT_EQ(optio::executor::testing::step_trace(run.events), expected);
    EXPECT_EQ(result.replans, 2);
    const auto commands = run.commands();
    EXPECT_EQ(std::count(commands.begin(), commands.end(), "call_staff(\"nurse\")"), 1);
    EXPECT_TRUE(run.holds("nurse_called", {"resident01"}));
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));
}

TEST(EventVariables, ALevelVariableDropsTheRepeatedValue) {
    UseCaseRun run("reminder", "reminder-refuses-twice.yaml");
    for (auto& variable : run.mission.catalogue.variables) {
        if (variable.name == "med_confirmed") variable.reporting = rules::Reporting::level;
    }
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    // The second "no" repeats the level's value: nothing fires, the prediction stands.
    EXPECT_EQ(result.replans, 1);
    EXPECT_FALSE(run.holds("nurse_called", {"resident01"}));
}
