// A run that ends without its goals leaves nothing running on the robot
// (issue 17): an exception escaping the loop (here a subscriber whose disk is
// full) ends the run as failed instead of escaping run(), and every failed
// run tells the robot to stop before it ends.
#include <stdexcept>

#include <gtest/gtest.h>

#include "fixture_run.h"

using namespace optio;
using namespace optio::executor;
using namespace optio::executor::testing;

TEST(AbortStopsRobot, AnExceptionFromASubscriberFailsTheRunAndStopsTheRunningCommand) {
    FixtureRun run("durations: {move: 60s}\n");
    run.execution.subscribe([](const RunEvent& event) {
        if (event.kind == EventKind::command_accepted) throw std::runtime_error("disk full");
    });
    RunResult result;
    ASSERT_NO_THROW(result = run.execution.run());
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_EQ(result.reason, "the executor aborted: disk full");
    EXPECT_EQ(run.link.stops, 1);
    // The command that was running when the run aborted was stopped on the robot.
    const auto history = run.robot.history();
    ASSERT_FALSE(history.empty());
    EXPECT_EQ(history.back().outcome, robot::CommandOutcome::failed);
    EXPECT_EQ(history.back().reason, "stopped");
    ASSERT_FALSE(run.events.empty());
    EXPECT_EQ(run.events.back().kind, EventKind::run_finished);
    EXPECT_EQ(run.events.back().value, "failed");
}

TEST(AbortStopsRobot, ASubscriberThatAlsoFailsOnTheEndStillGetsAFailedResult) {
    FixtureRun run("");
    run.execution.subscribe([](const RunEvent& event) {
        if (event.kind == EventKind::command_sent || event.kind == EventKind::run_finished)
            throw std::runtime_error("trace closed");
    });
    RunResult result;
    ASSERT_NO_THROW(result = run.execution.run());
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_EQ(result.reason, "the executor aborted: trace closed");
    EXPECT_EQ(run.link.stops, 1);
}

TEST(AbortStopsRobot, AFailedRunTellsTheRobotToStop) {
    // Nothing can be planned and there is no fallback: the run fails.
    FixtureRun run("events:\n  - when: start\n    set: {person_detected: true}\n");
    const auto result = run.execution.run();
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_EQ(run.link.stops, 1);
}

TEST(AbortStopsRobot, AFinishedRunDoesNotSendAStop) {
    FixtureRun run("");
    const auto result = run.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(run.link.stops, 0);
}
