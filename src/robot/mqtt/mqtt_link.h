// MqttLink: the controller side of the MQTT robot link. Commands go to
// optio/<robot>/cmd (QoS 1); results, variable updates and the retained
// status come back on /result, /vars and /status. Every command stays
// pending until its done or failed arrives and is resent with the same id
// after the link reconnects or the robot comes back online, so a broker
// restart loses nothing; the robot side drops the duplicates and this side
// drops duplicate results, so nothing is delivered twice.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "robot/mqtt/mqtt_settings.h"
#include "robot/robot_link.h"

namespace optio::robot::mqtt {

class MqttClient;

class MqttLink final : public RobotLink {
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
};

}  // namespace optio::robot::mqtt
