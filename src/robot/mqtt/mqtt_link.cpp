#include "robot/mqtt/mqtt_link.h"

#include <algorithm>
#include <random>
#include <stdexcept>

#include "robot/mqtt/mqtt_client.h"
#include "robot/wire/protocol.h"

namespace optio::robot::mqtt {
namespace {

constexpr std::size_t REMEMBERED_RESULTS = 10000;

std::string unique_client_id(const std::string& prefix) {
    std::random_device device;
    std::uniform_int_distribution<std::uint64_t> pick;
    return prefix + "-" + std::to_string(pick(device) % 1000000000ULL);
}

}  // namespace

MqttLink::MqttLink(MqttSettings settings)
    : settings_(std::move(settings)), topics_(topics_for(settings_.robot)) {
    if (settings_.robot.empty()) throw std::invalid_argument("an MQTT robot link needs a robot name");
}

MqttLink::~MqttLink() {
    disconnect();
}

void MqttLink::set_event_handler(std::function<void(const RobotEvent&)> handler) {
    std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
}

void MqttLink::connect() {
    if (client_) return;
    client_ = std::make_unique<MqttClient>(
        settings_, unique_client_id("optio-ctl-" + settings_.robot),
        std::vector<std::string>{topics_.result, topics_.vars, topics_.status, topics_.clock}, std::nullopt);
    client_->on_message(
        [this](const std::string& topic, std::string_view payload) { handle(topic, payload); });
    client_->on_ready([this](bool first) { handle_ready(first); });
    try {
        client_->start();
    } catch (...) {
        client_.reset();
        throw;
    }
}

void MqttLink::send(const LowCommand& command) {
    {
        std::lock_guard lock(mutex_);
        if (pending_.emplace(command.id, command).second) order_.push_back(command.id);
    }
    if (!client_) throw std::logic_error("MqttLink::send before connect");
    client_->publish(topics_.cmd, wire::encode(command), false);
}

void MqttLink::stop() {
    if (!client_) return;
    // Confirmed, so a run that ends (or aborts) right after stop() has handed the stop to the broker.
    client_->publish_confirmed(topics_.cmd, wire::encode(wire::StopRequest{}), false,
                               std::min(settings_.connect_timeout, Millis(2000)));
}

// The protocol's stop, naming the command: the robot stops it and answers its result.
void MqttLink::cancel(const std::string& command_id) {
    if (!client_) return;
    client_->publish(topics_.cmd, wire::encode(wire::StopRequest{command_id}), false);
}

void MqttLink::report_alert(const RunAlert& alert) {
    if (!client_) return;
    try {
        client_->publish(topics_.alert, wire::encode_alert(alert), false);
    } catch (const std::exception&) {
        // Best effort: the alert is in the trace and the run history anyway.
    }
}

void MqttLink::disconnect() {
    if (client_) client_->stop();
    client_.reset();
}

ClockFollower::Settled MqttLink::follow(Millis to) {
    if (!client_) return {};
    std::int64_t seq = 0;
    {
        std::lock_guard lock(mutex_);
        if (robot_offline_ || follows_ == false) return {};
        seq = ++clock_seq_;
    }
    // On /cmd after every command sent before, so the robot has handled them when it answers.
    client_->publish(topics_.cmd, wire::encode(wire::ClockRequest{seq, to.count()}), false);
    std::unique_lock lock(mutex_);
    const bool answered = clock_reply_.wait_for(
        lock, follow_timeout_, [&] { return (last_reply_ && last_reply_->first == seq) || robot_offline_; });
    if (!answered || !last_reply_ || last_reply_->first != seq) return {};
    return last_reply_->second;
}

std::optional<bool> MqttLink::follows() const {
    std::lock_guard lock(mutex_);
    return follows_;
}

std::size_t MqttLink::pending() const {
    std::lock_guard lock(mutex_);
    return pending_.size();
}

std::size_t MqttLink::resent() const {
    std::lock_guard lock(mutex_);
    return resent_;
}

int MqttLink::reconnections() const {
    return client_ ? client_->reconnections() : 0;
}

void MqttLink::handle_ready(bool first) {
    // Catch up with the robot's variables, then with what it may have missed.
    client_->publish(topics_.cmd, wire::encode(wire::SyncRequest{}), false);
    if (!first) resend_pending();
}

void MqttLink::resend_pending() {
    std::vector<LowCommand> again;
    {
        std::lock_guard lock(mutex_);
        for (const std::string& id : order_)
            if (const auto it = pending_.find(id); it != pending_.end()) again.push_back(it->second);
        resent_ += again.size();
    }
    for (const LowCommand& command : again) client_->publish(topics_.cmd, wire::encode(command), false);
}

void MqttLink::emit(const RobotEvent& event) {
    std::function<void(const RobotEvent&)> handler;
    {
        std::lock_guard lock(mutex_);
        handler = handler_;
    }
    if (handler) handler(event);
}

void MqttLink::remember_finished(const std::string& id) {
    pending_.erase(id);
    accepted_.erase(id);
    order_.erase(std::remove(order_.begin(), order_.end(), id), order_.end());
    if (finished_.insert(id).second) finished_order_.push_back(id);
    while (finished_order_.size() > REMEMBERED_RESULTS) {
        finished_.erase(finished_order_.front());
        finished_order_.pop_front();
    }
}

void MqttLink::handle(const std::string& topic, std::string_view payload) {
    auto decoded = wire::decode(payload, topic);
    if (!decoded) {
        emit(MalformedMessage{wire::clip_raw(payload), wire::describe_error(decoded.diagnostics())});
        return;
    }
    wire::Message& message = decoded.value();
    const std::string type = wire::message_type(message);
    const bool right_topic =
        (topic == topics_.result && type == "result") || (topic == topics_.vars && type == "variable") ||
        (topic == topics_.status && type == "status") || (topic == topics_.clock && type == "clock_reply");
    if (!right_topic) {
        emit(MalformedMessage{wire::clip_raw(payload),
                              "unexpected '" + type + "' message on " + topic + " [robot.wire.wrong-topic]"});
        return;
    }
    if (auto* result = std::get_if<CommandResult>(&message)) {
        bool deliver = false;
        bool unknown = false;
        {
            std::lock_guard lock(mutex_);
            if (!pending_.count(result->id)) {
                unknown = !finished_.count(result->id);
            } else if (result->outcome == CommandOutcome::accepted) {
                deliver = accepted_.insert(result->id).second;
            } else {
                remember_finished(result->id);
                deliver = true;
            }
        }
        if (unknown)
            emit(MalformedMessage{wire::clip_raw(payload), "result for unknown command id '" + result->id +
                                                               "' [robot.wire.unknown-id]"});
        if (deliver) emit(*result);
        return;
    }
    if (auto* update = std::get_if<VariableUpdate>(&message)) {
        {
            std::lock_guard lock(mutex_);
            auto& last = last_value_[update->name];
            // QoS 1 is at-least-once: the same update (name, value, timestamp) twice is one update.
            if (update->timestamp_ms != 0 && last.first == update->value &&
                last.second == update->timestamp_ms)
                return;
            last = {update->value, update->timestamp_ms};
        }
        emit(*update);
        return;
    }
    if (const auto* reply = std::get_if<wire::ClockReply>(&message)) {
        {
            std::lock_guard lock(mutex_);
            ClockFollower::Settled settled;
            if (reply->next_ms) settled.next = Millis(*reply->next_ms);
            settled.published = reply->published > 0;
            last_reply_ = std::make_pair(reply->seq, settled);
            follows_ = reply->follows;
        }
        clock_reply_.notify_all();
        return;
    }
    const auto& status = std::get<wire::StatusMessage>(message);
    bool robot_back = false;
    {
        std::lock_guard lock(mutex_);
        robot_offline_ = status.state == RobotState::offline;
        if (status.state != RobotState::offline && status.session != robot_session_) {
            robot_back = robot_session_ != -1 || !pending_.empty();
            robot_session_ = status.session;
        }
    }
    clock_reply_.notify_all();  // a robot gone offline answers no clock request
    // The robot (re)subscribed after a restart of its own or of the broker: resend.
    if (robot_back) resend_pending();
    emit(RobotStatus{status.state, status.detail});
}

}  // namespace optio::robot::mqtt
