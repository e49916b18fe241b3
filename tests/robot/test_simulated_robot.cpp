#include <sstream>

#include <gtest/gtest.h>

#include "robot/clock.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "scenario_of.h"

using namespace optio;
using namespace optio::robot;
using namespace optio::robot::sim;
using optio::robot::sim::testing::scenario_of;

namespace {

struct Recorder {
    std::vector<RobotEvent> events;
    void operator()(const RobotEvent& event) { events.push_back(event); }
    [[nodiscard]] std::vector<std::string> describe() const {
        std::vector<std::string> out;
        for (const auto& event : events) {
            if (const auto* result = std::get_if<CommandResult>(&event)) {
                const char* outcome = result->outcome == CommandOutcome::accepted ? "accepted"
                                      : result->outcome == CommandOutcome::done   ? "done"
                                                                                  : "failed";
                out.push_back(result->id + " " + outcome +
                              (result->reason.empty() ? "" : " " + result->reason));
            } else if (const auto* update = std::get_if<VariableUpdate>(&event)) {
                out.push_back(update->name + "=" + update->value + "@" +
                              std::to_string(update->timestamp_ms));
            } else if (const auto* status = std::get_if<RobotStatus>(&event)) {
                out.push_back(status->state == RobotState::stuck ? "status stuck" : "status online");
            } else if (const auto* bad = std::get_if<MalformedMessage>(&event)) {
                out.push_back("malformed " + bad->raw);
            }
        }
        return out;
    }
};

}  // namespace

TEST(SimulatedRobot, RunsCommandsInVirtualTimeAndPrintsThem) {
    VirtualClock clock;
    std::ostringstream out;
    SimulatedRobot robot(clock, scenario_of("durations: {default: 100ms, move: 2s}\n"), &out);
    Recorder recorder;
    robot.set_sink(std::ref(recorder));
    robot.start();
    robot.execute(LowCommand{"c1", "print", {"MOVE TO hall_announce"}});
    robot.execute(LowCommand{"c2", "move", {"hall_announce"}});
    clock.run_until(Millis{10000});
    EXPECT_EQ(recorder.describe(),
              (std::vector<std::string>{"c1 accepted", "c2 accepted", "c1 done", "c2 done"}));
    EXPECT_EQ(out.str(),
              "[     0.000s] robot: MOVE TO hall_announce\n"
              "[     0.000s] robot: move(\"hall_announce\")\n");
    const auto history = robot.history();
    ASSERT_EQ(history.size(), 2u);
    EXPECT_EQ(history[1].finished, Millis{2000});
    EXPECT_EQ(history[0].finished, Millis{100});
    EXPECT_EQ(clock.now(), Millis{10000});
}

TEST(SimulatedRobot, FailsACommandNTimesThenSucceeds) {
    VirtualClock clock;
    SimulatedRobot robot(
        clock, scenario_of("faults:\n  - command: move(hall_call)\n    fail: 2\n    reason: door\n"));
    Recorder recorder;
    robot.set_sink(std::ref(recorder));
    robot.start();
    for (int i = 0; i < 3; ++i) {
        robot.execute(LowCommand{"m" + std::to_string(i), "move", {"hall_call"}});
        clock.run_until(clock.now() + Millis{1000});
    }
    robot.execute(LowCommand{"other", "move", {"charging_base"}});
    clock.run_until(clock.now() + Millis{1000});
    EXPECT_EQ(recorder.describe(),
              (std::vector<std::string>{"m0 accepted", "m0 failed door", "m1 accepted", "m1 failed door",
                                        "m2 accepted", "m2 done", "other accepted", "other done"}));
}

TEST(SimulatedRobot, NeverAnswersAndStopReportsStopped) {
    VirtualClock clock;
    SimulatedRobot robot(clock,
                         scenario_of("faults:\n  - command: start_videocall\n    never_answer: true\n"));
    Recorder recorder;
    robot.set_sink(std::ref(recorder));
    robot.start();
    robot.execute(LowCommand{"v", "start_videocall", {"patient01"}});
    clock.run_until(Millis{60000});
    EXPECT_EQ(recorder.describe(), std::vector<std::string>{"v accepted"});
    EXPECT_FALSE(clock.has_pending());
    robot.stop();
    EXPECT_EQ(recorder.describe(), (std::vector<std::string>{"v accepted", "v failed stopped"}));
}

