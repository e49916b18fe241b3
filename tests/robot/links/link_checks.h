// Checks shared by the link tests (GoogleTest): the programs under test, one
// command through a broker, a connection that must fail, a robot's state.
#pragma once

#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "broker.h"
#include "robot/mqtt/mqtt_client.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"
#include "robot/process/process_link.h"

namespace optio::robot::testing {

inline const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
inline const std::string CLARC = std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";

inline mqtt::MqttSettings settings_for(const Broker& broker, const std::string& robot) {
    auto settings = mqtt::parse_mqtt_url(broker.url(robot));
    return settings.value();
}

// A raw client for injecting and observing payloads on any topic.
class RawClient {
public:
    RawClient(const Broker& broker, std::vector<std::string> subscriptions)
        : client_(settings_for(broker, "raw"),
                  "raw-" + std::to_string(::getpid()) + std::to_string(counter_++), std::move(subscriptions),
                  std::nullopt) {
        client_.on_message([this](const std::string& topic, std::string_view payload) {
            std::lock_guard lock(mutex_);
            received_.emplace_back(topic, std::string(payload));
        });
        client_.start();
    }
    void publish(const std::string& topic, const std::string& payload, bool retain = false) {
        client_.publish(topic, payload, retain);
    }
    std::vector<std::pair<std::string, std::string>> received() {
        std::lock_guard lock(mutex_);
        return received_;
    }

private:
    static inline int counter_ = 0;
    mqtt::MqttClient client_;
    std::mutex mutex_;
    std::vector<std::pair<std::string, std::string>> received_;
};

// A robot endpoint (an EchoRobot behind it) and a controller link on one fresh broker.
struct OverTheBroker : ::testing::Test {
    // Declared first, destroyed last: the links deliver into these until they stop.
    EventLog events;
    std::vector<std::string> endpoint_log;
    std::mutex log_mutex;
    Broker broker{false};
    EchoRobot robot;
    mqtt::RobotEndpoint endpoint{settings_for(broker, "clarc1"), robot};
    mqtt::MqttLink link{settings_for(broker, "clarc1")};

    void SetUp() override {
        endpoint.set_log([this](const std::string& line) {
            std::lock_guard lock(log_mutex);
            endpoint_log.push_back(line);
        });
        endpoint.start();
        link.set_event_handler(events.handler());
        link.connect();
    }
    bool endpoint_logged(const std::string& part) {
        return wait_until([&] {
            std::lock_guard lock(log_mutex);
            for (const auto& line : endpoint_log)
                if (line.find(part) != std::string::npos) return true;
            return false;
        });
    }
};

// A process-link bridge that is this shell script.
inline process::ProcessOptions shell(const std::string& script) {
    process::ProcessOptions options;
    options.argv = {"/bin/sh", "-c", script};
    options.hello_timeout = std::chrono::seconds(5);
    options.exit_grace = std::chrono::seconds(1);
    return options;
}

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
