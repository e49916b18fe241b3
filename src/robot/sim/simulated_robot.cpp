#include "robot/sim/simulated_robot.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace optio::robot::sim {

namespace {

std::string command_text(const LowCommand& command) {
    std::string out = command.name + "(";
    for (std::size_t i = 0; i < command.args.size(); ++i) {
        out += (i == 0 ? "\"" : ", \"") + command.args[i] + "\"";
    }
    return out + ")";
}

}  // namespace

SimulatedRobot::SimulatedRobot(Clock& clock, Scenario scenario, std::ostream* out)
    : clock_(clock), scenario_(std::move(scenario)), out_(out), fired_(scenario_.events.size(), false) {}

SimulatedRobot::~SimulatedRobot() {
    shutdown();
}

void SimulatedRobot::set_sink(Sink sink) {
    std::lock_guard lock(mutex_);
    sink_ = std::move(sink);
}

void SimulatedRobot::set_repertoire(std::vector<ActionSignature> actions) {
    std::lock_guard lock(mutex_);
    repertoire_ = std::move(actions);
}

std::string SimulatedRobot::refusal(const LowCommand& command) const {
    std::lock_guard lock(mutex_);
    return refusal_locked(command);
}

std::string SimulatedRobot::refusal_locked(const LowCommand& command) const {
    if (repertoire_.empty()) return {};
    const auto action = std::find_if(repertoire_.begin(), repertoire_.end(),
                                     [&](const ActionSignature& a) { return a.name == command.name; });
    if (action == repertoire_.end() || action->parameters.size() != command.args.size())
        return "this robot has no low-level action " + command.name + "/" +
               std::to_string(command.args.size());
    for (std::size_t i = 0; i < command.args.size(); ++i) {
        const auto& parameter = action->parameters[i];
        const auto known = scenario_.world.find(parameter);
        if (known == scenario_.world.end() || known->second.count(command.args[i]) != 0) continue;
        std::string names;
        std::size_t shown = 0;
        for (const auto& name : known->second) {
            if (++shown > 10) {
                names += ", ...";
                break;
            }
            names += (names.empty() ? "" : ", ") + name;
        }
        return command.name + ": " + parameter + " '" + command.args[i] +
               "' is not known to this simulated world (known: " + names + ")";
    }
    return {};
}

void SimulatedRobot::start() {
    Pending pending;
    {
        std::lock_guard lock(mutex_);
        for (const auto& [name, value] : scenario_.variables) {
            variables_[name] = value;
            pending.emplace_back(VariableUpdate{name, value, clock_.now().count()});
        }
        for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
            const auto& event = scenario_.events[i];
            if (event.when.kind == TriggerKind::start) {
                fired_[i] = true;
                fire(event, pending);
            } else if (event.when.kind == TriggerKind::at_time) {
                timers_.push_back(clock_.call_at(clock_.now() + event.when.at, [this, i] {
                    Pending later;
                    {
                        std::lock_guard inner(mutex_);
                        if (shut_down_ || fired_[i]) return;
                        fired_[i] = true;
                        fire(scenario_.events[i], later);
                    }
                    emit(later);
                }));
            }
        }
    }
    emit(pending);
}

void SimulatedRobot::execute(const LowCommand& command) {
    Pending pending;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_) return;
        const Millis now = clock_.now();
        if (auto reason = refusal_locked(command); !reason.empty()) {
            print_line("refused " + command_text(command) + ": " + reason);
            refused_.push_back(ExecutedCommand{command, now, now, CommandOutcome::failed, reason});
            pending.emplace_back(CommandResult{command.id, CommandOutcome::failed, std::move(reason)});
        } else {
            run_locked(command, now, pending);
        }
    }
    emit(pending);
}

