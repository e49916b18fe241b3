// MqttLink: the controller side of the MQTT robot link. Commands go to
// optio/<robot>/cmd (QoS 1); results, variable updates and the retained
// status come back on /result, /vars and /status. Every command stays
// pending until its done or failed arrives and is resent with the same id
// after the link reconnects or the robot comes back online, so a broker
// restart loses nothing; the robot side drops the duplicates and this side
// drops duplicate results, so nothing is delivered twice.
// In virtual time it is also a ClockFollower: clock requests on /cmd, the
// robot's replies on /clock (docs/robot-protocol.md, "Virtual time").
#pragma once

#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "robot/clock.h"
#include "robot/mqtt/mqtt_settings.h"
#include "robot/robot_link.h"

namespace optio::robot::mqtt {

class MqttClient;

class MqttLink final : public RobotLink, public ClockFollower {
public:
    explicit MqttLink(MqttSettings settings);
    ~MqttLink() override;
    MqttLink(const MqttLink&) = delete;
    MqttLink& operator=(const MqttLink&) = delete;

    void set_event_handler(std::function<void(const RobotEvent&)> handler) override;
    void connect() override;
    void send(const LowCommand& command) override;
    void stop() override;
    void disconnect() override;
    void report_alert(const RunAlert& alert) override;
    void cancel(const std::string& command_id) override;
    [[nodiscard]] std::string describe() const override { return settings_.describe(); }

    // Waits up to `follow_timeout` (wall time) for the robot's reply; none if it is offline.
    Settled follow(Millis to) override;
    // After a follow(): whether the robot keeps virtual time (nullopt: it has not answered yet).
    [[nodiscard]] std::optional<bool> follows() const;
    void set_follow_timeout(Millis timeout) { follow_timeout_ = timeout; }

    [[nodiscard]] std::size_t pending() const;  // commands without done/failed yet
    [[nodiscard]] std::size_t resent() const;   // commands published again after a reconnection
    [[nodiscard]] int reconnections() const;

private:
    void handle(const std::string& topic, std::string_view payload);
    void handle_ready(bool first);
    void resend_pending();
    void emit(const RobotEvent& event);
    void remember_finished(const std::string& id);

    MqttSettings settings_;
    Topics topics_;
    std::unique_ptr<MqttClient> client_;
    std::function<void(const RobotEvent&)> handler_;

    mutable std::mutex mutex_;
    std::map<std::string, LowCommand> pending_;  // by id
    std::vector<std::string> order_;             // ids in send order, for resending in order
    std::set<std::string> accepted_;
    std::set<std::string> finished_;  // recent ids, to drop duplicate results
    std::deque<std::string> finished_order_;
    std::map<std::string, std::pair<std::string, std::int64_t>> last_value_;  // duplicate updates
    std::int64_t robot_session_ = -1;
    std::size_t resent_ = 0;

    // Virtual time: the last clock request sent and the reply to it.
    std::condition_variable clock_reply_;
    std::int64_t clock_seq_ = 0;
    std::optional<std::pair<std::int64_t, ClockFollower::Settled>> last_reply_;  // (seq, what it said)
    std::optional<bool> follows_;
    bool robot_offline_ = false;
    Millis follow_timeout_{5000};
};

}  // namespace optio::robot::mqtt
