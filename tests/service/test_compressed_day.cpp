// A day at the home, compressed with a virtual clock: the announcer at 12:45,
// an urgent call that preempts it at a safe point (the announcer resumed by
// replanning), a video call for Ana at 12:50 that waits for the announcer, a
// medication round that misses its deadline (reported before it passes), and
// charging when idle and when the battery runs low.
#include <gtest/gtest.h>

#include "home.h"
#include "service/arbiter.h"

namespace optio::service::testing {
namespace {

MissionRequest announcer() {
    MissionRequest request;
    request.use_case = "announcer";
    request.earliest_start = at(12, 45);
    request.requester = "the kitchen";
    request.label = "announcer";
    return request;
}

MissionRequest call_for_ana() {
    MissionRequest request;
    request.use_case = "videocall";
    request.objects = {"ana:patient"};
    request.init = {"(in_hall ana hall_tv)", "(current_patient ana)"};
    request.goals = {"(attended ana)"};
    request.earliest_start = at(12, 50);
    request.requester = "ana's family";
    request.label = "videocall for ana";
    return request;
}

MissionRequest urgent_call() {
    MissionRequest request;
    request.use_case = "videocall";
    request.priority = 9;
    request.earliest_start = at(12, 47);
    request.requester = "the doctor";
    request.label = "urgent call";
    return request;
}

MissionRequest medication() {
    MissionRequest request;
    request.use_case = "reminder";
    request.earliest_start = at(12, 50);
    request.deadline = at(13, 0);
    request.requester = "the nurse station";
    request.label = "medication round";
    return request;
}

class CompressedDay : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("day", HOME_DAY_SERVICE);
        robot_ = std::make_unique<SimRobot>(clock_, HOME_DAY_SCENARIO);
        service_ = open_service(home_, clock_, &log_);
        ASSERT_TRUE(service_);
        ASSERT_TRUE(add_robot(*service_, "clarc1", *robot_->link, home_));
    }
    void TearDown() override {
        service_.reset();
        if (!getenv("KEEP")) std::filesystem::remove_all(home_);
    }

    std::int64_t accept(const MissionRequest& request) {
        auto accepted = service_->request(request);
        EXPECT_TRUE(accepted.ok()) << (accepted.ok() ? "" : accepted.diagnostics().items().front().message);
        return accepted.ok() ? accepted->id : 0;
    }

    robot::VirtualClock clock_;
    std::filesystem::path home_;
    std::unique_ptr<SimRobot> robot_;
    std::unique_ptr<Service> service_;
    EventLog log_;
};

TEST_F(CompressedDay, EveryStartPreemptionAndResumptionIsInTheEventStream) {
    const auto announcer_id = accept(announcer());
    const auto ana_id = accept(call_for_ana());
    const auto urgent_id = accept(urgent_call());
    const auto medication_id = accept(medication());
    service_->run_until(at(16, 0));
    const auto trace = log_.text();

    // Charging first: nothing is ready at midnight.
    const int idle_charge = log_.find("started", "started charge on clarc1");
    ASSERT_GE(idle_charge, 0) << trace;
    EXPECT_LT(log_.events[static_cast<std::size_t>(idle_charge)].at, at(12, 45));

    // The announcer at 12:45, preempted at a safe point for the urgent call, then resumed.
    const int started = log_.find("started", "started announcer on clarc1");
    ASSERT_GE(started, 0) << trace;
    EXPECT_EQ(log_.events[static_cast<std::size_t>(started)].at, at(12, 45)) << trace;
    const int preempting = log_.find("preempting", "urgent call (priority 9) takes over from announcer");
    const int preempted = log_.find("preempted", "announcer suspended");
    const int urgent = log_.find("started", "started urgent call");
    const int resumed =
        log_.find("resumed", "resumed announcer on clarc1, replanning from the observed state");
    ASSERT_GE(preempting, 0) << trace;
    EXPECT_EQ(log_.events[static_cast<std::size_t>(preempting)].at, at(12, 47)) << trace;
    ASSERT_GT(preempted, preempting) << trace;
    // The safe point: the running action (print 1 s, then move 2 min) ended first.
    EXPECT_EQ(log_.events[static_cast<std::size_t>(preempted)].at, at(12, 47) + 1'000) << trace;
    ASSERT_GT(urgent, preempted) << trace;
    ASSERT_GT(resumed, urgent) << trace;

    // Ana's call waits for the announcer, and says why.
    const int waits = log_.find("waits", "videocall for ana waits: announcer has priority until");
    ASSERT_GE(waits, 0) << trace;
    EXPECT_GT(waits, resumed) << trace;
    const int ana = log_.find("started", "started videocall for ana");
    ASSERT_GT(ana, waits) << trace;
    EXPECT_GT(ana, log_.find("finished", "announcer done")) << trace;

    // The medication round: reported at risk before its deadline, then missed.
    const int risk = log_.find("deadline_at_risk", "medication round cannot meet its deadline 13:00");
    const int missed = log_.find("missed", "medication round missed");
    ASSERT_GE(risk, 0) << trace;
    ASSERT_GT(missed, risk) << trace;
    EXPECT_LT(log_.events[static_cast<std::size_t>(risk)].at, at(13, 0));
    EXPECT_EQ(log_.events[static_cast<std::size_t>(missed)].at, at(13, 0)) << trace;

    // Low battery at 15:00: charging before anything else.
    const int low = log_.find("idle", "charge first: battery_level < 20");
    ASSERT_GE(low, 0) << trace;
    EXPECT_EQ(log_.events[static_cast<std::size_t>(low)].at, at(15, 0)) << trace;

    EXPECT_EQ(service_->mission(announcer_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(announcer_id)->runs, 2);
    EXPECT_EQ(service_->mission(urgent_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(ana_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(medication_id)->state, MissionState::missed) << trace;

    // The menu was said once: the resumed announcer did not start over.
    int menus = 0;
    for (const auto& line : log_.of("progress"))
        menus += line.find("(say_menu hall_announce)") != std::string::npos;
    EXPECT_EQ(menus, 1) << trace;
}

}  // namespace
}  // namespace optio::service::testing
