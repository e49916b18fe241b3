// GET /api/robots/status: the robots of live runs, and those of each profile
// that names an MQTT broker (one that cannot be reached shows offline).
#include <fstream>

#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsRobotsStatus : public RunsTest {};

TEST_F(RunsRobotsStatus, ARobotOfALiveRunIsListedWithItsRuns) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    const auto status = call("GET", "/api/robots/status");
    ASSERT_EQ(status.status, 200);
    bool found = false;
    for (const auto& robot : status.body["robots"]) {
        if (robot["robot"] == "simulator") {
            found = true;
            EXPECT_EQ(robot["runs"], json({id}));
            EXPECT_EQ(robot["state"], "online");
        }
    }
    EXPECT_TRUE(found) << status.body.dump();
    ASSERT_EQ(control(id, {{"action", "stop"}}).status, 200);
    Follower(*api_, id).to_end();
    for (const auto& robot : robots_status()) EXPECT_NE(robot["robot"], "simulator");
}

TEST_F(RunsRobotsStatus, AProfileWhoseBrokerCannotBeReachedIsOffline) {
    std::ofstream(root_ / "robots" / "clarc" / "robot.yaml", std::ios::app)
        << "  mqtt_url: mqtt://127.0.0.1:1/clarc\n";
    const auto status = call("GET", "/api/robots/status");
    ASSERT_EQ(status.status, 200);
    ASSERT_EQ(status.body["robots"].size(), 1U) << status.body.dump();
    const auto& robot = status.body["robots"][0];
    EXPECT_EQ(robot["profile"], "clarc");
    EXPECT_EQ(robot["state"], "offline");
    EXPECT_FALSE(robot["detail"].get<std::string>().empty());
}

}  // namespace
}  // namespace optio::server::testing
