// The fixture of the tests that send one service requests: a home made of
// the examples (home.h) with the given service.yaml, and one simulated robot,
// clarc1, in virtual time.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "home.h"
#include "service/mission_json.h"

namespace optio::service::testing {

class OneRobotService : public ::testing::Test {
protected:
    OneRobotService(std::string home_name, std::string service_yaml)
        : home_name_(std::move(home_name)), service_yaml_(std::move(service_yaml)) {}
    void SetUp() override {
        home_ = make_home(home_name_, service_yaml_);
        robot_ = std::make_unique<SimRobot>(clock_, "durations: {default: 1s}\n");
        service_ = open_service(home_, clock_, nullptr);
        ASSERT_TRUE(service_);
        ASSERT_TRUE(add_robot(*service_, "clarc1", *robot_->link, home_));
    }
    void TearDown() override {
        service_.reset();
        std::filesystem::remove_all(home_);
    }
    // The first error of a request the service must refuse.
    Diagnostic refused(const MissionRequest& request) {
        auto result = service_->request(request);
        EXPECT_FALSE(result.ok());
        if (result.ok()) return {};
        return first_error(result.diagnostics());
    }

    std::string home_name_;
    std::string service_yaml_;
    robot::VirtualClock clock_;
    std::filesystem::path home_;
    std::unique_ptr<SimRobot> robot_;
    std::unique_ptr<Service> service_;
};

}  // namespace optio::service::testing
