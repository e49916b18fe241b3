// Robot values that do not fit (issue 17) are refused, reported, not stored:
// an integer variable given a number beyond 64 bits, and a value over the
// 64 KiB limit of robot::MAX_VARIABLE_VALUE_BYTES (5 MB used to make a 10 MB
// trace).
#include <algorithm>

#include <gtest/gtest.h>

#include "fixture_run.h"

using namespace optio;
using namespace optio::executor;
using namespace optio::executor::testing;

TEST(RobotValues, AnIntegerBeyondSixtyFourBitsIsRefusedNotStored) {
    FixtureRun run(
        "events:\n  - when: {after: playSound}\n    set: {battery_level: \"99999999999999999999999\"}\n");
    const auto result = run.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    const auto refused = run.of(EventKind::malformed_message);
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_EQ(refused[0]->reason, "rules.value-type-mismatch");
    EXPECT_EQ(refused[0]->variable, "battery_level");
    // The belief ends as in a run without the value: it was not used.
    FixtureRun baseline("");
    ASSERT_EQ(baseline.execution.run().status, RunStatus::goals_reached);
    const auto battery = *run.mission.domain->find_function("battery_level");
    EXPECT_EQ(run.execution.belief().value(battery, {}), baseline.execution.belief().value(battery, {}));
}

TEST(RobotValues, AValueOverTheSizeLimitIsRefusedAndReportedClipped) {
    const std::string huge(robot::MAX_VARIABLE_VALUE_BYTES + 1, 'x');
    FixtureRun run("events:\n  - when: {after: playSound}\n    set: {current_location: " + huge + "}\n");
    const auto result = run.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    for (const auto* update : run.of(EventKind::variable_update))
        EXPECT_NE(update->variable, "current_location") << "an oversized value reached the executor";
    const auto refused = run.of(EventKind::malformed_message);
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_NE(refused[0]->reason.find("[robot.value-too-large]"), std::string::npos) << refused[0]->reason;
    std::size_t largest = 0;
    for (const auto& event : run.events)
        largest = std::max({largest, event.value.size(), event.message.size(), event.reason.size()});
    EXPECT_LT(largest, 1024u);
}

TEST(RobotValues, AValueAtTheLimitIsAccepted) {
    const std::string full(robot::MAX_VARIABLE_VALUE_BYTES, 'x');
    FixtureRun run("events:\n  - when: {after: playSound}\n    set: {current_location: " + full + "}\n");
    const auto result = run.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_TRUE(run.of(EventKind::malformed_message).empty());
}

TEST(RobotValues, AnInjectedValueOverTheLimitIsRefusedToo) {
    // The studio's event injection goes through Execution::inject, not a robot link.
    FixtureRun run("");
    run.execution.inject({"current_location", std::string(robot::MAX_VARIABLE_VALUE_BYTES + 1, 'x'), 0});
    const auto result = run.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    for (const auto* update : run.of(EventKind::variable_update))
        EXPECT_NE(update->variable, "current_location") << "an oversized injected value was taken";
    const auto refused = run.of(EventKind::malformed_message);
    ASSERT_EQ(refused.size(), 1u);
    EXPECT_NE(refused[0]->reason.find("[robot.value-too-large]"), std::string::npos) << refused[0]->reason;
}
