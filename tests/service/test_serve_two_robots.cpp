// Two robots with different profiles, as a deployment runs them: a real
// mosquitto on a free loopback port, each robot simulated by its own
// `optio robot sim` over MQTT, `optio serve` a child process driven over its
// HTTP API. A robot that cannot move (its LowActions lack `move`) is given no
// announcer; every announcer goes to the robot that can, each runs once, and
// naming the robot that cannot is refused with a located error.
#include <gtest/gtest.h>

#include "../robot/links/broker.h"
#include "home.h"
#include "served.h"

namespace optio::service::testing {
namespace {

namespace fs = std::filesystem;
using robot::testing::Broker;
using robot::testing::Child;
using robot::testing::free_port;
using robot::testing::wait_until;
using json = nlohmann::json;

class ServeTwoRobots : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("two-robots", "usecases:\n  announcer: {estimate: 1m}\n");
        add_talker_profile(home_);  // a robot that talks but cannot move
        std::ofstream(home_ / "scenario.yaml") << "durations:\n  default: 100ms\n  move: 300ms\n";
        for (const auto& [name, profile] : {std::pair{"clarc1", "clarc"}, std::pair{"talker1", "talker"}})
            sims_.push_back(std::make_unique<Child>(
                std::vector<std::string>{OPTIO, "robot", "sim", "--mqtt", broker_.url(name),
                                         "--robot-profile", (home_ / "robots" / profile).string(),
                                         "--scenario", (home_ / "scenario.yaml").string()},
                home_ / (std::string(name) + ".out")));
        port_ = free_port();
        serve_ = std::make_unique<Child>(
            std::vector<std::string>{OPTIO, "serve", home_.string(), "--robot",
                                     "clarc1=" + broker_.url("clarc1"), "--robot",
                                     "talker1=" + broker_.url("talker1"), "--profile", "clarc1=clarc",
                                     "--profile", "talker1=talker", "--port", std::to_string(port_)},
            home_ / "serve.out");
        ASSERT_TRUE(wait_until([&] { return robot::testing::accepts_connections(port_); }))
            << serve_->output();
        api_ = std::make_unique<ServeApi>(port_);
    }
    void TearDown() override {
        serve_.reset();
        sims_.clear();
        fs::remove_all(home_);
    }
    json get(const std::string& path) { return api_->get(path); }
    httplib::Result post(const std::string& body) { return api_->post("/api/service/missions", body); }

    Broker broker_{false};
    fs::path home_;
    std::vector<std::unique_ptr<Child>> sims_;
    std::unique_ptr<Child> serve_;
    std::unique_ptr<ServeApi> api_;
    int port_ = 0;
};

TEST_F(ServeTwoRobots, AnnouncersGoOnlyToTheRobotThatCanMoveAndNoneRunsTwice) {
    ASSERT_TRUE(fs::exists(OPTIO)) << "optio is a build dependency of this test";
    const auto refused = post(R"({"usecase": "announcer", "robot": "talker1"})");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 400) << refused->body;
    const auto error = json::parse(refused->body, nullptr, false)["error"];
    EXPECT_EQ(error["where"], "$.robot") << refused->body;
    EXPECT_NE(error["message"].get<std::string>().find("move"), std::string::npos) << refused->body;

    std::vector<int> ids;
    for (int i = 0; i < 3; ++i) {
        const auto accepted =
            post(R"({"usecase": "announcer", "label": "round )" + std::to_string(i) + R"("})");
        ASSERT_TRUE(accepted);
        ASSERT_EQ(accepted->status, 201) << accepted->body;
        ids.push_back(json::parse(accepted->body)["mission"]["id"].get<int>());
    }
    ASSERT_TRUE(wait_until(
        [&] {
            for (const int id : ids)
                if (get("/api/service/missions/" + std::to_string(id))["mission"]["state"] != "done")
                    return false;
            return true;
        },
        std::chrono::seconds(60)))
        << serve_->output();
    for (const int id : ids) {
        const auto mission = get("/api/service/missions/" + std::to_string(id))["mission"];
        EXPECT_EQ(mission["robot"], "clarc1") << mission.dump(1);
        EXPECT_EQ(mission["runs"], 1) << mission.dump(1);
    }
    int started = 0;
    const auto events = get("/api/service/events?after=0")["events"];
    ASSERT_TRUE(events.is_array());
    for (const auto& event : events) {
        if (event["event"] != "started") continue;
        ++started;
        EXPECT_EQ(event.value("robot", ""), "clarc1") << event.dump();
    }
    EXPECT_EQ(started, 3) << events.dump(1);
}

}  // namespace
}  // namespace optio::service::testing
