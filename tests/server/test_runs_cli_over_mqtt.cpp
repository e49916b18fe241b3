// A run of `optio run` over MQTT (a mosquitto started by the test, the
// simulated robot served on it by `optio robot sim`) appears in the studio of
// its project, its events arrive live on the run's stream, the robots list
// shows the robot, and stopping it from the studio ends the CLI run with
// "stopped" (exit code 130).
#include <fstream>

#include "../robot/links/broker.h"
#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;
using robot::testing::Broker;
using robot::testing::wait_until;

class RunsCliOverMqtt : public RunsTest {};

TEST_F(RunsCliOverMqtt, TheStudioFollowsACliRunLiveAndStopsIt) {
    Broker broker;
    // The profile names the broker, so the robots list asks it.
    std::ofstream(root_ / "robots" / "clarc" / "robot.yaml", std::ios::app)
        << "  mqtt_url: " << broker.url("clarc") << "\n";
    std::ofstream(root_ / "slow.yaml") << "durations: {default: 1s}\n";
    const pid_t sim = spawn_optio(
        {"robot", "sim", "--mqtt", broker.url("clarc"), "--robot-profile",
         (root_ / "robots" / "clarc").string(), "--scenario", (root_ / "slow.yaml").string(), "--quiet"},
        (root_ / "sim.txt").string());
    ASSERT_TRUE(wait_until(
        [&] {
            for (const auto& robot : robots_status()) {
                if (robot["robot"] == "clarc" && robot["state"] == "online") return true;
            }
            return false;
        },
        std::chrono::seconds(30)))
        << read_text(root_ / "sim.txt") << call("GET", "/api/robots/status").body.dump();

    // The CLI on the project's use case records into the project's history by default.
    const pid_t run = spawn_optio(
        {"run", (root_ / "usecases" / "videocall.yaml").string(), "--robot", broker.url("clarc"), "-q"},
        (root_ / "run.txt").string());
    std::int64_t id = 0;
    ASSERT_TRUE(wait_until(
        [&] {
            const auto runs = call("GET", "/api/runs").body["runs"];
            if (runs.empty() || runs[0]["live"] != true) return false;
            id = runs[0]["id"];
            return true;
        },
        std::chrono::seconds(30)))
        << read_text(root_ / "run.txt");
    const auto listed = call("GET", "/api/runs/" + std::to_string(id)).body["run"];
    EXPECT_EQ(listed["origin"], "cli");
    EXPECT_EQ(listed["controllable"], false);
    EXPECT_NE(listed["robot"].get<std::string>().find("clarc"), std::string::npos);

    // Live: a command's result arrives on the stream while the run goes on.
    Follower follower(*api_, id);
    const auto& events =
        follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_done"); });
    ASSERT_TRUE(has_run_event(events, "command_done")) << follower.text();
    bool robot_listed = false;
    for (const auto& robot : robots_status()) {
        robot_listed = robot_listed || (robot["robot"] == "clarc" && robot["runs"] == json({id}));
    }
    EXPECT_TRUE(robot_listed);

    const auto stop = control(id, {{"action", "stop"}});
    EXPECT_EQ(stop.status, 202) << stop.body.dump();
    EXPECT_EQ(wait_exit(run), 130) << read_text(root_ / "run.txt");
    const auto& all = follower.to_end();
    EXPECT_EQ(all.back().type, "end");
    EXPECT_EQ(all.back().data["status"], "stopped");
    const auto record = call("GET", "/api/runs/" + std::to_string(id)).body["run"];
    EXPECT_EQ(record["status"], "stopped");
    EXPECT_EQ(record["reason"], "stopped from the studio");
    ::kill(sim, SIGTERM);
    EXPECT_EQ(wait_exit(sim), 0) << read_text(root_ / "sim.txt");
}

}  // namespace
}  // namespace optio::server::testing
