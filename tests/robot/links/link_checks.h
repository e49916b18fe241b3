// Checks shared by the link tests (GoogleTest): the programs under test, one
// command through a broker, a connection that must fail, a robot's state.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "broker.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"

namespace optio::robot::testing {

inline const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
inline const std::string CLARC = std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";

// One command from a controller with `controller` settings to a robot endpoint with `robot_side`.
inline void expect_round_trip(const mqtt::MqttSettings& controller, const mqtt::MqttSettings& robot_side) {
    EchoRobot robot;
    mqtt::RobotEndpoint endpoint(robot_side, robot);
    endpoint.start();
    EventLog events;
    mqtt::MqttLink link(controller);
    link.set_event_handler(events.handler());
    link.connect();
    link.send(LowCommand{"c1", "move", {"hall01"}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::done);
    EXPECT_EQ(endpoint.executed().size(), 1u);
    link.disconnect();
    endpoint.stop();
}

// connect() must throw; returns its message ("" and a failure when it connected).
inline std::string connect_error(const mqtt::MqttSettings& settings) {
    mqtt::MqttLink link(settings);
    try {
        link.connect();
    } catch (const std::runtime_error& error) {
        return error.what();
    }
    ADD_FAILURE() << "connected to " << settings.describe();
    return "";
}

// Waits until the last status the events hold has `state`.
inline bool robot_reaches(const EventLog& events, RobotState state) {
    return wait_until([&] {
        const auto statuses = events.all<RobotStatus>();
        return !statuses.empty() && statuses.back().state == state;
    });
}

}  // namespace optio::robot::testing
