// A day at the home, compressed with a virtual clock: the announcer at 12:45,
// an urgent call that preempts it at a safe point (the announcer resumed by
// replanning), a video call for Ana at 12:50 that waits for the announcer, a
// medication round that misses its deadline (reported before it passes), and
// charging when idle and when the battery runs low. The day is told twice:
// with every mission requested (times in UTC), and with the announcer and the
// medication round coming from a home in Madrid's schedule.yaml (local times,
// UTC+1 in December), where the next day brings the menu again, once.
#include <fstream>

#include <gtest/gtest.h>

#include "home_day.h"
#include "service/arbiter.h"

namespace optio::service::testing {
namespace {

class CompressedDay : public ::testing::Test {
protected:
    // The home, with its schedule.yaml when given.
    void open(const char* schedule = nullptr) {
        home_ = make_home(schedule ? "schedule-day" : "day", HOME_DAY_SERVICE);
        if (schedule) std::ofstream(home_ / "schedule.yaml") << schedule;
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
    Time at_of(int index) const { return log_.events[static_cast<std::size_t>(index)].at; }
    std::vector<MissionRecord> made_by(const std::string& entry) const {
        std::vector<MissionRecord> out;
        for (const auto& mission : service_->missions())
            if (mission.schedule_entry == entry) out.push_back(mission);
        return out;
    }

    robot::VirtualClock clock_;
    std::filesystem::path home_;
    std::unique_ptr<SimRobot> robot_;
    std::unique_ptr<Service> service_;
    EventLog log_;
};

TEST_F(CompressedDay, EveryStartPreemptionAndResumptionIsInTheEventStream) {
    open();
    const auto announcer_id = accept(announcer(0));
    const auto ana_id = accept(call_for_ana(0));
    const auto urgent_id = accept(urgent_call(0));
    const auto medication_id = accept(medication(0));
    service_->run_until(at(16, 0));
    const auto trace = log_.text();
    expect_home_day(log_, 0);
    EXPECT_GE(log_.find("deadline_at_risk", "medication round cannot meet its deadline 13:00"), 0) << trace;

    EXPECT_EQ(service_->mission(announcer_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(announcer_id)->runs, 2);
    EXPECT_EQ(service_->mission(urgent_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(ana_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(medication_id)->state, MissionState::missed) << trace;
}

TEST_F(CompressedDay, ScheduledMenuAndMedicationRoundAmongRequestedCalls) {
    open(HOME_SCHEDULE);
    const Time madrid = -HOUR;  // 12:45 in Madrid is 11:45 UTC
    const auto ana_id = accept(call_for_ana(madrid));
    const auto urgent_id = accept(urgent_call(madrid));
    service_->run_until(at(16, 0));
    const auto trace = log_.text();
    expect_home_day(log_, madrid);

    // The menu and the round come from the schedule, at their local times.
    const int menu = log_.find("scheduled", "scheduled announcer for 12:45 Europe/Madrid (entry menu");
    ASSERT_GE(menu, 0) << trace;
    EXPECT_EQ(at_of(menu), at(11, 45)) << trace;
    EXPECT_LT(menu, log_.find("started", "started announcer on clarc1")) << trace;
    const int round = log_.find("scheduled",
                                "scheduled medication round for 12:50 Europe/Madrid (entry medication-noon, "
                                "priority 2, deadline 13:00 Europe/Madrid)");
    ASSERT_GE(round, 0) << trace;
    EXPECT_EQ(at_of(round), at(11, 50)) << trace;
    EXPECT_LT(round, log_.find("deadline_at_risk", "medication round cannot meet its deadline")) << trace;

    const auto menus = made_by("menu");
    ASSERT_EQ(menus.size(), 1U) << trace;
    EXPECT_EQ(menus[0].state, MissionState::done) << trace;
    EXPECT_EQ(menus[0].runs, 2);
    EXPECT_EQ(menus[0].request.earliest_start, at(11, 45));
    const auto rounds = made_by("medication-noon");
    ASSERT_EQ(rounds.size(), 1U);
    EXPECT_EQ(rounds[0].state, MissionState::missed);
    EXPECT_EQ(rounds[0].request.deadline, at(12, 0));
    EXPECT_EQ(service_->mission(urgent_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(ana_id)->state, MissionState::done) << trace;

    // The next day: the menu once more, at 12:45 local.
    service_->run_until(at(24 + 12, 0));
    ASSERT_EQ(made_by("menu").size(), 2U) << log_.text();
    EXPECT_EQ(made_by("menu")[1].request.earliest_start, at(24 + 11, 45));
    EXPECT_EQ(log_.of("scheduled").size(), 4U) << log_.text();
}

}  // namespace
}  // namespace optio::service::testing
