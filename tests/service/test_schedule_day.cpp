// A day at a home in Madrid from its schedule.yaml, compressed with a virtual
// clock: the menu announced at 12:45 (a daily entry), a call booked for 12:50
// that waits for it, an urgent call that preempts it at a safe point (the
// announcer resumed by replanning), the medication round (an entry with a
// deadline) that misses its deadline and is reported, and charging when idle.
// The next day the menu comes again, once.
#include <fstream>

#include <gtest/gtest.h>

#include "home.h"

namespace optio::service::testing {
namespace {

constexpr const char* HOME_SCHEDULE = R"(# The home's day (Madrid: UTC+1 in December).
timezone: Europe/Madrid
entries:
  - id: menu
    usecase: announcer
    label: announcer
    requester: the kitchen
    at: "12:45"
  - id: medication-noon
    usecase: reminder
    label: medication round
    at: "12:50"
    deadline: 10m
)";

// Madrid's local time on 2026-12-17 (UTC+1).
constexpr Time local(int hour, int minute) {
    return at(hour - 1, minute);
}

class ScheduleDay : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("schedule-day", HOME_DAY_SERVICE);
        std::ofstream(home_ / "schedule.yaml") << HOME_SCHEDULE;
        robot_ = std::make_unique<SimRobot>(clock_, HOME_DAY_SCENARIO);
        service_ = open_service(home_, clock_, &log_);
        ASSERT_TRUE(service_);
        ASSERT_TRUE(add_robot(*service_, "clarc1", *robot_->link, home_));
    }
    void TearDown() override {
        service_.reset();
        if (!getenv("KEEP")) std::filesystem::remove_all(home_);
    }
    std::int64_t accept(MissionRequest request) {
        auto accepted = service_->request(std::move(request));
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

TEST_F(ScheduleDay, ScheduledMenuAndMedicationRoundAmongRequestedCalls) {
    MissionRequest ana;
    ana.use_case = "videocall";
    ana.objects = {"ana:patient"};
    ana.init = {"(in_hall ana hall_tv)", "(current_patient ana)"};
    ana.goals = {"(attended ana)"};
    ana.earliest_start = local(12, 50);
    ana.requester = "ana's family";
    ana.label = "videocall for ana";
    const auto ana_id = accept(ana);
    MissionRequest urgent;
    urgent.use_case = "videocall";
    urgent.priority = 9;
    urgent.earliest_start = local(12, 47);
    urgent.requester = "the doctor";
    urgent.label = "urgent call";
    const auto urgent_id = accept(urgent);

    service_->run_until(local(17, 0));
    const auto trace = log_.text();

    // Charging while nothing is due.
    const int idle_charge = log_.find("started", "started charge on clarc1");
    ASSERT_GE(idle_charge, 0) << trace;
    EXPECT_LT(at_of(idle_charge), local(12, 45));

    // The menu: created from the schedule at 12:45 local, started then (the idle charge gives way).
    const int scheduled = log_.find("scheduled", "scheduled announcer for 12:45 Europe/Madrid (entry menu");
    ASSERT_GE(scheduled, 0) << trace;
    EXPECT_EQ(at_of(scheduled), local(12, 45)) << trace;
    const int started = log_.find("started", "started announcer on clarc1");
    ASSERT_GT(started, scheduled) << trace;
    EXPECT_EQ(at_of(started), local(12, 45)) << trace;

    // The urgent call preempts it at the next safe point; it is resumed by replanning.
    const int preempting = log_.find("preempting", "urgent call (priority 9) takes over from announcer");
    const int preempted = log_.find("preempted", "announcer suspended");
    const int urgent_started = log_.find("started", "started urgent call");
    const int resumed =
        log_.find("resumed", "resumed announcer on clarc1, replanning from the observed state");
    ASSERT_GE(preempting, 0) << trace;
    EXPECT_EQ(at_of(preempting), local(12, 47)) << trace;
    ASSERT_GT(preempted, preempting) << trace;
    EXPECT_EQ(at_of(preempted), local(12, 47) + 1'000) << trace;  // the running print ended first
    ASSERT_GT(urgent_started, preempted) << trace;
    ASSERT_GT(resumed, urgent_started) << trace;

    // Ana's call waits for the announcer and says why; it runs after the menu is done.
    const int waits = log_.find("waits", "videocall for ana waits: announcer has priority until");
    ASSERT_GT(waits, resumed) << trace;
    const int ana_started = log_.find("started", "started videocall for ana");
    ASSERT_GT(ana_started, log_.find("finished", "announcer done")) << trace;

    // The medication round: scheduled at 12:50 with its deadline 10 min later, at risk, then missed.
    const int medication =
        log_.find("scheduled",
                  "scheduled medication round for 12:50 Europe/Madrid (entry medication-noon, "
                  "priority 2, deadline 13:00 Europe/Madrid)");
    ASSERT_GE(medication, 0) << trace;
    EXPECT_EQ(at_of(medication), local(12, 50)) << trace;
    const int risk = log_.find("deadline_at_risk", "medication round cannot meet its deadline");
    const int missed = log_.find("missed", "medication round missed");
    ASSERT_GT(risk, medication) << trace;
    ASSERT_GT(missed, risk) << trace;
    EXPECT_EQ(at_of(missed), local(13, 0)) << trace;

    // Low battery at 15:00 UTC: charging first.
    const int low = log_.find("idle", "charge first: battery_level < 20");
    ASSERT_GE(low, 0) << trace;
    EXPECT_EQ(at_of(low), at(15, 0)) << trace;

    const auto menus = made_by("menu");
    ASSERT_EQ(menus.size(), 1U) << trace;
    EXPECT_EQ(menus[0].state, MissionState::done) << trace;
    EXPECT_EQ(menus[0].runs, 2);
    EXPECT_EQ(menus[0].request.earliest_start, local(12, 45));
    const auto rounds = made_by("medication-noon");
    ASSERT_EQ(rounds.size(), 1U);
    EXPECT_EQ(rounds[0].state, MissionState::missed);
    EXPECT_EQ(rounds[0].request.deadline, local(13, 0));
    EXPECT_EQ(service_->mission(urgent_id)->state, MissionState::done) << trace;
    EXPECT_EQ(service_->mission(ana_id)->state, MissionState::done) << trace;

    // The next day: the menu once more, at 12:45 local.
    service_->run_until(local(24 + 13, 0));
    ASSERT_EQ(made_by("menu").size(), 2U) << log_.text();
    EXPECT_EQ(made_by("menu")[1].request.earliest_start, local(24 + 12, 45));
    EXPECT_EQ(log_.of("scheduled").size(), 4U) << log_.text();
}

}  // namespace
}  // namespace optio::service::testing
