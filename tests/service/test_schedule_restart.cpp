// A schedule across a restart: the occurrences due while the service was down
// follow each entry's after_downtime policy (run late within the window, or
// skip and report), and none is created twice, even when the service died
// between storing a mission and moving its schedule horizon on.
#include <fstream>

#include <gtest/gtest.h>

#include "home.h"
#include "service/store.h"

namespace optio::service::testing {
namespace {

constexpr const char* SCHEDULE = R"(timezone: UTC
entries:
  - {id: menu, usecase: announcer, label: menu, at: "12:45", after_downtime: {late: 30m}}
  - {id: lunch, usecase: announcer, label: lunch bell, at: "12:48", after_downtime: {late: 10m}}
  - {id: gym, usecase: announcer, label: gym, at: "12:50"}
  - {id: tea, usecase: announcer, label: tea, at: "13:00", after_downtime: {late: 30m}}
)";

constexpr const char* SCENARIO = "durations:\n  default: 10s\n  print: 1s\n  move: 30s\n  say: 20s\n";

class ScheduleRestart : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("schedule-restart", "usecases:\n  announcer: {estimate: 2m}\n");
        std::ofstream(home_ / "schedule.yaml") << SCHEDULE;
    }
    void TearDown() override {
        if (!getenv("KEEP")) std::filesystem::remove_all(home_);
    }
    // A service whose clock starts at `epoch`, with its robot.
    struct Running {
        robot::VirtualClock clock;
        std::unique_ptr<SimRobot> robot;
        std::unique_ptr<Service> service;
        EventLog log;
    };
    std::unique_ptr<Running> open_at(Time epoch) {
        auto running = std::make_unique<Running>();
        running->robot = std::make_unique<SimRobot>(running->clock, SCENARIO);
        ServiceOptions options;
        options.project = home_;
        options.epoch = epoch;
        auto opened = Service::open(options, running->clock);
        EXPECT_TRUE(opened.ok()) << (opened.ok() ? "" : opened.diagnostics().items().front().message);
        if (!opened.ok()) return nullptr;
        running->service = std::move(opened).value();
        running->log.attach(*running->service);
        EXPECT_TRUE(add_robot(*running->service, "clarc1", *running->robot->link, home_));
        return running;
    }
    static int made_by(const Service& service, const std::string& entry) {
        int n = 0;
        for (const auto& mission : service.missions()) n += mission.schedule_entry == entry;
        return n;
    }

    std::filesystem::path home_;
};

TEST_F(ScheduleRestart, MissedOccurrencesFollowTheirPolicyAndNoneIsCreatedTwice) {
    {
        auto first = open_at(at(12, 0));
        ASSERT_TRUE(first);
        first->service->run_until(at(12, 46));
        EXPECT_EQ(first->log.find("scheduled", "scheduled menu for 12:45 UTC (entry menu"), 0)
            << first->log.text();
        EXPECT_EQ(made_by(*first->service, "menu"), 1);
    }
    // As if the service had died after storing the menu's mission but before moving its horizon on.
    {
        auto store = MissionStore::open((home_ / ".optio" / "service.sqlite").string());
        ASSERT_TRUE(store.ok());
        (*store)->set_meta("schedule_horizon", std::to_string(at(12, 0)));
    }
    auto second = open_at(at(13, 20));
    ASSERT_TRUE(second);
    second->service->run_until(at(14, 0));
    const auto trace = second->log.text();
    // The menu's occurrence was created before the restart: not again.
    EXPECT_EQ(made_by(*second->service, "menu"), 1) << trace;
    EXPECT_EQ(second->log.find("scheduled", "entry menu"), -1) << trace;
    // The tea, 20 min late, within its 30 min window: created late, and run.
    EXPECT_GE(second->log.find("scheduled",
                               "scheduled tea for 13:00 UTC (entry tea, priority 0) late: the "
                               "service was down when it was due; it runs 20 min late"),
              0)
        << trace;
    EXPECT_EQ(made_by(*second->service, "tea"), 1) << trace;
    EXPECT_GE(second->log.find("finished", "tea done"), 0) << trace;
    // The lunch bell, 32 min late, past its 10 min window: skipped and reported.
    EXPECT_GE(second->log.find("skipped",
                               "skipped lunch bell of 12:48 UTC (entry lunch): the service was down "
                               "when it was due and it is 32 min late, past its window"),
              0)
        << trace;
    // The gym (the default policy, skip): skipped and reported.
    EXPECT_GE(second->log.find("skipped",
                               "skipped gym of 12:50 UTC (entry gym): the service was down when it "
                               "was due (after_downtime: skip)"),
              0)
        << trace;
    EXPECT_EQ(made_by(*second->service, "lunch"), 0);
    EXPECT_EQ(made_by(*second->service, "gym"), 0);
    // The schedule's view of the day says the same.
    const auto view = second->service->schedule(at(0, 0), at(24, 0));
    std::map<std::string, std::string> states;
    for (const auto& occurrence : view.occurrences) states[occurrence.entry] = occurrence.state;
    EXPECT_EQ(states["menu"], "created");
    EXPECT_EQ(states["tea"], "created");
    EXPECT_EQ(states["lunch"], "skipped");
    EXPECT_EQ(states["gym"], "skipped");
    second->service.reset();

    // A third start the same day: nothing is created or skipped again.
    auto third = open_at(at(14, 30));
    ASSERT_TRUE(third);
    third->service->run_until(at(15, 0));
    EXPECT_TRUE(third->log.of("scheduled").empty()) << third->log.text();
    EXPECT_TRUE(third->log.of("skipped").empty()) << third->log.text();
    EXPECT_EQ(made_by(*third->service, "tea"), 1);
}

TEST_F(ScheduleRestart, AnOccurrenceForARobotNotServedIsSkippedAndReported) {
    std::ofstream(home_ / "schedule.yaml")
        << "entries:\n  - {id: far, usecase: announcer, label: far round, robot: clarc9, at: \"12:30\"}\n";
    auto running = open_at(at(12, 0));
    ASSERT_TRUE(running);
    running->service->run_until(at(13, 0));
    EXPECT_GE(running->log.find("skipped",
                                "skipped far round of 12:30 UTC (entry far): no robot named 'clarc9' is "
                                "served"),
              0)
        << running->log.text();
    EXPECT_EQ(made_by(*running->service, "far"), 0);
}

}  // namespace
}  // namespace optio::service::testing
