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

TEST(BackgroundRun, StreamsEventsTakesInjectedValuesAndStops) {
    const auto mission = optio::executor::testing::fixture_mission("announcer");
    robot::SystemClock clock;
    auto scenario = robot::sim::read_scenario("durations: {default: 5ms, move: 60s}\n");
    ASSERT_TRUE(scenario.ok());
    robot::sim::SimulatedRobot sim(clock, std::move(scenario).value());
    robot::SimLink link(sim);
    optio::executor::testing::BreadthFirstSource planner;
    BackgroundRun run(mission, planner, link, clock);
    run.start();
    std::vector<RunEvent> seen;
    follow(run, seen, [](const RunEvent& e) {
        return e.kind == EventKind::command_sent && e.command == "move(\"hall_announce\")";
    });
    ASSERT_FALSE(seen.empty());
    ASSERT_EQ(seen.back().command, "move(\"hall_announce\")");
    EXPECT_FALSE(run.finished());

    run.inject({"person_detected", "true", 0});
    follow(run, seen,
           [](const RunEvent& e) { return e.kind == EventKind::facts_changed && e.source == "observation"; });
    EXPECT_EQ(seen.back().added, std::vector<std::string>{"(door_blocked)"});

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