TEST(SimulatedRobot, VariablesFollowTheScenarioTriggers) {
    VirtualClock clock;
    SimulatedRobot robot(clock, scenario_of(R"Y(durations: {default: 100ms}
variables: {battery_level: 90}
events:
  - when: {at: 1s}
    set: {battery_level: 15}
  - when: {after: move, nth: 2}
    set: {person_detected: true}
  - when: {during: say, delay: 30ms}
    set: {call_cancelled: true}
  - when: {fact: "(robot_at hall_call)"}
    stuck: true
  - when: start
    malformed: "{oops"
)Y"));
    Recorder recorder;
    robot.set_sink(std::ref(recorder));
    robot.start();
    robot.execute(LowCommand{"a", "move", {"x"}});
    clock.run_until(Millis{200});
    robot.execute(LowCommand{"b", "move", {"y"}});
    clock.run_until(Millis{400});
    robot.execute(LowCommand{"c", "say", {"hello"}});
    clock.run_until(Millis{2000});
    robot.observe_fact("( robot_at   HALL_CALL )");
    robot.observe_fact("(robot_at hall_call)");  // one-shot: fires once
    EXPECT_EQ(recorder.describe(),
              (std::vector<std::string>{"battery_level=90@0", "malformed {oops", "a accepted", "a done",
                                        "b accepted", "person_detected=true@300", "b done", "c accepted",
                                        "call_cancelled=true@430", "c done", "battery_level=15@1000",
                                        "status stuck"}));
    EXPECT_EQ(robot.variables().at("battery_level"), "15");
    EXPECT_TRUE(robot.stuck());
    // A stuck robot accepts but never finishes.
    robot.execute(LowCommand{"d", "move", {"z"}});
    clock.run_until(Millis{9000});
    EXPECT_EQ(recorder.describe().back(), "d accepted");
}

TEST(SimulatedRobot, SimLinkDeliversEventsAndRejectsSendBeforeConnect) {
    VirtualClock clock;
    SimulatedRobot robot(clock, scenario_of("variables: {call_cancelled: false}\n"));
    SimLink link(robot);
    Recorder recorder;
    link.set_event_handler(std::ref(recorder));
    EXPECT_THROW(link.send(LowCommand{"x", "move", {}}), std::runtime_error);
    link.connect();
    link.send(LowCommand{"x", "move", {"a"}});
    clock.run_until(Millis{1000});
    link.disconnect();
    EXPECT_EQ(recorder.describe(),
              (std::vector<std::string>{"call_cancelled=false@0", "x accepted", "x done"}));
    EXPECT_EQ(link.describe(), "simulator");
}

TEST(SimulatedRobot, WallClockTimersFireAndShutdownIsSafe) {
    SystemClock clock;
    std::mutex mutex;
    std::condition_variable done;
    std::vector<std::string> seen;
    {
        SimulatedRobot robot(clock, scenario_of("durations: {default: 5ms}\n"));
        robot.set_sink([&](const RobotEvent& event) {
            if (const auto* result = std::get_if<CommandResult>(&event);
                result != nullptr && result->outcome == CommandOutcome::done) {
                std::lock_guard lock(mutex);
                seen.push_back(result->id);
                done.notify_all();
            }
        });
        robot.start();
        robot.execute(LowCommand{"w", "move", {"a"}});
        std::unique_lock lock(mutex);
        ASSERT_TRUE(done.wait_for(lock, std::chrono::seconds(5), [&] { return !seen.empty(); }));
        robot.execute(LowCommand{"late", "move", {"b"}});
        // destroyed with a timer pending: shutdown cancels it
    }
    EXPECT_EQ(seen, std::vector<std::string>{"w"});
}
