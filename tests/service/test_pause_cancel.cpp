// Cancel, pause and resume, reprioritise: a running mission pauses at a safe
// point and resumes by replanning, without doing again what it did.
#include <gtest/gtest.h>

#include "home.h"

namespace optio::service::testing {
namespace {

constexpr const char* SCENARIO = "durations:\n  default: 10s\n  print: 1s\n  move: 2m\n";

class PauseCancel : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("pause", "usecases:\n  announcer: {estimate: 10m}\n  reminder: {estimate: 10m}\n");
        robot_ = std::make_unique<SimRobot>(clock_, SCENARIO);
        service_ = open_service(home_, clock_, &log_);
        ASSERT_TRUE(service_);
        ASSERT_TRUE(add_robot(*service_, "clarc1", *robot_->link, home_));
    }
    void TearDown() override {
        service_.reset();
        std::filesystem::remove_all(home_);
    }
    std::int64_t accept(const std::string& use_case, Time start) {
        MissionRequest request;
        request.use_case = use_case;
        request.earliest_start = start;
        auto accepted = service_->request(request);
        EXPECT_TRUE(accepted.ok());
        return accepted.ok() ? accepted->id : 0;
    }
    int progress_count(const std::string& part) const {
        int count = 0;
        for (const auto& line : log_.of("progress")) count += line.find(part) != std::string::npos;
        return count;
    }

    robot::VirtualClock clock_;
    std::filesystem::path home_;
    std::unique_ptr<SimRobot> robot_;
    std::unique_ptr<Service> service_;
    EventLog log_;
};

TEST_F(PauseCancel, PausedAtASafePointThenResumedWithoutRedoingAnything) {
    const auto id = accept("announcer", at(12, 45));
    bool paused = false;
    service_->subscribe([&](const ServiceEvent& event) {
        if (!paused && event.kind == "progress" && event.mission == id) {
            paused = true;
            ASSERT_TRUE(service_->pause(id).ok());
        }
    });
    service_->run_until(at(13, 30));
    EXPECT_EQ(service_->mission(id)->state, MissionState::paused) << log_.text();
    EXPECT_EQ(progress_count("(move charging_base hall_announce)"), 1) << log_.text();
    ASSERT_TRUE(service_->resume(id).ok());
    service_->run_until(at(14, 0));
    const auto done = service_->mission(id);
    EXPECT_EQ(done->state, MissionState::done) << log_.text();
    EXPECT_EQ(done->runs, 2);
    // The resumed run went on from the hall: the first move was not made again.
    EXPECT_EQ(progress_count("(move charging_base hall_announce)"), 1) << log_.text();
    EXPECT_EQ(progress_count("(say_menu hall_announce)"), 1) << log_.text();
    EXPECT_GE(log_.find("resumed", "replanning from the observed state"), 0) << log_.text();
}

TEST_F(PauseCancel, CancelStopsARunningMissionAtOnce) {
    const auto id = accept("announcer", at(12, 45));
    service_->subscribe([&](const ServiceEvent& event) {
        if (event.kind == "started" && event.mission == id) {
            ASSERT_TRUE(service_->cancel(id, "the kitchen").ok());
        }
    });
    service_->run_until(at(13, 30));
    const auto mission = service_->mission(id);
    EXPECT_EQ(mission->state, MissionState::cancelled) << log_.text();
    EXPECT_EQ(progress_count("announcer"), 0) << log_.text();
    EXPECT_FALSE(service_->cancel(id).ok());  // already over
}

TEST_F(PauseCancel, CancelledBeforeItStartsNeverRuns) {
    const auto id = accept("announcer", at(12, 45));
    ASSERT_TRUE(service_->cancel(id).ok());
    service_->run_until(at(13, 30));
    EXPECT_EQ(service_->mission(id)->state, MissionState::cancelled);
    EXPECT_LT(log_.find("started", "announcer"), 0) << log_.text();
}

TEST_F(PauseCancel, ReprioritisedMissionGoesFirst) {
    const auto first = accept("announcer", at(12, 45));
    const auto second = accept("reminder", at(12, 45));
    ASSERT_TRUE(service_->reprioritise(second, 7).ok());
    service_->run_until(at(14, 0));
    const int reminder = log_.find("started", "started reminder");
    const int announcer = log_.find("started", "started announcer");
    ASSERT_GE(reminder, 0) << log_.text();
    EXPECT_LT(reminder, announcer) << log_.text();
    EXPECT_EQ(service_->mission(first)->state, MissionState::done);
    EXPECT_EQ(service_->mission(second)->state, MissionState::done);
    EXPECT_EQ(service_->reprioritise(99, 1).diagnostics().items().front().code, "service.unknown-mission");
}

}  // namespace
}  // namespace optio::service::testing
