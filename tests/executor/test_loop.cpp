// The executor's loop against the simulated robot, in virtual time, with a
// breadth-first stand-in planner over hand-written PDDL (tests/executor/fixtures).
#include <sstream>

#include <gtest/gtest.h>

#include "executor/executor.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;
using namespace optio::executor::testing;

namespace {

struct Harness {
    explicit Harness(Mission m, const std::string& scenario_yaml = "", RunOptions options = {})
        : mission(std::move(m)),
          robot(clock, read_scenario(scenario_yaml), &robot_out),
          link(robot),
          execution(mission, planner, link, clock, std::move(options)) {
        execution.subscribe([this](const RunEvent& event) {
            events.push_back(event);
            if (event.kind == EventKind::facts_changed) {
                for (const auto& fact : event.added) robot.observe_fact(fact);
            }
        });
    }
    static robot::sim::Scenario read_scenario(const std::string& yaml) {
        auto scenario = robot::sim::read_scenario(yaml, "<test scenario>");
        if (!scenario.ok()) throw std::runtime_error(format_diagnostics(scenario.diagnostics()));
        return std::move(scenario).value();
    }
    [[nodiscard]] std::vector<std::string> kinds() const {
        std::vector<std::string> out;
        for (const auto& event : events) out.push_back(to_string(event.kind));
        return out;
    }
    [[nodiscard]] int count(EventKind kind) const {
        return static_cast<int>(
            std::count_if(events.begin(), events.end(), [&](auto& e) { return e.kind == kind; }));
    }
    [[nodiscard]] const RunEvent* first(EventKind kind) const {
        for (const auto& event : events) {
            if (event.kind == kind) return &event;
        }
        return nullptr;
    }
    Mission mission;
    robot::VirtualClock clock;
    std::ostringstream robot_out;
    robot::sim::SimulatedRobot robot;
    robot::SimLink link;
    BreadthFirstSource planner;
    Execution execution;
    std::vector<RunEvent> events;
};

const std::string REST = "\"I have finished for now, I am going back to my charging base.\"";
const std::string MENU =
    "\"Today's lunch: lentil soup, grilled hake with vegetables, and yoghurt or fruit.\"";

}  // namespace

TEST(ExecutorLoop, AnnouncerRunsToCompletionWithFigure11Commands) {
    Harness h(fixture_mission("announcer"));
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    ASSERT_NE(h.first(EventKind::plan), nullptr);
    EXPECT_EQ(h.first(EventKind::plan)->plan,
              (std::vector<std::string>{"(move charging_base hall_announce)", "(play_sound hall_announce)",
                                        "(say_menu hall_announce)", "(move hall_announce charging_base)"}));
    EXPECT_EQ(command_lines(h.events),
              (std::vector<std::string>{
                  "print(\"MOVE TO hall_announce\")", "move(\"hall_announce\")", "print(\"PLAY_SOUND\")",
                  "playSound()", "print(\"SAY_MENU hall_announce\")", "say(" + MENU + ")",
                  "print(\"MOVE TO charging_base\")", "say(" + REST + ")", "move(\"charging_base\")"}));
    // The robot received exactly those, each once, with unique ids.
    const auto history = h.robot.history();
    ASSERT_EQ(history.size(), 9u);
    std::set<std::string> ids;
    for (const auto& executed : history) ids.insert(executed.command.id);
    EXPECT_EQ(ids.size(), 9u);
    EXPECT_EQ(result.actions_done, 4);
    EXPECT_EQ(result.replans, 0);
    EXPECT_EQ(h.kinds().back(), "run_finished");
    EXPECT_NE(h.robot_out.str().find("robot: MOVE TO hall_announce"), std::string::npos);
}

TEST(ExecutorLoop, FailingCommandTriggersReplanning) {
    Harness h(fixture_mission("announcer"),
              "faults:\n  - command: move(hall_announce)\n    fail: 1\n    reason: door closed\n");
    h.mission.link.command_retries.clear();  // no retries: the failure ends the action at once
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(result.replans, 1);
    const auto* failed = h.first(EventKind::command_failed);
    ASSERT_NE(failed, nullptr);
    EXPECT_EQ(failed->reason, "door closed");
    ASSERT_NE(h.first(EventKind::action_failed), nullptr);
    EXPECT_EQ(h.first(EventKind::action_failed)->action, "(move charging_base hall_announce)");
    ASSERT_NE(h.first(EventKind::replan), nullptr);
    EXPECT_EQ(h.first(EventKind::replan)->plan.front(), "(move charging_base hall_announce)");
    EXPECT_EQ(h.planner.calls, 2);
}

TEST(ExecutorLoop, CommandThatNeverAnswersTimesOutAndReplans) {
    RunOptions options;
    options.max_replans = 2;
    Harness h(fixture_mission("announcer"), "faults:\n  - command: playSound\n    never_answer: true\n",
              options);
    h.mission.link.command_timeouts["playSound"] = robot::Millis{5000};
    const auto result = h.execution.run();
    // Every playSound stays silent: each times out and is replanned; after two replans,
    // with no fallback, the run fails and says why.
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_EQ(result.reason, "gave up after 2 replans");
    EXPECT_EQ(h.count(EventKind::command_timeout), 3);
    const auto* timeout = h.first(EventKind::command_timeout);
    ASSERT_NE(timeout, nullptr);
    EXPECT_EQ(timeout->command, "playSound()");
    EXPECT_EQ(timeout->at_ms, 5300);  // three commands of 100 ms (print, move, print), then 5 s of silence
    EXPECT_EQ(h.count(EventKind::replan), 2);
}

