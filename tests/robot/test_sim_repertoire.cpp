// The simulated robot refuses a command its profile does not offer (issue
// 17: it ran `nonexistent_action` and `move("no_such_place")`): unknown name,
// wrong number of arguments, or an argument its scenario's world does not
// know. The refusal is a failed result with the reason; nothing runs.
#include <sstream>

#include <gtest/gtest.h>

#include "robot/clock.h"
#include "robot/sim/simulated_robot.h"

using namespace optio;
using namespace optio::robot;
using namespace optio::robot::sim;

namespace {

const std::vector<ActionSignature> CLARC_PART{{"move", {"point"}}, {"say", {"speech"}}, {"playSound", {}}};

struct SimRun {
    explicit SimRun(const std::string& scenario_yaml = "") : robot(clock, scenario(scenario_yaml), &out) {
        robot.set_repertoire(CLARC_PART);
        robot.set_sink([this](const RobotEvent& event) {
            if (const auto* result = std::get_if<CommandResult>(&event)) results.push_back(*result);
        });
        robot.start();
    }
    static Scenario scenario(const std::string& yaml) {
        auto read = read_scenario(yaml);
        if (!read.ok()) throw std::runtime_error(format_diagnostics(read.diagnostics()));
        return std::move(read).value();
    }
    CommandResult only_result(const LowCommand& command) {
        results.clear();
        robot.execute(command);
        clock.run_until(Millis{10000});
        EXPECT_EQ(results.size(), 1u) << command.name;
        return results.empty() ? CommandResult{} : results.back();
    }
    VirtualClock clock;
    std::ostringstream out;
    SimulatedRobot robot;
    std::vector<CommandResult> results;
};

}  // namespace

TEST(SimRepertoire, AnActionNotInTheProfileIsRefused) {
    SimRun run;
    const auto result = run.only_result(LowCommand{"c1", "nonexistent_action", {}});
    EXPECT_EQ(result.outcome, CommandOutcome::failed);
    EXPECT_EQ(result.reason, "this robot has no low-level action nonexistent_action/0");
    EXPECT_TRUE(run.robot.history().empty());
    ASSERT_EQ(run.robot.refused().size(), 1u);
    EXPECT_NE(run.out.str().find("refused nonexistent_action(): this robot has no low-level action"),
              std::string::npos);
}

TEST(SimRepertoire, TheWrongNumberOfArgumentsIsRefused) {
    SimRun run;
    EXPECT_EQ(run.only_result(LowCommand{"c1", "move", {}}).reason,
              "this robot has no low-level action move/0");
    EXPECT_EQ(run.only_result(LowCommand{"c2", "playSound", {"loud"}}).reason,
              "this robot has no low-level action playSound/1");
    EXPECT_TRUE(run.robot.history().empty());
}

TEST(SimRepertoire, APlaceTheWorldDoesNotKnowIsRefused) {
    SimRun run("world:\n  point: [charging_base, hall_announce]\n");
    const auto refused = run.only_result(LowCommand{"c1", "move", {"no_such_place"}});
    EXPECT_EQ(refused.outcome, CommandOutcome::failed);
    EXPECT_EQ(refused.reason,
              "move: point 'no_such_place' is not known to this simulated world (known: charging_base, "
              "hall_announce)");
    // A known place, and a parameter the world does not list, run as before.
    run.results.clear();
    run.robot.execute(LowCommand{"c2", "move", {"hall_announce"}});
    run.robot.execute(LowCommand{"c3", "say", {"anything at all"}});
    run.clock.run_until(Millis{20000});
    ASSERT_EQ(run.robot.history().size(), 2u);
    EXPECT_EQ(run.robot.history()[0].outcome, CommandOutcome::done);
    EXPECT_EQ(run.robot.history()[1].outcome, CommandOutcome::done);
}

TEST(SimRepertoire, WithoutARepertoireEveryCommandRuns) {
    VirtualClock clock;
    SimulatedRobot robot(clock);
    robot.start();
    robot.execute(LowCommand{"c1", "nonexistent_action", {}});
    clock.run_until(Millis{10000});
    ASSERT_EQ(robot.history().size(), 1u);
    EXPECT_EQ(robot.history()[0].outcome, CommandOutcome::done);
    EXPECT_EQ(robot.refusal(LowCommand{"c2", "anything", {"x"}}), "");
}
