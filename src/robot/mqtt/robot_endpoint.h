// RobotEndpoint: the robot side of the MQTT link. It serves any RobotLink
// (typically the in-process SimLink onto a SimulatedRobot, or a driver for a
// real robot) on optio/<robot>/...: commands from /cmd are run once each,
// whatever the broker redelivers or the controller resends (dedup by command
// id; a duplicate of a finished command gets its result again); results,
// variable updates and status go out on /result, /vars and the retained
// /status, with a last will that marks the robot offline if it vanishes.
// It keeps its own log of executed commands: the oracle for "exactly once".
#pragma once

#include <condition_variable>
#include <deque>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "robot/clock.h"
#include "robot/mqtt/mqtt_settings.h"
#include "robot/robot_link.h"
#include "robot/wire/protocol.h"

namespace optio::robot::mqtt {

class MqttClient;

struct EndpointOptions {
    Millis heartbeat{5000};               // status republished this often
    std::size_t remembered_ids = 100000;  // command ids kept for duplicate detection
    std::string log_file;                 // optional JSON lines log of executed commands
    // The robot's own virtual clock, when it follows a controller's virtual
    // time (clock requests on /cmd, docs/robot-protocol.md "Virtual time");
    // null: wall time, and clock requests are answered "follows": false.
    VirtualClock* virtual_clock = nullptr;
};

class RobotEndpoint {
public:
    using LogSink = std::function<void(const std::string& line)>;

    RobotEndpoint(MqttSettings settings, RobotLink& robot, EndpointOptions options = {});
    ~RobotEndpoint();
    RobotEndpoint(const RobotEndpoint&) = delete;
    RobotEndpoint& operator=(const RobotEndpoint&) = delete;

    void set_log(LogSink sink);
    // Connects to the broker (throws std::runtime_error when unreachable),
    // announces the robot online, then connects the robot.
    void start();
    // Announces the robot offline (retained), disconnects both sides.
    void stop();

    [[nodiscard]] std::vector<LowCommand> executed() const;   // each command once, in arrival order
    [[nodiscard]] std::vector<std::string> rejected() const;  // reasons of dropped messages
    [[nodiscard]] std::size_t duplicates() const;
    [[nodiscard]] const std::string& robot_name() const { return settings_.robot; }

private:
    void handle(const std::string& topic, std::string_view payload);
    void handle_robot(const RobotEvent& event);
    void publish_status(bool counted = true);
    void publish_variables();
    void publish(const std::string& topic, const std::string& payload, bool retain);  // counted
    void follow_clock(const wire::ClockRequest& request);
    void reject(const std::string& reason);
    void log(const std::string& line);
    void heartbeat_loop();

    MqttSettings settings_;
    Topics topics_;
    RobotLink& robot_;
    EndpointOptions options_;
    std::unique_ptr<MqttClient> client_;

    mutable std::mutex mutex_;
    LogSink log_sink_;
    std::ofstream log_file_;
    std::map<std::string, std::optional<CommandResult>> seen_;  // id -> final result once known
    std::deque<std::string> seen_order_;
    std::vector<LowCommand> executed_;
    std::vector<std::string> rejected_;
    std::size_t duplicates_ = 0;
    std::int64_t published_ = 0;                       // since the last clock reply
    std::map<std::string, VariableUpdate> variables_;  // latest value of each, for sync requests
    std::optional<LowCommand> current_;
    RobotState state_ = RobotState::online;
    std::string detail_;
    std::int64_t session_ = 0;
    bool running_ = false;
    // Commands arrive as soon as we subscribe, before the robot is connected
    // (they wait in `waiting_`), and may still arrive while stopping (refused).
    enum class Phase { starting, serving, stopping };
    Phase phase_ = Phase::starting;
    std::deque<LowCommand> waiting_;

    std::condition_variable heartbeat_wake_;
    std::thread heartbeat_;
};

}  // namespace optio::robot::mqtt
