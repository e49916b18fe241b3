// The studio's injections into the simulated robot: fail or hang the running
// command, and faults that start at the n-th matching command (`nth`), which
// is how "record as a scenario" writes them.
#include <gtest/gtest.h>

#include "robot/clock.h"
#include "robot/sim/simulated_robot.h"
#include "scenario_of.h"

using namespace optio;
using namespace optio::robot;
using namespace optio::robot::sim;
using optio::robot::sim::testing::scenario_of;

namespace {

std::vector<std::string> results_of(const std::vector<RobotEvent>& events) {
    std::vector<std::string> out;
    for (const auto& event : events) {
        if (const auto* result = std::get_if<CommandResult>(&event)) {
            if (result->outcome == CommandOutcome::accepted) continue;
            out.push_back(result->id + (result->outcome == CommandOutcome::done ? " done" : " failed ") +
                          result->reason);
        }
    }
    return out;
}

// A started robot whose commands take 1 s, keeping what it reports.
struct OneSecondRobot {
    VirtualClock clock;
    SimulatedRobot robot{clock, scenario_of("durations: {default: 1s}\n")};
    std::vector<RobotEvent> events;
    OneSecondRobot() {
        robot.set_sink([this](const RobotEvent& event) { events.push_back(event); });
        robot.start();
    }
};

}  // namespace

TEST(SimInjection, FailRunningFailsTheRunningCommandAtOnce) {
    OneSecondRobot sim;
    auto& [clock, robot, events] = sim;
    robot.execute(LowCommand{"c1", "move", {"hall"}});
    clock.run_until(Millis{300});
    ASSERT_EQ(robot.running().size(), 1U);
    EXPECT_EQ(robot.running()[0].command.id, "c1");
    EXPECT_EQ(robot.fail_running("door jammed"), 1U);
    EXPECT_TRUE(robot.running().empty());
    clock.run_until(Millis{5000});  // its duration's timer is gone: no second answer
    EXPECT_EQ(results_of(events), (std::vector<std::string>{"c1 failed door jammed"}));
    EXPECT_EQ(robot.history()[0].outcome, CommandOutcome::failed);
    EXPECT_EQ(robot.fail_running("nothing runs"), 0U);
}

TEST(SimInjection, HangRunningNeverAnswersUntilStopped) {
    OneSecondRobot sim;
    auto& [clock, robot, events] = sim;
    robot.execute(LowCommand{"c1", "move", {"hall"}});
    EXPECT_EQ(robot.hang_running(), 1U);
    clock.run_until(Millis{60'000});
    EXPECT_TRUE(results_of(events).empty());
    ASSERT_EQ(robot.running().size(), 1U);
    EXPECT_FALSE(robot.running()[0].will_answer);
    robot.stop();
    EXPECT_EQ(results_of(events), (std::vector<std::string>{"c1 failed stopped"}));
}

TEST(SimInjection, FaultWithNthFailsFromThatOccurrenceOn) {
    VirtualClock clock;
    SimulatedRobot robot(clock, scenario_of("faults:\n  - {command: move, nth: 2, fail: 1, reason: lift}\n"
                                            "  - {command: say, nth: 2, never_answer: true}\n"));
    std::vector<RobotEvent> events;
    robot.set_sink([&](const RobotEvent& event) { events.push_back(event); });
    robot.start();
    for (const char* id : {"m1", "m2", "m3"}) {
        robot.execute(LowCommand{id, "move", {"hall"}});
        clock.run_until(clock.now() + Millis{1000});
    }
    for (const char* id : {"s1", "s2", "s3"}) {
        robot.execute(LowCommand{id, "say", {"hi"}});
        clock.run_until(clock.now() + Millis{1000});
    }
    EXPECT_EQ(results_of(events),
              (std::vector<std::string>{"m1 done", "m2 failed lift", "m3 done", "s1 done", "s3 done"}));
}

TEST(SimInjection, FaultNthMustBeAWholeNumberFromOne) {
    const auto result = read_scenario("faults:\n  - {command: move, nth: 0, fail: 1}\n");
    ASSERT_FALSE(result.ok());
    EXPECT_NE(format_diagnostics(result.diagnostics()).find("scenario.nth"), std::string::npos);
}
