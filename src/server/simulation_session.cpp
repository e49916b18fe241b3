#include "server/simulation_session.h"

#include <algorithm>
#include <utility>

#include "core/version.h"
#include "executor/planner_source.h"
#include "executor/sim_world.h"
#include "executor/trace_jsonl.h"
#include "robot/sim/scenario.h"
#include "server/json_yaml.h"
#include "server/project.h"

namespace optio::server {

namespace {

using nlohmann::json;

// How often a studio simulation looks for a stop request from another studio.
constexpr std::chrono::milliseconds STOP_REQUEST_POLL{200};
// Planner time limit per (re)plan, as `optio run`'s default.
constexpr double PLAN_TIME_LIMIT_SECONDS = 10.0;

bool ends_a_command(executor::EventKind kind) {
    using executor::EventKind;
    return kind == EventKind::command_done || kind == EventKind::command_failed ||
           kind == EventKind::command_timeout || kind == EventKind::command_cancelled;
}

// move("hall_call"): a scenario command pattern that matches exactly this
// name and argument list (arguments quoted, so commas and spaces survive).
std::string exact_pattern(const robot::LowCommand& command) {
    std::string out = command.name + "(";
    for (std::size_t i = 0; i < command.args.size(); ++i) {
        std::string quoted;
        for (char c : command.args[i]) {
            if (c == '"' || c == '\\') quoted += '\\';
            quoted += c;
        }
        out += (i == 0 ? "\"" : ", \"") + quoted + "\"";
    }
    return out + ")";
}

std::string duration_text(std::int64_t ms) {
    return std::to_string(std::max<std::int64_t>(ms, 0)) + "ms";
}

}  // namespace

Result<std::unique_ptr<SimulationSession>> SimulationSession::start(const SimulationSpec& spec) {
    std::unique_ptr<SimulationSession> session(new SimulationSession());
    session->spec_ = spec;
    auto loaded = executor::load_mission(spec.use_case_path, spec.problem);
    if (!loaded.ok()) return loaded.diagnostics();
    session->loaded_ = std::move(loaded).value();
    const executor::Mission& mission = session->loaded_.mission;
    if (auto refused = executor::check_mission(mission); refused.has_errors()) return refused;

    planner::PlanOptions plan_options;
    plan_options.time_limit_seconds = PLAN_TIME_LIMIT_SECONDS;
    auto planner = executor::ReplannerSource::create(mission, plan_options);
    if (!planner.ok()) return planner.diagnostics();
    session->planner_ = std::move(planner).value();

    robot::sim::Scenario scenario;
    if (!spec.scenario_path.empty()) {
        auto read = robot::sim::read_scenario_file(spec.scenario_path);
        if (!read.ok()) return read.diagnostics();
        scenario = std::move(read).value();
    }
    if (scenario.world.empty()) scenario.world = executor::default_sim_world(mission);

    auto history = executor::RunHistory::open(spec.history_path);
    if (!history.ok()) return history.diagnostics();
    session->history_ = std::move(history).value();

    session->clock_ = std::make_unique<PacedClock>(spec.speed, spec.paused);
    session->sim_ = std::make_unique<robot::sim::SimulatedRobot>(*session->clock_, std::move(scenario));
    session->sim_->set_repertoire(executor::sim_repertoire(mission.catalogue));
    session->link_ = std::make_unique<robot::SimLink>(*session->sim_);

    executor::RunRecord record;
    record.use_case = mission.use_case;
    record.problem = mission.problem_name;
    record.robot = session->link_->describe();
    record.planner = session->planner_->describe();
    record.optio_version = std::string(optio::version()) + " (" + optio::git_revision() + ")";
    record.origin = "studio";
    session->id_ = session->history_->begin(record);

    executor::RunOptions options;
    options.run_id = "run" + std::to_string(session->id_);
    session->run_ = std::make_unique<executor::BackgroundRun>(mission, *session->planner_, *session->link_,
                                                              *session->clock_, options);
    SimulationSession* self = session.get();
    session->run_->subscribe([self](const executor::RunEvent& event) { self->on_event(event); });
    session->run_->start();
    session->finisher_ = std::thread([self] {
        const auto result = self->run_->wait();
        std::string error;
        try {
            self->history_->finish(self->id_, result);
        } catch (const std::exception& failure) {
            error = failure.what();
        }
        self->link_->disconnect();
        self->sim_->shutdown();
        {
            std::lock_guard lock(self->mutex_);
            if (!error.empty() && self->history_error_.empty()) self->history_error_ = error;
            self->finished_ = true;
        }
        self->changed_.notify_all();
    });
    session->stop_requests_ = std::make_unique<executor::StopRequestWatcher>(
        spec.history_path, session->id_, STOP_REQUEST_POLL,
        [self](const std::string& reason) { self->stop(reason); });
    return session;
}

SimulationSession::~SimulationSession() {
    stop_requests_.reset();
    if (clock_) clock_->release();
    if (run_) run_->stop("the studio closed the simulation");
    if (clock_) clock_->interrupt();
    if (finisher_.joinable()) finisher_.join();
}

void SimulationSession::on_event(const executor::RunEvent& event) {
    if (event.kind == executor::EventKind::facts_changed) {
        for (const auto& fact : event.added) sim_->observe_fact(fact);
    }
    bool pause_now = false;
    {
        std::lock_guard lock(mutex_);
        events_.emplace_back(static_cast<std::int64_t>(event.sequence), executor::event_to_json(event));
        if (stepping_ && ends_a_command(event.kind)) {
            stepping_ = false;
            pause_now = true;
        }
    }
    // On the run's thread: the clock holds at the run's next wait, right after this command.
    if (pause_now) {
        clock_->pause();
        bump_control();
    }
    // This studio's streams first; then the history, for everyone else (and the record).
    changed_.notify_all();
    try {
        history_->record(id_, event);
    } catch (const std::exception& failure) {
        std::lock_guard lock(mutex_);
        if (history_error_.empty()) history_error_ = failure.what();
    }
}

void SimulationSession::bump_control() {
    {
        std::lock_guard lock(mutex_);
        ++control_generation_;
    }
    changed_.notify_all();
}

SimulationSession::Control SimulationSession::control() const {
    Control control;
    control.paused = clock_->paused();
    control.speed = clock_->speed();
    control.t_ms = clock_->now().count();
    std::lock_guard lock(mutex_);
    control.generation = control_generation_;
    return control;
}

void SimulationSession::pause() {
    {
        std::lock_guard lock(mutex_);
        stepping_ = false;
    }
    clock_->pause();
    bump_control();
}

void SimulationSession::resume() {
    {
        std::lock_guard lock(mutex_);
        stepping_ = false;
    }
    clock_->resume();
    bump_control();
}

void SimulationSession::step() {
    {
        std::lock_guard lock(mutex_);
        stepping_ = true;
    }
    clock_->resume();
    bump_control();
}

void SimulationSession::set_speed(int speed) {
    clock_->set_speed(speed);
    bump_control();
}

void SimulationSession::stop(const std::string& reason) {
    // A stopping run must be able to end: no more pacing or pausing.
    clock_->release();
    run_->stop(reason);
    clock_->interrupt();
    bump_control();
}

void SimulationSession::locate(Injection& injection) const {
    injection.at_ms = clock_->now().count();
    const auto running = sim_->running();
    if (running.empty()) return;
    const auto& current = running.back();
    const auto history = sim_->history();
    int occurrence = 0;
    for (std::size_t i = 0; i <= current.history_index && i < history.size(); ++i) {
        const auto& command = history[i].command;
        occurrence += command.name == current.command.name && command.args == current.command.args;
    }
    injection.command = exact_pattern(current.command);
    injection.occurrence = occurrence;
    injection.delay_ms = injection.at_ms - current.started.count();
}

bool SimulationSession::inject_variable(const std::string& name, const std::string& value, Injection& done) {
    if (finished()) return false;
    done = Injection{};
    done.kind = Injection::Kind::set;
    done.variable = name;
    done.value = value;
    locate(done);
    sim_->set_variable(name, value);
    clock_->interrupt();
    {
        std::lock_guard lock(mutex_);
        injections_.push_back(done);
    }
    return true;
}

std::size_t SimulationSession::inject_command(Injection::Kind kind, const std::string& reason,
                                              Injection& done) {
    if (finished()) return 0;
    done = Injection{};
    done.kind = kind;
    done.reason = reason;
    locate(done);
    const std::size_t count =
        kind == Injection::Kind::fail ? sim_->fail_running(reason) : sim_->hang_running();
    if (count == 0) return 0;
    clock_->interrupt();
    {
        std::lock_guard lock(mutex_);
        injections_.push_back(done);
    }
    return count;
}

bool SimulationSession::injection_room() const {
    std::lock_guard lock(mutex_);
    return injections_.size() < MAX_INJECTIONS;
}

std::vector<Injection> SimulationSession::injections() const {
    std::lock_guard lock(mutex_);
    return injections_;
}

SimulationSession::Feed SimulationSession::wait_events(std::int64_t after, std::uint64_t seen_generation,
                                                       std::chrono::milliseconds timeout) const {
    // Events are kept in seq order (1, 2, ...): the first after `after` is found by binary search.
    const auto newer = [after](const std::vector<std::pair<std::int64_t, std::string>>& events) {
        return std::upper_bound(events.begin(), events.end(), after,
                                [](std::int64_t seq, const auto& event) { return seq < event.first; });
    };
    Feed feed;
    {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, timeout, [&] {
            return finished_ || control_generation_ != seen_generation || newer(events_) != events_.end();
        });
        feed.events.assign(newer(events_), events_.end());
        feed.finished = finished_;
    }
    feed.control = control();
    return feed;
}

