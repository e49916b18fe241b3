// After a restart: nothing accepted is lost, nothing finished runs again, and
// a mission that was running follows its use case's policy (resumed from its
// last safe point, or abandoned through its fallback). The store is written
// as a killed service leaves it; the SIGKILL of a real `optio serve` is in
// test_serve_killed.cpp.
#include <gtest/gtest.h>

#include "home.h"
#include "service/store.h"

namespace optio::service::testing {
namespace {

constexpr const char* SCENARIO = "durations:\n  default: 10s\n  print: 1s\n  move: 2m\n";

class Restart : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("restart",
                          "usecases:\n  announcer: {policy: preempt}\n  reminder: {policy: abandon}\n");
    }
    void TearDown() override { std::filesystem::remove_all(home_); }

    std::unique_ptr<Service> start(robot::Clock& clock, SimRobot& robot, EventLog& log) {
        auto service = open_service(home_, clock, &log);
        EXPECT_TRUE(service && add_robot(*service, "clarc1", *robot.link, home_));
        return service;
    }

    // What a service killed in the middle of a mission leaves in its store.
    void leave_running(std::int64_t id, const std::string& use_case, std::vector<std::string> facts) {
        auto store = MissionStore::open((home_ / ".optio" / "service.sqlite").string());
        ASSERT_TRUE(store.ok());
        MissionRecord mission;
        mission.id = id;
        mission.request.use_case = use_case;
        mission.label = use_case;
        mission.state = MissionState::running;
        mission.robot = "clarc1";
        mission.runs = 1;
        mission.accepted_at = at(12, 0);
        mission.started_at = at(12, 0);
        mission.estimate_ms = 600'000;
        mission.resume_facts = std::move(facts);
        (*store)->save(mission);
        (*store)->save_world("clarc1", {"(robot_at hall_announce)"});
        MissionRecord done = mission;
        done.id = id + 1;
        done.state = MissionState::done;
        (*store)->save(done);
        MissionRecord queued = mission;
        queued.id = id + 2;
        queued.state = MissionState::queued;
        queued.runs = 0;
        queued.resume_facts.clear();
        (*store)->save(queued);
    }

    std::filesystem::path home_;
};

TEST_F(Restart, RunningMissionIsResumedFromItsLastSafePoint) {
    leave_running(1, "announcer",
                  {"(robot_at hall_announce)", "(sound_played hall_announce)", "(menu_said hall_announce)"});
    robot::VirtualClock clock;
    SimRobot robot(clock, SCENARIO);
    EventLog log;
    auto service = start(clock, robot, log);
    service->run_until(at(14, 0));
    ASSERT_GE(log.find("interrupted", "announcer was running when the service stopped"), 0) << log.text();
    const auto resumed = service->mission(1);
    EXPECT_EQ(resumed->state, MissionState::done) << log.text();
    EXPECT_EQ(resumed->runs, 2);
    // The menu had been said: the resumed run only goes back to the base.
    for (const auto& event : log.events) {
        if (event.mission == 1) {
            EXPECT_EQ(event.message.find("say_menu"), std::string::npos) << log.text();
        }
    }
    EXPECT_GE(log.find("progress", "(move hall_announce charging_base)"), 0) << log.text();
    // The finished one did not run again; the queued one ran once.
    EXPECT_EQ(service->mission(2)->runs, 1);
    EXPECT_EQ(service->mission(3)->state, MissionState::done) << log.text();
    EXPECT_EQ(service->mission(3)->runs, 1);
}

TEST_F(Restart, RunningMissionWithPolicyAbandonPursuesItsFallback) {
    leave_running(1, "reminder", {"(robot_at room_101)", "(lives_in resident01 room_101)"});
    robot::VirtualClock clock;
    SimRobot robot(clock, SCENARIO);
    EventLog log;
    auto service = start(clock, robot, log);
    service->run_until(at(14, 0));
    const auto mission = service->mission(1);
    EXPECT_EQ(mission->state, MissionState::abandoned) << log.text();
    EXPECT_GE(log.find("resumed", "reminder pursues its fallback on clarc1"), 0) << log.text();
    EXPECT_GE(log.find("progress", "(move room_101 charging_base)"), 0) << log.text();
}

TEST_F(Restart, EventsAndIdsGoOnAfterARestart) {
    robot::VirtualClock clock;
    std::uint64_t last = 0;
    {
        SimRobot robot(clock, SCENARIO);
        EventLog log;
        auto service = start(clock, robot, log);
        MissionRequest request;
        request.use_case = "announcer";
        ASSERT_TRUE(service->request(request).ok());
        ASSERT_FALSE(log.events.empty());
        last = log.events.back().sequence;
    }
    SimRobot robot(clock, SCENARIO);
    EventLog log;
    auto service = start(clock, robot, log);
    MissionRequest request;
    request.use_case = "announcer";
    const auto second = service->request(request);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->id, 2);
    ASSERT_FALSE(log.events.empty());
    EXPECT_GT(log.events.front().sequence, last);
    EXPECT_EQ(service->missions().size(), 2U);
}

}  // namespace
}  // namespace optio::service::testing
