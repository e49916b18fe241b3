#include "robot/mqtt/robot_endpoint.h"

#include <random>
#include <stdexcept>

#include "robot/mqtt/mqtt_client.h"

namespace optio::robot::mqtt {
namespace {

std::string endpoint_client_id(const std::string& robot) {
    std::random_device device;
    return "optio-robot-" + robot + "-" + std::to_string(device() % 1000000U);
}

std::string status_payload(const std::string& robot, RobotState state, const std::string& detail,
                           const std::optional<LowCommand>& current, std::int64_t session) {
    return wire::encode(wire::StatusMessage{robot, state, detail, current, session, wire::now_ms()});
}

}  // namespace

RobotEndpoint::RobotEndpoint(MqttSettings settings, RobotLink& robot, EndpointOptions options)
    : settings_(std::move(settings)),
      topics_(topics_for(settings_.robot)),
      robot_(robot),
      options_(std::move(options)) {
    if (settings_.robot.empty()) throw std::invalid_argument("a robot endpoint needs a robot name");
    if (!options_.log_file.empty()) {
        log_file_.open(options_.log_file, std::ios::app);
        if (!log_file_) throw std::runtime_error("cannot write the command log '" + options_.log_file + "'");
    }
}

RobotEndpoint::~RobotEndpoint() {
    stop();
}

void RobotEndpoint::set_log(LogSink sink) {
    std::lock_guard lock(mutex_);
    log_sink_ = std::move(sink);
}

void RobotEndpoint::log(const std::string& line) {
    LogSink sink;
    {
        std::lock_guard lock(mutex_);
        sink = log_sink_;
    }
    if (sink) sink(line);
}

void RobotEndpoint::reject(const std::string& reason) {
    {
        std::lock_guard lock(mutex_);
        rejected_.push_back(reason);
    }
    log("rejected message: " + reason);
}

void RobotEndpoint::start() {
    robot_.set_event_handler([this](const RobotEvent& event) { handle_robot(event); });
    const LastWill will{topics_.status, status_payload(settings_.robot, RobotState::offline,
                                                       "connection lost", std::nullopt, 0)};
    client_ = std::make_unique<MqttClient>(settings_, endpoint_client_id(settings_.robot),
                                           std::vector<std::string>{topics_.cmd}, will);
    client_->on_message(
        [this](const std::string& topic, std::string_view payload) { handle(topic, payload); });
    // Every (re)connection is a new session: the controller resends what is pending.
    client_->on_ready([this](bool first) {
        {
            std::lock_guard lock(mutex_);
            session_ = std::max(wire::now_ms(), session_ + 1);
        }
        publish_status();
        if (!first) log("reconnected to MQTT broker " + settings_.broker());
    });
    try {
        client_->start();
    } catch (...) {
        client_.reset();
        throw;
    }
    {
        std::lock_guard lock(mutex_);
        running_ = true;
    }
    robot_.connect();
    // Commands that came in before the robot was connected run now, in arrival order.
    while (true) {
        std::optional<LowCommand> next;
        {
            std::lock_guard lock(mutex_);
            if (waiting_.empty()) {
                phase_ = Phase::serving;
                break;
            }
            next = std::move(waiting_.front());
            waiting_.pop_front();
        }
        publish_status();
        robot_.send(*next);
    }
    heartbeat_ = std::thread([this] { heartbeat_loop(); });
    log("serving robot '" + settings_.robot + "' on " + settings_.describe());
}

void RobotEndpoint::stop() {
    {
        std::lock_guard lock(mutex_);
        if (!running_) return;
        running_ = false;
        phase_ = Phase::stopping;
    }
    heartbeat_wake_.notify_all();
    if (heartbeat_.joinable()) heartbeat_.join();
    robot_.disconnect();
    if (client_) {
        // Wait until the broker holds the retained "offline" before saying goodbye.
        client_->publish_confirmed(
            topics_.status,
            status_payload(settings_.robot, RobotState::offline, "stopped", std::nullopt, session_), true,
            Millis(2000));
        client_->stop();
    }
    client_.reset();
}

void RobotEndpoint::heartbeat_loop() {
    std::unique_lock lock(mutex_);
    while (running_) {
        if (heartbeat_wake_.wait_for(lock, options_.heartbeat, [this] { return !running_; })) break;
        lock.unlock();
        publish_status(false);  // a heartbeat says nothing new: not counted for the virtual clock
        lock.lock();
    }
}

void RobotEndpoint::publish(const std::string& topic, const std::string& payload, bool retain) {
    if (!client_) return;
    {
        std::lock_guard lock(mutex_);
        ++published_;
    }
    client_->publish(topic, payload, retain);
}

void RobotEndpoint::publish_status(bool counted) {
    std::string payload;
    {
        std::lock_guard lock(mutex_);
        if (!client_) return;
        payload = status_payload(settings_.robot, state_, detail_, current_, session_);
    }
    if (counted)
        publish(topics_.status, payload, true);
    else
        client_->publish(topics_.status, payload, true);
}

void RobotEndpoint::follow_clock(const wire::ClockRequest& request) {
    wire::ClockReply reply;
    reply.seq = request.seq;
    if (options_.virtual_clock == nullptr) {
        reply.follows = false;
    } else {
        // Everything sent before this request was handled already (one MQTT thread, in order):
        // fire what is due by then; its results go out before the reply.
        options_.virtual_clock->run_until(Millis(request.to_ms));
        reply.now_ms = options_.virtual_clock->now().count();
        if (const auto next = options_.virtual_clock->next_due()) reply.next_ms = next->count();
    }
    {
        std::lock_guard lock(mutex_);
        reply.published = published_;
        published_ = 0;
    }
    if (client_) client_->publish(topics_.clock, wire::encode(reply), false);
}

void RobotEndpoint::publish_variables() {
    std::vector<std::string> payloads;
    {
        std::lock_guard lock(mutex_);
        for (const auto& [name, update] : variables_) payloads.push_back(wire::encode(update));
    }
    for (const std::string& payload : payloads) publish(topics_.vars, payload, false);
}

std::vector<LowCommand> RobotEndpoint::executed() const {
    std::lock_guard lock(mutex_);
    return executed_;
}

std::vector<std::string> RobotEndpoint::rejected() const {
    std::lock_guard lock(mutex_);
    return rejected_;
}

std::size_t RobotEndpoint::duplicates() const {
    std::lock_guard lock(mutex_);
    return duplicates_;
}

void RobotEndpoint::handle(const std::string& topic, std::string_view payload) {
    auto decoded = wire::decode(payload, topic);
    if (!decoded) {
        const std::string reason = wire::describe_error(decoded.diagnostics());
        reject(reason);
        // A command we can identify but not run still gets an answer, so nobody waits for it.
        const Diagnostic& first = decoded.diagnostics().items().front();
        if (!first.element.empty() && first.code != "robot.wire.unknown-type" &&
            payload.find("\"command\"") != std::string_view::npos)
            publish(topics_.result,
                    wire::encode(
                        CommandResult{first.element, CommandOutcome::failed, "malformed command: " + reason}),
                    false);
        return;
    }
    wire::Message& message = decoded.value();
    if (std::holds_alternative<wire::SyncRequest>(message)) {
        publish_status();
        publish_variables();
        return;
    }
    if (const auto* clock = std::get_if<wire::ClockRequest>(&message)) {
        follow_clock(*clock);
        return;
    }
    if (std::holds_alternative<wire::StopRequest>(message)) {
        log("stop requested");
        robot_.stop();
        return;
    }
    auto* command = std::get_if<LowCommand>(&message);
    if (!command) {
        reject("unexpected '" + wire::message_type(message) + "' message on " + topic +
               " [robot.wire.wrong-topic]");
        return;
    }
    std::optional<CommandResult> again;
    bool duplicate = false;
    bool wait = false;
    {
        std::lock_guard lock(mutex_);
        if (phase_ == Phase::stopping) {
            again = CommandResult{command->id, CommandOutcome::failed, "the robot is shutting down"};
        } else if (const auto it = seen_.find(command->id); it != seen_.end()) {
            duplicate = true;
            ++duplicates_;
            again = it->second;
        } else {
            seen_.emplace(command->id, std::nullopt);
            seen_order_.push_back(command->id);
            while (seen_order_.size() > options_.remembered_ids) {
                seen_.erase(seen_order_.front());
                seen_order_.pop_front();
            }
            executed_.push_back(*command);
            current_ = *command;
            if (log_file_) log_file_ << wire::encode(*command) << '\n' << std::flush;
            if (phase_ == Phase::starting) {
                waiting_.push_back(*command);
                wait = true;
            }
        }
    }
    if (wait) return;  // start() sends it once the robot is connected
    if (again && !duplicate) {
        // Not run (and not remembered): a later endpoint for this robot may run it.
        publish(topics_.result, wire::encode(*again), false);
        log("command '" + command->id + "' refused: " + again->reason);
        return;
    }
    if (duplicate) {
        // The controller missed the answer (or the broker redelivered): answer again, run nothing.
        if (again) publish(topics_.result, wire::encode(*again), false);
        log("duplicate command '" + command->id + "' not run again (" +
            (again ? "result sent again" : "still running") + ")");
        return;
    }
    publish_status();
    robot_.send(*command);
}

void RobotEndpoint::handle_robot(const RobotEvent& event) {
    if (const auto* result = std::get_if<CommandResult>(&event)) {
        bool final = result->outcome != CommandOutcome::accepted;
        if (final) {
            std::lock_guard lock(mutex_);
            if (auto it = seen_.find(result->id); it != seen_.end()) it->second = *result;
            if (current_ && current_->id == result->id) current_.reset();
        }
        publish(topics_.result, wire::encode(*result), false);
        if (final) publish_status();
        return;
    }
    if (const auto* update = std::get_if<VariableUpdate>(&event)) {
        VariableUpdate stamped = *update;
        // The protocol speaks epoch milliseconds; a robot clock counting from its start is re-stamped.
        if (stamped.timestamp_ms < 1000000000000) stamped.timestamp_ms = wire::now_ms();
        {
            std::lock_guard lock(mutex_);
            variables_[stamped.name] = stamped;
        }
        publish(topics_.vars, wire::encode(stamped), false);
        return;
    }
    if (const auto* status = std::get_if<RobotStatus>(&event)) {
        {
            std::lock_guard lock(mutex_);
            state_ = status->state;
            detail_ = status->detail;
        }
        publish_status();
        return;
    }
    const auto& malformed = std::get<MalformedMessage>(event);
    // The simulator's scenario can emit raw text the controller must reject: pass it on as is.
    publish(topics_.vars, malformed.raw, false);
}

}  // namespace optio::robot::mqtt