bool SimulationSession::finished() const {
    std::lock_guard lock(mutex_);
    return finished_;
}

std::string SimulationSession::history_error() const {
    std::lock_guard lock(mutex_);
    return history_error_;
}

json SimulationSession::recorded_scenario(const std::string& name) const {
    json scenario = json::object();
    if (!spec_.scenario_path.empty()) {
        std::string text;
        try {
            text = read_file_text(spec_.scenario_path);
        } catch (const std::exception&) {
            text.clear();  // removed since the run started: only the injections are recorded
        }
        if (!text.empty()) {
            json original = yaml_to_json(text);
            if (original.is_object()) scenario = std::move(original);
        }
    }
    scenario["name"] = name;
    scenario["description"] = "recorded in the studio from run " + std::to_string(id_) +
                              (spec_.scenario_name.empty() ? "" : " of scenario " + spec_.scenario_name);
    if (!scenario.contains("events") || !scenario["events"].is_array()) scenario["events"] = json::array();
    if (!scenario.contains("faults") || !scenario["faults"].is_array()) scenario["faults"] = json::array();
    for (const auto& injection : injections()) {
        if (injection.kind == Injection::Kind::set) {
            json when = injection.occurrence > 0 ? json{{"during", injection.command},
                                                        {"nth", injection.occurrence},
                                                        {"delay", duration_text(injection.delay_ms)}}
                                                 : json{{"at", duration_text(injection.at_ms)}};
            scenario["events"].push_back({{"when", when}, {"set", {{injection.variable, injection.value}}}});
        } else {
            json fault = {{"command", injection.command}, {"nth", injection.occurrence}};
            if (injection.kind == Injection::Kind::fail) {
                fault["fail"] = 1;
                fault["reason"] = injection.reason;
            } else {
                fault["never_answer"] = true;
            }
            scenario["faults"].push_back(fault);
        }
    }
    if (scenario["events"].empty()) scenario.erase("events");
    if (scenario["faults"].empty()) scenario.erase("faults");
    return scenario;
}

}  // namespace optio::server