TEST(ExecutorLoop, SilentCommandOnceThenTheRunCompletes) {
    Harness h(fixture_mission("announcer"), "faults:\n  - command: say\n    fail: 1\n");
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(result.replans, 1);
    EXPECT_EQ(h.count(EventKind::command_failed), 1);
}

TEST(ExecutorLoop, LowBatteryMakesTheRobotGoAndCharge) {
    // While the sound plays, the battery drops to 25 %: announcing needs 30 %.
    Harness h(fixture_mission("announcer"),
              "events:\n  - when: {during: playSound}\n    set: {battery_level: 25}\n");
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    const auto* divergence = h.first(EventKind::divergence);
    ASSERT_NE(divergence, nullptr);
    EXPECT_NE(divergence->reason.find("(>= 25 30)"), std::string::npos) << divergence->reason;
    EXPECT_EQ(divergence->values, std::vector<std::string>{"(battery_level) = 25"});
    const auto* replan = h.first(EventKind::replan);
    ASSERT_NE(replan, nullptr);
    // The sound was cut short (preemption: the plan no longer held while it played), so it is played again.
    const auto* cancelled = h.first(EventKind::command_cancelled);
    ASSERT_NE(cancelled, nullptr);
    EXPECT_EQ(cancelled->command, "playSound()");
    EXPECT_EQ(replan->plan,
              (std::vector<std::string>{"(move hall_announce charging_base)", "(charge)",
                                        "(move charging_base hall_announce)", "(play_sound hall_announce)",
                                        "(say_menu hall_announce)", "(move hall_announce charging_base)"}));
    EXPECT_EQ(h.execution.belief().value(*h.mission.domain->find_function("battery_level"), {}), 90.0);
}

TEST(ExecutorLoop, NoPlanLeadsToTheFallback) {
    auto mission = fixture_mission("announcer");
    GoalSet fallback;
    fallback.label = "fallback";
    fallback.positive.push_back(
        {*mission.domain->find_predicate("robot_at"), {*mission.problem->find_object("charging_base")}, {}});
    mission.fallback = fallback;
    // Someone stands in the door from the start: the robot cannot leave the base.
    Harness h(std::move(mission), "events:\n  - when: start\n    set: {person_detected: true}\n");
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::fallback_reached) << result.reason;
    const auto* no_plan = h.first(EventKind::no_plan);
    ASSERT_NE(no_plan, nullptr);
    EXPECT_NE(no_plan->reason.find("unsolvable"), std::string::npos);
    ASSERT_NE(h.first(EventKind::fallback), nullptr);
    EXPECT_TRUE(h.robot.history().empty());
}

TEST(ExecutorLoop, NoPlanAndNoFallbackFails) {
    Harness h(fixture_mission("announcer"), "events:\n  - when: start\n    set: {person_detected: true}\n");
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_NE(result.reason.find("no fallback"), std::string::npos);
}

TEST(ExecutorLoop, MalformedRobotMessagesAreReportedAndIgnored) {
    Harness h(fixture_mission("announcer"), R"(events:
  - when: start
    malformed: "{\"kind\": garbage"
  - when: {after: playSound}
    set: {battery_level: lots, no_such_variable: 1}
)");
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    ASSERT_EQ(h.count(EventKind::malformed_message), 3);
    std::vector<std::string> reasons;
    for (const auto& event : h.events) {
        if (event.kind == EventKind::malformed_message) reasons.push_back(event.reason);
    }
    EXPECT_EQ(reasons[0], "simulated: message the robot sent garbled");
    EXPECT_EQ(reasons[1], "rules.value-type-mismatch");
    EXPECT_EQ(reasons[2], "rules.unknown-variable");
    EXPECT_EQ(result.replans, 0);
}

TEST(ExecutorLoop, StopRequestStopsTheRobotAndEndsTheRun) {
    Harness h(fixture_mission("announcer"), "durations: {move: 60s}\n");
    h.execution.subscribe([&](const RunEvent& event) {
        if (event.kind == EventKind::command_sent && event.command == "move(\"hall_announce\")") {
            h.execution.request_stop("SIGINT");
        }
    });
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::stopped);
    EXPECT_EQ(result.reason, "SIGINT");
    const auto history = h.robot.history();
    ASSERT_EQ(history.size(), 2u);
    EXPECT_EQ(history[1].outcome, robot::CommandOutcome::failed);
    EXPECT_EQ(history[1].reason, "stopped");
    EXPECT_EQ(h.kinds().back(), "run_finished");
}

TEST(ExecutorLoop, StuckRobotFailsTheRunAfterTheStuckTimeout) {
    RunOptions options;
    options.stuck_timeout = robot::Millis{10000};
    Harness h(fixture_mission("announcer"), "events:\n  - when: {after: playSound}\n    stuck: true\n",
              options);
    const auto result = h.execution.run();
    EXPECT_EQ(result.status, RunStatus::failed);
    EXPECT_NE(result.reason.find("stuck"), std::string::npos) << result.reason;
    ASSERT_NE(h.first(EventKind::robot_status), nullptr);
    EXPECT_EQ(h.first(EventKind::robot_status)->value, "stuck");
}