void SimulatedRobot::run_locked(const LowCommand& command, Millis now, Pending& pending) {
    history_.push_back(ExecutedCommand{command, now, now, CommandOutcome::accepted, {}});
    const std::size_t index = history_.size() - 1;
    if (command.name == "print" && !command.args.empty()) {
        print_line(command.args.front());
    } else {
        print_line(command_text(command));
    }
    pending.emplace_back(CommandResult{command.id, CommandOutcome::accepted, {}});

    Running running;
    running.history_index = index;
    std::string failure;
    for (std::size_t f = 0; f < scenario_.faults.size(); ++f) {
        const auto& fault = scenario_.faults[f];
        if (!fault.command.matches(command)) continue;
        const int seen = ++fault_counts_[f];
        const int first = fault.nth > 0 ? fault.nth : 1;
        if (fault.never_answer && (fault.nth == 0 || seen == fault.nth)) running.answer = false;
        if (seen >= first && seen < first + fault.fail_times && failure.empty()) failure = fault.reason;
    }
    if (stuck_) running.answer = false;
    for (std::size_t e = 0; e < scenario_.events.size(); ++e) {
        const auto& event = scenario_.events[e];
        if (event.when.kind != TriggerKind::during_command) continue;
        if (!event.when.command.matches(command)) continue;
        if (++pattern_counts_[e] != event.when.occurrence) continue;
        timers_.push_back(clock_.call_at(now + event.when.delay, [this, e] {
            Pending later;
            {
                std::lock_guard inner(mutex_);
                if (shut_down_ || fired_[e]) return;
                fired_[e] = true;
                fire(scenario_.events[e], later);
            }
            emit(later);
        }));
    }
    history_[index].reason = failure;
    if (running.answer) {
        const auto id = command.id;
        running.timer = clock_.call_at(now + scenario_.duration_of(command.name), [this, id] { finish(id); });
        timers_.push_back(running.timer);
    }
    running_[command.id] = running;
}

void SimulatedRobot::finish(const std::string& id) {
    Pending pending;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_) return;
        const auto it = running_.find(id);
        if (it == running_.end()) return;
        auto& record = history_[it->second.history_index];
        running_.erase(it);
        if (stuck_) return;  // a stuck robot never reports back
        record.finished = clock_.now();
        // "after" events publish their values as the command finishes, just before its result.
        for (std::size_t e = 0; e < scenario_.events.size(); ++e) {
            const auto& event = scenario_.events[e];
            if (event.when.kind != TriggerKind::after_command || fired_[e]) continue;
            if (!event.when.command.matches(record.command)) continue;
            if (++pattern_counts_[e] != event.when.occurrence) continue;
            fired_[e] = true;
            fire(event, pending);
        }
        if (record.reason.empty()) {
            record.outcome = CommandOutcome::done;
            pending.emplace_back(CommandResult{id, CommandOutcome::done, {}});
        } else {
            record.outcome = CommandOutcome::failed;
            print_line("failed: " + record.reason);
            pending.emplace_back(CommandResult{id, CommandOutcome::failed, record.reason});
        }
    }
    emit(pending);
}

void SimulatedRobot::stop() {
    Pending pending;
    std::vector<TimerId> cancel;
    {
        std::lock_guard lock(mutex_);
        for (auto& [id, running] : running_) {
            auto& record = history_[running.history_index];
            record.outcome = CommandOutcome::failed;
            record.reason = "stopped";
            record.finished = clock_.now();
            if (running.timer != 0) cancel.push_back(running.timer);
            pending.emplace_back(CommandResult{id, CommandOutcome::failed, "stopped"});
        }
        running_.clear();
        if (!pending.empty()) print_line("stop");
    }
    for (const auto timer : cancel) clock_.cancel(timer);
    emit(pending);
}

std::vector<RunningCommand> SimulatedRobot::running() const {
    std::lock_guard lock(mutex_);
    std::vector<RunningCommand> out;
    for (const auto& [id, running] : running_) {
        const auto& record = history_[running.history_index];
        out.push_back({record.command, record.started, running.answer, running.history_index});
    }
    std::sort(out.begin(), out.end(), [](const RunningCommand& a, const RunningCommand& b) {
        return a.history_index < b.history_index;
    });
    return out;
}

