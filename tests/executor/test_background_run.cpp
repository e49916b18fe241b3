// The library API the studio uses: a run on its own thread, its events
// followed as a stream, a value injected, and a stop, on the wall clock.
#include <gtest/gtest.h>

#include "executor/executor.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;

namespace {

// Reads the stream until `done` says so or the deadline passes.
std::vector<RunEvent> follow(BackgroundRun& run, std::vector<RunEvent>& seen,
                             const std::function<bool(const RunEvent&)>& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (std::chrono::steady_clock::now() < deadline) {
        for (auto& event : run.events_since(seen.size(), std::chrono::milliseconds(200))) {
            seen.push_back(event);
            if (done(seen.back())) return seen;
        }
    }
    return seen;
}

}  // namespace

// The announcer on the wall clock with a 60 s move, followed until that move is sent.
class BackgroundRunDuringALongMove : public ::testing::Test {
protected:
    void SetUp() override {
        run.start();
        follow(run, seen, [](const RunEvent& e) {
            return e.kind == EventKind::command_sent && e.command == "move(\"hall_announce\")";
        });
        ASSERT_FALSE(seen.empty());
    }
    const Mission mission = optio::executor::testing::fixture_mission("announcer");
    robot::SystemClock clock;
    robot::sim::SimulatedRobot sim{
        clock, robot::sim::read_scenario("durations: {default: 5ms, move: 60s}\n").value()};
    robot::SimLink link{sim};
    optio::executor::testing::BreadthFirstSource planner;
    BackgroundRun run{mission, planner, link, clock};
    std::vector<RunEvent> seen;
};

TEST_F(BackgroundRunDuringALongMove, StreamsEventsTakesInjectedValuesAndStops) {
    ASSERT_EQ(seen.back().command, "move(\"hall_announce\")");
    EXPECT_FALSE(run.finished());

    // An injected value that leaves the plan valid: taken into the belief, the move goes on.
    run.inject({"battery_level", "80", 0});
    follow(run, seen, [](const RunEvent& e) { return e.kind == EventKind::variable_update; });
    EXPECT_EQ(seen.back().variable, "battery_level");
    EXPECT_FALSE(run.finished());

    run.stop("stopped from the studio");
    const auto result = run.wait();
    EXPECT_EQ(result.status, RunStatus::stopped);
    EXPECT_EQ(result.reason, "stopped from the studio");
    follow(run, seen, [](const RunEvent& e) { return e.kind == EventKind::run_finished; });
    EXPECT_EQ(seen.back().kind, EventKind::run_finished);
    EXPECT_TRUE(run.finished());
    const auto history = sim.history();
    ASSERT_EQ(history.size(), 2u);
    EXPECT_EQ(history[1].reason, "stopped");
}

TEST_F(BackgroundRunDuringALongMove, AnInjectedValueThatBreaksThePlanCancelsTheRunningCommand) {
    // The door is blocked during the 60 s move: the move is cancelled at once (preemption),
    // the robot confirms it stopped, and the run replans from the belief (here: no plan).
    run.inject({"person_detected", "true", 0});
    follow(run, seen, [](const RunEvent& e) { return e.kind == EventKind::command_cancelled; });
    EXPECT_EQ(seen.back().command, "move(\"hall_announce\")");
    EXPECT_NE(seen.back().reason.find("(door_blocked)"), std::string::npos) << seen.back().reason;
    const auto result = run.wait();
    EXPECT_EQ(result.status, RunStatus::failed);
    const auto history = sim.history();
    ASSERT_EQ(history.size(), 2u);
    EXPECT_EQ(history[1].reason, "stopped");
}
