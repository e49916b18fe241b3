// Several robots: a mission for any robot goes only to one whose LowActions
// cover the use case's rules, none runs twice, and a robot offline takes
// nothing (what it would have run goes to the others).
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "home.h"
#include "service/mission_json.h"

namespace optio::service::testing {
namespace {

namespace fs = std::filesystem;

// The simulated robot's link, which the test can take offline as a real link reports it.
class SwitchableLink final : public robot::RobotLink {
public:
    explicit SwitchableLink(robot::RobotLink& inner) : inner_(inner) {}
    void set_event_handler(std::function<void(const robot::RobotEvent&)> handler) override {
        handler_ = handler;
        inner_.set_event_handler(std::move(handler));
    }
    void connect() override { inner_.connect(); }
    void send(const robot::LowCommand& command) override { inner_.send(command); }
    void stop() override { inner_.stop(); }
    void disconnect() override { inner_.disconnect(); }
    [[nodiscard]] std::string describe() const override { return inner_.describe(); }
    void go_offline() { handler_(robot::RobotStatus{robot::RobotState::offline, "powered off"}); }

private:
    robot::RobotLink& inner_;
    std::function<void(const robot::RobotEvent&)> handler_;
};

class SeveralRobots : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("robots", "usecases:\n  announcer: {estimate: 10m}\n");
        add_talker_profile(home_);  // a robot that talks but cannot move
        service_ = open_service(home_, clock_, &log_);
        ASSERT_TRUE(service_);
        for (const auto* name : {"clarc1", "talker1", "clarc2"}) {
            robots_.push_back(std::make_unique<SimRobot>(clock_, "durations: {default: 1s, move: 1m}\n"));
            links_.push_back(std::make_unique<SwitchableLink>(*robots_.back()->link));
            const std::string profile = std::string(name).rfind("talker", 0) == 0 ? "talker" : "clarc";
            ASSERT_TRUE(add_robot(*service_, name, *links_.back(), home_, profile));
        }
    }
    void TearDown() override {
        service_.reset();
        fs::remove_all(home_);
    }
    std::vector<std::int64_t> announcers(int count) {
        std::vector<std::int64_t> ids;
        for (int i = 0; i < count; ++i) {
            MissionRequest request;
            request.use_case = "announcer";
            request.earliest_start = at(12, 0);
            auto accepted = service_->request(request);
            EXPECT_TRUE(accepted.ok());
            if (accepted.ok()) ids.push_back(accepted->id);
        }
        return ids;
    }

    robot::VirtualClock clock_;
    fs::path home_;
    std::vector<std::unique_ptr<SimRobot>> robots_;
    std::vector<std::unique_ptr<SwitchableLink>> links_;
    std::unique_ptr<Service> service_;
    EventLog log_;
};

TEST_F(SeveralRobots, MissionsGoOnlyToCapableRobotsAndNoneRunsTwice) {
    const auto ids = announcers(6);
    service_->run_until(at(20, 0));
    std::map<std::string, int> per_robot;
    for (const auto id : ids) {
        const auto mission = service_->mission(id);
        EXPECT_EQ(mission->state, MissionState::done) << log_.text();
        EXPECT_EQ(mission->runs, 1);
        ++per_robot[mission->robot];
    }
    EXPECT_EQ(per_robot.count("talker1"), 0U) << log_.text();
    EXPECT_GT(per_robot["clarc1"], 0) << log_.text();
    EXPECT_GT(per_robot["clarc2"], 0) << log_.text();
    EXPECT_TRUE(robots_[1]->sim->history().empty());  // the talker was never sent a command
    // Each mission started exactly once.
    for (const auto id : ids) {
        int starts = 0;
        for (const auto& event : log_.events) starts += event.kind == "started" && event.mission == id;
        EXPECT_EQ(starts, 1) << log_.text();
    }
}

TEST_F(SeveralRobots, ARobotThatCannotDoTheUseCaseIsRefusedByName) {
    MissionRequest request;
    request.use_case = "announcer";
    request.robot = "talker1";
    const auto refused = service_->request(request);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(first_error(refused.diagnostics()).code, "service.no-capable-robot");
}

TEST_F(SeveralRobots, ARobotOfflineTakesNothing) {
    links_[0]->go_offline();
    const auto ids = announcers(3);
    service_->run_until(at(20, 0));
    for (const auto id : ids) {
        const auto mission = service_->mission(id);
        EXPECT_EQ(mission->state, MissionState::done);
        EXPECT_EQ(mission->robot, "clarc2") << log_.text();
    }
    EXPECT_GE(log_.find("robot_offline", "clarc1 is offline"), 0) << log_.text();
}

}  // namespace
}  // namespace optio::service::testing