std::size_t SimulatedRobot::fail_running(const std::string& reason) {
    Pending pending;
    std::vector<TimerId> cancel;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_ || stuck_) return 0;
        for (auto& [id, running] : running_) {
            auto& record = history_[running.history_index];
            record.outcome = CommandOutcome::failed;
            record.reason = reason;
            record.finished = clock_.now();
            if (running.timer != 0) cancel.push_back(running.timer);
            print_line("failed: " + reason + " (injected)");
            pending.emplace_back(CommandResult{id, CommandOutcome::failed, reason});
        }
        running_.clear();
    }
    for (const auto timer : cancel) clock_.cancel(timer);
    emit(pending);
    return pending.size();
}

std::size_t SimulatedRobot::hang_running() {
    std::vector<TimerId> cancel;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_) return 0;
        for (auto& [id, running] : running_) {
            if (!running.answer) continue;
            running.answer = false;
            if (running.timer != 0) cancel.push_back(running.timer);
            running.timer = 0;
            print_line("hangs: " + command_text(history_[running.history_index].command) + " (injected)");
        }
    }
    for (const auto timer : cancel) clock_.cancel(timer);
    return cancel.size();
}

void SimulatedRobot::set_variable(const std::string& name, const std::string& value) {
    Pending pending;
    {
        std::lock_guard lock(mutex_);
        variables_[name] = value;
        pending.emplace_back(VariableUpdate{name, value, clock_.now().count()});
    }
    emit(pending);
}

void SimulatedRobot::observe_fact(const std::string& fact) {
    const auto normalised = normalise_fact(fact);
    Pending pending;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_) return;
        for (std::size_t e = 0; e < scenario_.events.size(); ++e) {
            const auto& event = scenario_.events[e];
            if (event.when.kind != TriggerKind::fact_true || fired_[e] || event.when.fact != normalised)
                continue;
            fired_[e] = true;
            fire(event, pending);
        }
    }
    emit(pending);
}

void SimulatedRobot::shutdown() {
    std::vector<TimerId> timers;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_) return;
        shut_down_ = true;
        timers.swap(timers_);
    }
    for (const auto timer : timers) clock_.cancel(timer);
}

void SimulatedRobot::fire(const ScenarioEvent& event, Pending& out) {
    for (const auto& [name, value] : event.set) {
        variables_[name] = value;
        print_line("set " + name + " = " + value);
        out.emplace_back(VariableUpdate{name, value, clock_.now().count()});
    }
    if (event.stuck) {
        stuck_ = *event.stuck;
        print_line(stuck_ ? "stuck" : "free again");
        out.emplace_back(RobotStatus{stuck_ ? RobotState::stuck : RobotState::online,
                                     stuck_ ? "simulated: robot stuck" : "simulated: robot free again"});
    }
    for (const auto& raw : event.malformed) {
        out.emplace_back(MalformedMessage{raw, "simulated: message the robot sent garbled"});
    }
}

void SimulatedRobot::emit(Pending& events) {
    Sink sink;
    {
        std::lock_guard lock(mutex_);
        if (shut_down_) return;
        sink = sink_;
    }
    if (!sink) return;
    for (const auto& event : events) sink(event);
}

void SimulatedRobot::print_line(const std::string& text) {
    if (out_ == nullptr) return;
    *out_ << stamp() << " robot: " << text << "\n";
    out_->flush();
}

std::string SimulatedRobot::stamp() const {
    const auto ms = clock_.now().count();
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "[%6lld.%03llds]", static_cast<long long>(ms / 1000),
                  static_cast<long long>(ms % 1000));
    return buffer;
}

std::vector<ExecutedCommand> SimulatedRobot::history() const {
    std::lock_guard lock(mutex_);
    return history_;
}

std::vector<ExecutedCommand> SimulatedRobot::refused() const {
    std::lock_guard lock(mutex_);
    return refused_;
}

std::map<std::string, std::string> SimulatedRobot::variables() const {
    std::lock_guard lock(mutex_);
    return variables_;
}

bool SimulatedRobot::stuck() const {
    std::lock_guard lock(mutex_);
    return stuck_;
}

}  // namespace optio::robot::sim
