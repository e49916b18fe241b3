#include "service/service.h"

#include <algorithm>

#include "core/text.h"
#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "executor/run_history.h"
#include "service/arbiter.h"
#include "service/mission_json.h"
#include "service/store.h"
#include "service/world.h"
#include "usecase/robot_profile.h"

namespace optio::service {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t MAX_EVENTS_KEPT = 10'000;  // in memory, for events_since; all are in the store

Diagnostic service_error(std::string code, std::string message, std::string element = {}) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.message = std::move(message);
    diagnostic.element = std::move(element);
    return diagnostic;
}

// The extension's "--object:N:C" spans, named as the request's JSON fields: "$.objects[N-1]:1:C";
// a parameter's "--param" is its key: "$.parameters.patient".
void locate_in_request(DiagnosticList& diagnostics) {
    static const std::map<std::string, std::string> fields = {
        {"--object", "objects"}, {"--init", "init"}, {"--goal", "goals"}};
    for (auto& diagnostic : diagnostics.items()) {
        if (diagnostic.span.file == "--param") {
            diagnostic.span = SourceSpan{};
            diagnostic.span.file = "$.parameters." + diagnostic.element;
            continue;
        }
        const auto it = fields.find(diagnostic.span.file);
        if (it == fields.end() || diagnostic.span.line == 0) continue;
        diagnostic.span.file = "$." + it->second + "[" + std::to_string(diagnostic.span.line - 1) + "]";
        diagnostic.span.line = 1;
    }
}

std::string request_key(const MissionRequest& request, const std::string& profile_dir) {
    std::string key = request.use_case + "\n" + request.problem + "\n" + profile_dir;
    for (const auto& [name, value] : request.parameters) key += "\n=" + name + "=" + value;
    for (const auto* list : {&request.objects, &request.init, &request.goals}) {
        key += "\n#";
        for (const auto& item : *list) key += "\n" + item;
    }
    return key;
}

std::string minutes_text(std::int64_t ms) {
    const auto minutes = (ms + 59'999) / 60'000;
    return minutes < 1 ? "under a minute" : std::to_string(minutes) + " min";
}

}  // namespace

// One robot: its link, what it can do, and what it is doing.
struct Service::Slot {
    RobotSpec spec;
    std::set<std::string> low_actions;  // empty with no profile: can do anything
    bool has_profile = false;
    bool online = true;
    std::int64_t running = 0;
    Time running_until = 0;  // estimated end of the running mission
    executor::Execution* execution = nullptr;
    Intent intent = Intent::none;
    std::int64_t intent_for = 0;  // the mission that takes over
    std::vector<std::string> world;
    std::map<std::string, std::string> variables;
    bool idle_done = false;         // the idle use case ran since the last mission
    bool condition_served = false;  // the idle condition holds and the idle use case ran for it
    std::thread thread;
};

const char* to_string(MissionState state) {
    switch (state) {
        case MissionState::queued: return "queued";
        case MissionState::running: return "running";
        case MissionState::suspended: return "suspended";
        case MissionState::paused: return "paused";
        case MissionState::done: return "done";
        case MissionState::fallback: return "fallback";
        case MissionState::failed: return "failed";
        case MissionState::cancelled: return "cancelled";
        case MissionState::missed: return "missed";
        case MissionState::abandoned: return "abandoned";
    }
    return "failed";
}

std::optional<MissionState> mission_state_from(const std::string& text) {
    for (const auto state :
         {MissionState::queued, MissionState::running, MissionState::suspended, MissionState::paused,
          MissionState::done, MissionState::fallback, MissionState::failed, MissionState::cancelled,
          MissionState::missed, MissionState::abandoned}) {
        if (text == to_string(state)) return state;
    }
    return std::nullopt;
}

bool is_final(MissionState state) {
    return state == MissionState::done || state == MissionState::fallback || state == MissionState::failed ||
           state == MissionState::cancelled || state == MissionState::missed ||
           state == MissionState::abandoned;
}

Result<std::unique_ptr<Service>> Service::open(ServiceOptions options, robot::Clock& clock) {
    if (!fs::is_directory(options.project / "usecases")) {
        Diagnostic diagnostic =
            service_error("service.no-project",
                          "'" + options.project.string() + "' is not a project: it has no usecases/ folder");
        diagnostic.span.file = options.project.string();
        return diagnostic;
    }
    auto config = read_service_config((options.project / "service.yaml").string());
    if (!config.ok()) return config.diagnostics();
    if (options.store_path.empty())
        options.store_path = (options.project / ".optio" / "service.sqlite").string();
    if (options.history_path.empty())
        options.history_path = (options.project / ".optio" / "runs.sqlite").string();
    auto store = MissionStore::open(options.store_path);
    if (!store.ok()) return store.diagnostics();
    std::unique_ptr<Service> service(
        new Service(std::move(options), clock, std::move(config).value(), std::move(store).value()));
    if (service->options_.history_path != "-") {
        auto history = executor::RunHistory::open(service->options_.history_path);
        if (!history.ok()) return history.diagnostics();
        service->history_ = std::move(history).value();
    }
    {
        std::lock_guard lock(service->mutex_);
        service->up_since_ = service->now();
    }
    service->schedule_path_ = (service->options_.project / "schedule.yaml").string();
    auto schedule = read_schedule(service->schedule_path_, [&service](const ScheduleEntry& entry) {
        auto loaded = service->load(entry.request, {});
        return loaded.ok() ? DiagnosticList{} : loaded.diagnostics();
    });
    if (!schedule.ok()) return schedule.diagnostics();
    {
        std::lock_guard lock(service->mutex_);
        service->schedule_ = std::move(schedule).value();
        service->open_schedule_locked();
    }
    if (service->config_.idle) {
        MissionRequest idle;
        idle.use_case = service->config_.idle->use_case;
        idle.problem = service->config_.idle->problem;
        auto loaded = service->load(idle, {});
        if (!loaded.ok()) return loaded.diagnostics();
    }
    service->restore();
    return service;
}

Service::Service(ServiceOptions options, robot::Clock& clock, ServiceConfig config,
                 std::unique_ptr<MissionStore> store)
    : options_(std::move(options)), clock_(clock), config_(std::move(config)), store_(std::move(store)) {}

Service::~Service() {
    stop();
    std::vector<robot::TimerId> timers;
    {
        std::lock_guard lock(mutex_);
        timers.swap(timers_);
    }
    for (const auto id : timers) clock_.cancel(id);
}

Time Service::now() const {
    return options_.epoch + clock_.now().count();
}

// After a restart: what was running was interrupted, and follows its use case's policy.
void Service::restore() {
    std::vector<std::string> damaged;
    auto stored = store_->missions(&damaged);
    std::lock_guard lock(mutex_);
    sequence_ = store_->last_sequence();
    next_id_ = store_->max_mission_id() + 1;
    estimates_ = store_->estimates();
    for (const auto& name : damaged)
        emit_locked("warning", 0, {}, "the store's record of " + name + " is damaged; left out");
    for (auto& mission : stored) {
        if (mission.state == MissionState::running) {
            const auto policy = config_.policy_of(mission.request.use_case);
            if (mission.idle) {
                mission.state = MissionState::cancelled;
                mission.outcome = "interrupted (the service stopped); the idle use case is not resumed";
                mission.finished_at = now();
            } else if (policy.policy == Policy::abandon) {
                mission.state = MissionState::suspended;
                mission.abandon_pending = true;
                mission.outcome = "interrupted (the service stopped): policy abandon, pursuing its fallback";
            } else {
                mission.state = MissionState::suspended;
                mission.outcome = "interrupted (the service stopped): resumed from its last safe point";
            }
            emit_locked("interrupted", mission.id, mission.robot,
                        mission.label + " was running when the service stopped: " + mission.outcome);
            store_->save(mission);
        }
        if (!is_final(mission.state)) {
            // What the use case's rules need, for capability checks.
            const auto request = mission.request;
            mutex_.unlock();
            auto loaded = load(request, {});
            mutex_.lock();
            if (!loaded.ok()) {
                mission.state = MissionState::failed;
                mission.outcome = "no longer valid: " + first_error(loaded.diagnostics()).message;
                mission.finished_at = now();
                store_->save(mission);
                emit_locked("failed", mission.id, mission.robot, mission.label + " " + mission.outcome);
            }
        }
        missions_[mission.id] = mission;
        arm_timers_locked(mission);
    }
    if (!stored.empty()) {
        std::size_t open = 0;
        for (const auto& [id, mission] : missions_) open += is_final(mission.state) ? 0 : 1;
        emit_locked("restored", 0, {},
                    "restored " + std::to_string(stored.size()) + " missions from the store, " +
                        std::to_string(open) + " still to do");
    }
}

Result<bool> Service::add_robot(RobotSpec spec) {
    auto slot = std::make_unique<Slot>();
    if (!spec.profile_dir.empty()) {
        auto profile = usecase::read_robot_profile(spec.profile_dir);
        if (!profile.ok()) return profile.diagnostics();
        for (const auto& action : profile->catalogue.low_actions) slot->low_actions.insert(action.name);
        slot->has_profile = true;
    }
    {
        std::lock_guard lock(mutex_);
        if (started_)
            return service_error("service.robots-fixed", "robots are added before the service runs");
        for (const auto& other : slots_)
            if (other->spec.name == spec.name)
                return service_error("service.duplicate-robot",
                                     "a robot named '" + spec.name + "' is already served");
        slot->spec = spec;
        const auto worlds = store_->worlds();
        if (const auto it = worlds.find(spec.name); it != worlds.end()) slot->world = it->second;
        slots_.push_back(std::move(slot));
    }
    Slot& added = *slots_.back();
    // Between runs the service still hears the robot: its values (the idle condition) and its status.
    spec.link->set_event_handler(
        [this, &added](const robot::RobotEvent& event) { robot_event(added, event); });
    try {
        spec.link->connect();
    } catch (const std::exception& error) {
        std::lock_guard lock(mutex_);
        added.online = false;
        emit_locked("robot_offline", 0, spec.name, spec.name + " is unreachable: " + error.what());
    }
    deliver();
    return true;
}

void Service::robot_event(Slot& slot, const robot::RobotEvent& event) {
    {
        std::lock_guard lock(mutex_);
        if (const auto* update = std::get_if<robot::VariableUpdate>(&event)) {
            slot.variables[update->name] = update->value;
        } else if (const auto* status = std::get_if<robot::RobotStatus>(&event)) {
            const bool online = status->state != robot::RobotState::offline;
            if (online != slot.online) {
                slot.online = online;
                if (online) {
                    emit_locked("robot_online", 0, slot.spec.name, slot.spec.name + " is back online");
                } else {
                    give_back_locked(slot);
                }
            }
        }
    }
    changed_.notify_all();
    deliver();
}

// A robot gone offline gives back the missions queued for it that any capable robot may run.
void Service::give_back_locked(Slot& slot) {
    int given = 0;
    for (auto& [id, mission] : missions_) {
        if (mission.robot != slot.spec.name || !mission.request.robot.empty() || is_final(mission.state) ||
            mission.state == MissionState::running)
            continue;
        mission.robot.clear();
        save_locked(mission);
        ++given;
    }
    emit_locked("robot_offline", 0, slot.spec.name,
                slot.spec.name + " is offline; it gives back " + std::to_string(given) + " queued missions");
}

Result<std::shared_ptr<const executor::LoadedMission>> Service::load(const MissionRequest& request,
                                                                     const std::string& profile_dir) {
    const auto key = request_key(request, profile_dir);
    {
        std::lock_guard lock(mutex_);
        if (const auto it = loaded_.find(key); it != loaded_.end()) return it->second;
    }
    if (!is_project_name(request.use_case)) {
        return service_error("service.unknown-use-case", "'" + request.use_case + "' is not a use case id",
                             "usecase");
    }
    const auto file = options_.project / "usecases" / (request.use_case + ".yaml");
    if (!fs::is_regular_file(file)) {
        std::vector<std::string> known;
        std::error_code error;
        for (const auto& entry : fs::directory_iterator(options_.project / "usecases", error))
            if (entry.path().extension() == ".yaml") known.push_back(entry.path().stem().string());
        std::sort(known.begin(), known.end());
        auto diagnostic = service_error("service.unknown-use-case",
                                        "no use case '" + request.use_case + "' in the project", "usecase");
        diagnostic.span.file = "$.usecase";
        if (const auto close = closest_match(request.use_case, known); !close.empty())
            diagnostic.notes.push_back("did you mean '" + close + "'?");
        std::string all;
        for (const auto& name : known) all += (all.empty() ? "" : ", ") + name;
        diagnostic.notes.push_back("use cases: " + all);
        return diagnostic;
    }
    usecase::ProblemExtension extension{request.problem, {}, request.objects, request.init, request.goals};
    for (const auto& [name, value] : request.parameters) extension.parameters.push_back(name + "=" + value);
    auto loaded = executor::load_mission(file.string(), request.problem, profile_dir, extension);
    if (!loaded.ok()) {
        auto diagnostics = loaded.diagnostics();
        locate_in_request(diagnostics);
        return diagnostics;
    }
    if (auto refused = executor::check_mission(loaded->mission); refused.has_errors()) return refused;
    std::set<std::string> needs;
    for (const auto& rule : loaded->mission.rules.high_to_low)
        for (const auto& low : rule.lows) needs.insert(low.name);
    auto shared = std::make_shared<const executor::LoadedMission>(std::move(loaded).value());
    std::lock_guard lock(mutex_);
    if (loaded_.size() > 256) loaded_.clear();
    loaded_[key] = shared;
    needs_[request.use_case] = std::move(needs);
    return shared;
}

bool Service::capable(const Slot& slot, const std::string& use_case) const {
    if (!slot.has_profile) return true;
    const auto it = needs_.find(use_case);
    if (it == needs_.end()) return false;
    return std::all_of(it->second.begin(), it->second.end(),
                       [&](const std::string& command) { return slot.low_actions.count(command) > 0; });
}

std::int64_t Service::estimate_of(const std::string& use_case) const {
    if (const auto it = estimates_.find(use_case); it != estimates_.end()) return it->second;
    return config_.policy_of(use_case).estimate_ms;
}

Result<MissionRecord> Service::check(MissionRequest request) {
    std::string profile_dir;
    {
        std::lock_guard lock(mutex_);
        if (!request.robot.empty()) {
            const auto it = std::find_if(slots_.begin(), slots_.end(),
                                         [&](const auto& slot) { return slot->spec.name == request.robot; });
            if (it == slots_.end()) {
                std::vector<std::string> names;
                for (const auto& slot : slots_) names.push_back(slot->spec.name);
                auto diagnostic = service_error("service.unknown-robot",
                                                "no robot named '" + request.robot + "' is served", "robot");
                diagnostic.span.file = "$.robot";
                if (const auto close = closest_match(request.robot, names); !close.empty())
                    diagnostic.notes.push_back("did you mean '" + close + "'?");
                return diagnostic;
            }
        }
    }
    auto loaded = load(request, profile_dir);
    if (!loaded.ok()) return loaded.diagnostics();
    std::lock_guard lock(mutex_);
    const auto policy = config_.policy_of(request.use_case);
    MissionRecord mission;
    mission.request = request;
    mission.priority = request.priority.value_or(policy.priority);
    mission.label = label_of_locked(request);
    mission.estimate_ms = estimate_of(request.use_case);
    mission.accepted_at = now();
    bool any_capable = false;
    for (const auto& slot : slots_) {
        if (!request.robot.empty() && slot->spec.name != request.robot) continue;
        any_capable = any_capable || capable(*slot, request.use_case);
    }
    if (!slots_.empty() && !any_capable) {
        if (request.robot.empty())
            return service_error(
                "service.no-capable-robot",
                "no robot can do " + request.use_case + ": none has every low action its rules send",
                "robot");
        // Named robot: say which commands its LowActions.csv lacks, at the request's field.
        std::string missing;
        const auto needs = needs_.find(request.use_case);
        for (const auto& slot : slots_) {
            if (slot->spec.name != request.robot || needs == needs_.end()) continue;
            for (const auto& command : needs->second)
                if (slot->low_actions.count(command) == 0) missing += (missing.empty() ? "" : ", ") + command;
        }
        auto diagnostic =
            service_error("service.no-capable-robot",
                          request.robot + " cannot do " + request.use_case + ": its LowActions lack " +
                              (missing.empty() ? "a command the rules send" : missing),
                          "robot");
        diagnostic.span.file = "$.robot";
        return diagnostic;
    }
    if (request.deadline) {
        const Time start =
            std::max(mission.accepted_at, request.earliest_start.value_or(mission.accepted_at));
        if (*request.deadline < start + mission.estimate_ms) {
            auto diagnostic =
                service_error("service.impossible-deadline",
                              "the deadline " + iso_text(*request.deadline) +
                                  " comes before the mission can end: it starts at " + iso_text(start) +
                                  " at the earliest and takes about " + minutes_text(mission.estimate_ms),
                              "deadline");
            diagnostic.span.file = "$.deadline";
            return diagnostic;
        }
    }
    return mission;
}

std::string Service::label_of_locked(const MissionRequest& request) const {
    const auto policy = config_.policy_of(request.use_case);
    return !request.label.empty()       ? request.label
           : !request.requester.empty() ? policy.label + " for " + request.requester
                                        : policy.label;
}

bool Service::serves_locked(const std::string& robot) const {
    return std::any_of(slots_.begin(), slots_.end(),
                       [&](const auto& slot) { return slot->spec.name == robot; });
}

Result<MissionRecord> Service::request(MissionRequest request) {
    auto checked = check(std::move(request));
    if (!checked.ok()) {
        {
            std::lock_guard lock(mutex_);
            emit_locked("refused", 0, {}, "refused a request: " + first_error(checked.diagnostics()).message);
        }
        deliver();
        return checked;
    }
    MissionRecord mission;
    {
        std::lock_guard lock(mutex_);
        mission = std::move(checked).value();
        mission.id = next_id_++;
        save_locked(mission);
        missions_[mission.id] = mission;
        arm_timers_locked(mission);
        std::string when =
            mission.request.earliest_start ? " from " + clock_text(*mission.request.earliest_start) : "";
        if (mission.request.deadline) when += ", deadline " + clock_text(*mission.request.deadline);
        emit_locked(
            "accepted", mission.id, mission.request.robot,
            "accepted " + mission.label + " (priority " + std::to_string(mission.priority) + ")" + when);
        review_locked();
    }
    changed_.notify_all();
    deliver();
    return mission;
}

Result<MissionRecord> Service::change_mission(std::int64_t id, const MissionChange& change) {
    MissionRecord copy;
    {
        std::lock_guard lock(mutex_);
        const auto it = missions_.find(id);
        if (it == missions_.end())
            return service_error("service.unknown-mission", "no mission " + std::to_string(id));
        if (auto refused = change(it->second)) return *refused;
        copy = it->second;
    }
    changed_.notify_all();
    deliver();
    return copy;
}

Result<MissionRecord> Service::cancel(std::int64_t id, const std::string& by) {
    return change_mission(id, [&](MissionRecord& mission) -> std::optional<Diagnostic> {
        if (is_final(mission.state))
            return service_error("service.mission-final",
                                 "mission " + std::to_string(id) + " is already " + to_string(mission.state));
        if (mission.state == MissionState::running) {
            for (auto& slot : slots_) {
                if (slot->running != id) continue;
                slot->intent = Intent::cancel;
                if (slot->execution) slot->execution->request_stop("cancelled by " + by);
            }
            emit_locked("cancelling", id, mission.robot,
                        "cancelling " + mission.label + " (asked by " + by + ")");
            return std::nullopt;
        }
        mission.state = MissionState::cancelled;
        mission.outcome = "cancelled by " + by;
        mission.finished_at = now();
        save_locked(mission);
        emit_locked("cancelled", id, mission.robot, mission.label + " cancelled by " + by);
        return std::nullopt;
    });
}

Result<MissionRecord> Service::pause(std::int64_t id) {
    return change_mission(id, [&](MissionRecord& mission) -> std::optional<Diagnostic> {
        if (mission.state == MissionState::running) {
            for (auto& slot : slots_)
                if (slot->running == id) slot->intent = Intent::pause;
            mission.pause_requested = true;
            save_locked(mission);
            emit_locked("pausing", id, mission.robot, mission.label + " pauses at the next safe point");
            return std::nullopt;
        }
        if (mission.state != MissionState::queued && mission.state != MissionState::suspended)
            return service_error(
                "service.mission-final",
                "mission " + std::to_string(id) + " is " + to_string(mission.state) + ": nothing to pause");
        mission.state = MissionState::paused;
        save_locked(mission);
        emit_locked("paused", id, mission.robot, mission.label + " paused");
        return std::nullopt;
    });
}

Result<MissionRecord> Service::resume(std::int64_t id) {
    return change_mission(id, [&](MissionRecord& mission) -> std::optional<Diagnostic> {
        if (mission.state != MissionState::paused && !mission.pause_requested)
            return service_error("service.not-paused", "mission " + std::to_string(id) + " is " +
                                                           to_string(mission.state) + ", not paused");
        if (mission.state == MissionState::paused) {
            mission.state = mission.resume_facts.empty() ? MissionState::queued : MissionState::suspended;
        } else {
            for (auto& slot : slots_)
                if (slot->running == id && slot->intent == Intent::pause) slot->intent = Intent::none;
        }
        mission.pause_requested = false;
        save_locked(mission);
        emit_locked("resumed", id, mission.robot, mission.label + " may go on");
        review_locked();
        return std::nullopt;
    });
}

Result<MissionRecord> Service::reprioritise(std::int64_t id, int priority) {
    return change_mission(id, [&](MissionRecord& mission) -> std::optional<Diagnostic> {
        if (is_final(mission.state))
            return service_error("service.mission-final",
                                 "mission " + std::to_string(id) + " is already " + to_string(mission.state));
        const int before = mission.priority;
        mission.priority = priority;
        mission.waits_reported.clear();
        save_locked(mission);
        emit_locked(
            "reprioritised", id, mission.robot,
            mission.label + ": priority " + std::to_string(before) + " -> " + std::to_string(priority));
        review_locked();
        return std::nullopt;
    });
}

std::vector<MissionRecord> Service::missions() const {
    std::lock_guard lock(mutex_);
    std::vector<MissionRecord> out;
    for (const auto& [id, mission] : missions_) out.push_back(mission);
    return out;
}

std::optional<MissionRecord> Service::mission(std::int64_t id) const {
    std::lock_guard lock(mutex_);
    const auto it = missions_.find(id);
    if (it == missions_.end()) return std::nullopt;
    return it->second;
}

std::vector<RobotView> Service::robots() const {
    std::lock_guard lock(mutex_);
    std::vector<RobotView> out;
    for (const auto& slot : slots_) {
        RobotView view{slot->spec.name, slot->spec.link->describe(), slot->online, slot->running, {},
                       slot->variables};
        for (const auto& [id, mission] : missions_) {
            if (mission.robot == slot->spec.name && !is_final(mission.state) &&
                mission.state != MissionState::running)
                view.queue.push_back(id);
        }
        out.push_back(std::move(view));
    }
    return out;
}

std::vector<ServiceEvent> Service::events_since(std::uint64_t after, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return sequence_ > after || stopping_; });
    std::vector<ServiceEvent> out;
    if (sequence_ > after && (events_.empty() || events_.front().sequence > after + 1)) {
        // Older than what is kept in memory: from the store.
        out = store_->events(after, MAX_EVENTS_KEPT);
        return out;
    }
    for (const auto& event : events_)
        if (event.sequence > after) out.push_back(event);
    return out;
}

void Service::subscribe(std::function<void(const ServiceEvent&)> subscriber) {
    std::lock_guard lock(delivery_);
    subscribers_.push_back(std::move(subscriber));
}

void Service::emit_locked(const std::string& kind, std::int64_t mission, const std::string& robot,
                          std::string message) {
    ServiceEvent event{++sequence_, now(), kind, mission, robot, std::move(message)};
    store_->append(event);
    events_.push_back(event);
    if (events_.size() > MAX_EVENTS_KEPT)
        events_.erase(events_.begin(), events_.begin() + MAX_EVENTS_KEPT / 10);
    outbox_.push_back(std::move(event));
}

void Service::deliver() {
    // A subscriber that calls the service comes back here on the same thread: the outer loop delivers those
    // too.
    thread_local bool delivering = false;
    if (delivering) return;
    std::lock_guard in_order(delivery_);
    delivering = true;
    struct Reset {
        bool& flag;
        ~Reset() { flag = false; }
    } reset{delivering};
    while (true) {
        std::vector<ServiceEvent> events;
        {
            std::lock_guard lock(mutex_);
            events.swap(outbox_);
        }
        if (events.empty()) break;
        changed_.notify_all();
        for (const auto& event : events)
            for (const auto& subscriber : subscribers_) subscriber(event);
    }
}

void Service::save_locked(const MissionRecord& mission) {
    store_->save(mission);
}

void Service::arm_timers_locked(const MissionRecord& mission) {
    if (is_final(mission.state)) return;
    for (const auto& at : {mission.request.earliest_start, mission.request.deadline}) {
        if (!at || *at <= now()) continue;
        timers_.push_back(clock_.call_at(robot::Millis(*at - options_.epoch), [this] {
            {
                std::lock_guard lock(mutex_);
                review_locked();
            }
            changed_.notify_all();
            deliver();
        }));
    }
}

std::vector<const MissionRecord*> Service::waiting_locked() const {
    std::vector<const MissionRecord*> out;
    for (const auto& [id, mission] : missions_)
        if (mission.state == MissionState::queued || mission.state == MissionState::suspended)
            out.push_back(&mission);
    return out;
}

void Service::review_locked() {
    const Time at = now();
    review_deadlines_locked(at);
    for (auto& slot : slots_)
        if (slot->running) review_running_locked(*slot, at);
}

Time Service::projected_start_locked(const MissionRecord& mission, Time at) const {
    Time best = std::numeric_limits<Time>::max();
    const Time ready = std::max(at, mission.request.earliest_start.value_or(at));
    for (const auto& slot : slots_) {
        if (!slot->online) continue;
        const bool mine = mission.robot.empty()
                              ? (mission.request.robot.empty() ? capable(*slot, mission.request.use_case)
                                                               : mission.request.robot == slot->spec.name)
                              : mission.robot == slot->spec.name;
        if (!mine) continue;
        Time start = ready;
        if (slot->running) {
            const auto it = missions_.find(slot->running);
            const bool takes_over = it != missions_.end() && mission.priority > it->second.priority &&
                                    config_.policy_of(it->second.request.use_case).policy != Policy::queue;
            if (!takes_over) start = std::max(start, slot->running_until);
        }
        // Those that go first on this robot.
        for (const auto* other : waiting_locked()) {
            if (other->id == mission.id || !runs_before(*other, mission)) continue;
            if (!other->robot.empty() && other->robot != slot->spec.name) continue;
            if (!other->request.robot.empty() && other->request.robot != slot->spec.name) continue;
            if (other->request.earliest_start.value_or(0) > start) continue;
            start += other->estimate_ms;
        }
        best = std::min(best, start);
    }
    return best;
}

void Service::review_deadlines_locked(Time at) {
    for (auto& [id, mission] : missions_) {
        if (!mission.request.deadline) continue;
        if (mission.state != MissionState::queued && mission.state != MissionState::suspended &&
            mission.state != MissionState::paused)
            continue;
        const Time deadline = *mission.request.deadline;
        if (deadline <= at) {
            mission.state = MissionState::missed;
            mission.finished_at = at;
            mission.outcome = "its deadline " + clock_text(deadline) + " passed before it could " +
                              (mission.runs ? "go on" : "start");
            save_locked(mission);
            emit_locked("missed", id, mission.robot, mission.label + " missed: " + mission.outcome);
            continue;
        }
        if (mission.deadline_warned) continue;
        const Time start = projected_start_locked(mission, at);
        if (start == std::numeric_limits<Time>::max() || start + mission.estimate_ms > deadline) {
            mission.deadline_warned = true;
            save_locked(mission);
            emit_locked("deadline_at_risk", id, mission.robot,
                        mission.label + " cannot meet its deadline " + clock_text(deadline) + ": " +
                            (start == std::numeric_limits<Time>::max()
                                 ? std::string("no robot can take it")
                                 : "it starts at " + clock_text(start) + " at the earliest and takes about " +
                                       minutes_text(mission.estimate_ms)));
        }
    }
}

void Service::review_running_locked(Slot& slot, Time at) {
    const auto it = missions_.find(slot.running);
    if (it == missions_.end() || slot.intent != Intent::none) return;
    const auto verdict = challenge_running(
        it->second, slot.running_until, waiting_locked(), slot.spec.name,
        [&](const std::string& use_case) { return capable(slot, use_case); }, at, config_);
    if (verdict.challenge == Challenge::none) return;
    auto& challenger = missions_.at(verdict.challenger->id);
    if (it->second.idle) {
        // The idle use case gives way to any mission at the next safe point, and is not resumed.
        slot.intent = Intent::cancel;
        slot.intent_for = challenger.id;
        emit_locked(
            "preempting", it->first, slot.spec.name,
            challenger.label + " takes over from the idle " + it->second.label + " at the next safe point");
        return;
    }
    if (verdict.challenge == Challenge::waits) {
        if (challenger.waits_reported != verdict.message) {
            challenger.waits_reported = verdict.message;
            emit_locked("waits", challenger.id, slot.spec.name, verdict.message);
        }
        return;
    }
    slot.intent = verdict.challenge == Challenge::preempt ? Intent::preempt : Intent::abandon;
    slot.intent_for = challenger.id;
    emit_locked(verdict.challenge == Challenge::preempt ? "preempting" : "abandoning", it->first,
                slot.spec.name, verdict.message);
}

MissionRecord* Service::next_for_locked(Slot& slot, Time at) {
    const auto can = [&](const std::string& use_case) { return capable(slot, use_case); };
    // A mission abandoned for another pursues its fallback first.
    for (auto& [id, mission] : missions_) {
        if (mission.abandon_pending && mission.state == MissionState::suspended &&
            mission.robot == slot.spec.name)
            return &mission;
    }
    if (const auto* best = pick_next(waiting_locked(), slot.spec.name, can, at))
        return &missions_.at(best->id);
    return nullptr;
}

bool Service::step(Slot& slot) {
    std::int64_t id = 0;
    {
        std::lock_guard lock(mutex_);
        const Time at = now();
        review_schedule_locked(at);
        review_deadlines_locked(at);
        if (!slot.online || stopping_) return false;
        MissionRecord* next = next_for_locked(slot, at);
        // The idle use case: when its condition holds (once each time it comes to hold), or when nothing is
        // ready.
        bool idle_now = false;
        if (config_.idle && capable(slot, config_.idle->use_case)) {
            bool condition = false;
            if (const auto& when = config_.idle->when) {
                const auto value = slot.variables.find(when->variable);
                if (value != slot.variables.end()) {
                    try {
                        condition = when->holds(std::stod(value->second));
                    } catch (const std::exception&) {
                        condition = false;
                    }
                }
                if (!condition) slot.condition_served = false;
            }
            if (condition && !slot.condition_served && !(next && next->abandon_pending)) {
                idle_now = true;
                slot.condition_served = true;
                emit_locked(
                    "idle", 0, slot.spec.name,
                    config_.policy_of(config_.idle->use_case).label + " first: " + config_.idle->when->text);
            } else if (!next && !slot.idle_done) {
                idle_now = true;
            }
        }
        if (idle_now) {
            MissionRecord idle;
            idle.id = next_id_++;
            idle.request.use_case = config_.idle->use_case;
            idle.request.problem = config_.idle->problem;
            idle.request.requester = "the service";
            idle.request.robot = slot.spec.name;
            idle.priority = -1000;
            idle.label = config_.policy_of(config_.idle->use_case).label;
            idle.idle = true;
            idle.accepted_at = at;
            idle.estimate_ms = estimate_of(idle.request.use_case);
            idle.robot = slot.spec.name;
            missions_[idle.id] = idle;
            next = &missions_.at(idle.id);
            slot.idle_done = true;
        }
        if (!next) return false;
        if (!next->idle) slot.idle_done = false;
        const bool resumed = next->runs > 0;
        next->state = MissionState::running;
        next->robot = slot.spec.name;
        next->runs += 1;
        if (!next->started_at) next->started_at = at;
        next->waits_reported.clear();
        save_locked(*next);
        slot.running = next->id;
        slot.running_until = at + next->estimate_ms;
        slot.intent = next->pause_requested ? Intent::pause : Intent::none;
        id = next->id;
        std::string message =
            next->abandon_pending ? next->label + " pursues its fallback on " + slot.spec.name
            : resumed
                ? "resumed " + next->label + " on " + slot.spec.name + ", replanning from the observed state"
                : "started " + next->label + " on " + slot.spec.name;
        emit_locked(resumed ? "resumed" : "started", id, slot.spec.name, message);
    }
    deliver();
    run_mission(slot, id);
    return true;
}

void Service::at_safe_point(Slot& slot, executor::Execution& execution, std::int64_t id) {
    {
        std::lock_guard lock(mutex_);
        auto& mission = missions_.at(id);
        mission.resume_facts = belief_facts(execution.belief());
        slot.world = world_facts(mission.resume_facts, config_.world_predicates);
        save_locked(mission);
        store_->save_world(slot.spec.name, slot.world);
        review_deadlines_locked(now());
        review_running_locked(slot, now());
        switch (slot.intent) {
            case Intent::none: break;
            case Intent::preempt:
                execution.request_stop("preempted by mission " + std::to_string(slot.intent_for));
                break;
            case Intent::abandon:
                execution.request_stop("abandoned for mission " + std::to_string(slot.intent_for));
                break;
            case Intent::pause: execution.request_stop("paused"); break;
            case Intent::cancel:
                execution.request_stop("gives way to mission " + std::to_string(slot.intent_for));
                break;
            case Intent::shutdown: execution.request_stop("the service stops"); break;
        }
    }
    deliver();
}

void Service::run_mission(Slot& slot, std::int64_t id) {
    MissionRecord record;
    {
        std::lock_guard lock(mutex_);
        record = missions_.at(id);
    }
    const auto finish = [&](MissionState state, std::string outcome, const std::vector<std::string>* facts) {
        {
            std::lock_guard lock(mutex_);
            auto& mission = missions_.at(id);
            const Time at = now();
            if (facts) {
                mission.resume_facts = *facts;
                slot.world = world_facts(*facts, config_.world_predicates);
                store_->save_world(slot.spec.name, slot.world);
            }
            mission.state = state;
            mission.outcome = std::move(outcome);
            mission.pause_requested = state == MissionState::paused ? false : mission.pause_requested;
            if (is_final(state)) mission.finished_at = at;
            if (state == MissionState::done && mission.runs == 1 && !mission.idle) {
                estimates_[mission.request.use_case] = std::max<std::int64_t>(at - mission.started_at, 1000);
                store_->save_estimate(mission.request.use_case, estimates_[mission.request.use_case]);
            }
            slot.running = 0;
            slot.execution = nullptr;
            slot.intent = Intent::none;
            save_locked(mission);
            const std::string kind = state == MissionState::suspended ? "preempted"
                                     : state == MissionState::paused  ? "paused"
                                                                      : "finished";
            emit_locked(kind, id, slot.spec.name,
                        mission.label + " " + to_string(state) +
                            (mission.outcome.empty() ? "" : ": " + mission.outcome));
            review_locked();
        }
        changed_.notify_all();
        deliver();
    };

    auto loaded = load(record.request, {});
    if (!loaded.ok()) {
        finish(MissionState::failed, first_error(loaded.diagnostics()).message, nullptr);
        return;
    }
    std::vector<std::string> notes;
    StartingState start;
    start.base = record.runs > 1 ? record.resume_facts : std::vector<std::string>{};
    start.world_predicates = config_.world_predicates;
    {
        std::lock_guard lock(mutex_);
        start.world = slot.world;
    }
    const auto mission = starting_from((*loaded)->mission, start, notes);
    planner::PlanOptions plan_options;
    plan_options.time_limit_seconds = options_.planner_time_limit;
    auto planner = executor::ReplannerSource::create(mission, plan_options);
    if (!planner.ok()) {
        finish(MissionState::failed, first_error(planner.diagnostics()).message, nullptr);
        return;
    }
    executor::RunOptions run_options;
    run_options.run_id = "m" + std::to_string(id) + "r" + std::to_string(record.runs) + "-";
    run_options.start_on_fallback = record.abandon_pending;
    std::int64_t history_id = 0;
    if (history_) {
        auto run = executor::run_record(mission, *slot.spec.link, **planner, "service");
        run.robot = slot.spec.name + " (" + run.robot + ")";
        history_id = history_->begin(run);
    }
    executor::Execution execution(mission, **planner, *slot.spec.link, clock_, run_options);
    execution.subscribe([&](const executor::RunEvent& event) {
        if (history_) history_->record(history_id, event);
        if (event.kind == executor::EventKind::action_done) {
            {
                std::lock_guard lock(mutex_);
                emit_locked("progress", id, slot.spec.name, record.label + ": " + event.message);
            }
            at_safe_point(slot, execution, id);
        } else if (event.kind == executor::EventKind::plan || event.kind == executor::EventKind::replan) {
            at_safe_point(slot, execution, id);  // before the first action, too
        }
    });
    {
        std::lock_guard lock(mutex_);
        slot.execution = &execution;
        for (const auto& note : notes) emit_locked("note", id, slot.spec.name, note);
        if (slot.intent == Intent::cancel) execution.request_stop("cancelled");
    }
    deliver();
    // The robot's handler is the execution's while it runs; the service hears the robot again after.
    const auto result = execution.run();
    slot.spec.link->set_event_handler(
        [this, &slot](const robot::RobotEvent& event) { robot_event(slot, event); });
    if (history_) history_->finish(history_id, result);
    const auto facts = belief_facts(execution.belief());

    Intent intent;
    bool online;
    {
        std::lock_guard lock(mutex_);
        intent = slot.intent;
        online = slot.online;
    }
    const std::string why = result.reason;
    switch (result.status) {
        case executor::RunStatus::goals_reached:
            finish(record.abandon_pending ? MissionState::abandoned : MissionState::done,
                   record.abandon_pending ? "abandoned through its fallback" : "goals reached", &facts);
            return;
        case executor::RunStatus::fallback_reached:
            finish(record.abandon_pending ? MissionState::abandoned : MissionState::fallback,
                   record.abandon_pending ? "abandoned through its fallback" : "fallback reached: " + why,
                   &facts);
            return;
        case executor::RunStatus::stopped:
        case executor::RunStatus::failed:
        case executor::RunStatus::running: break;
    }
    if (result.status == executor::RunStatus::stopped) {
        switch (intent) {
            case Intent::preempt:
                finish(MissionState::suspended, why + "; resumed later from the observed state", &facts);
                return;
            case Intent::abandon: {
                {
                    std::lock_guard lock(mutex_);
                    missions_.at(id).abandon_pending = true;
                }
                finish(MissionState::suspended, why + "; pursues its fallback first", &facts);
                return;
            }
            case Intent::pause: finish(MissionState::paused, "paused at a safe point", &facts); return;
            case Intent::cancel:
                finish(MissionState::cancelled, record.idle ? "gave way: " + why : why, &facts);
                return;
            case Intent::shutdown:
                finish(MissionState::suspended, "the service stopped; resumed after a restart", &facts);
                return;
            case Intent::none: break;
        }
    }
    if (!online && record.request.robot.empty() && !record.idle) {
        {
            std::lock_guard lock(mutex_);
            missions_.at(id).robot.clear();
        }
        finish(MissionState::suspended,
               slot.spec.name + " went offline (" + why + "); another robot may take it", &facts);
        return;
    }
    finish(MissionState::failed, why, &facts);
}

Time Service::next_wake_locked(Time horizon) const {
    Time wake = horizon;
    for (const auto& [id, mission] : missions_) {
        if (is_final(mission.state)) continue;
        for (const auto& at : {mission.request.earliest_start, mission.request.deadline})
            if (at && *at > now()) wake = std::min(wake, *at);
    }
    if (next_due_ && *next_due_ > now()) wake = std::min(wake, *next_due_);
    return wake;
}

void Service::run_until(Time until) {
    {
        std::lock_guard lock(mutex_);
        started_ = true;
    }
    while (now() < until) {
        bool worked = false;
        for (auto& slot : slots_) worked = step(*slot) || worked;
        if (worked) continue;
        Time wake;
        {
            std::lock_guard lock(mutex_);
            if (stopping_) return;
            wake = next_wake_locked(until);
        }
        // Fires the robots' and the service's timers on the way (one per call).
        clock_.advance(robot::Millis(wake - options_.epoch));
        deliver();
    }
}

void Service::worker(Slot& slot) {
    while (true) {
        if (step(slot)) continue;
        std::unique_lock lock(mutex_);
        if (stopping_) return;
        const Time wake = next_wake_locked(now() + 60'000);
        changed_.wait_for(lock, std::chrono::milliseconds(std::max<Time>(wake - now(), 1)));
        if (stopping_) return;
    }
}

void Service::start() {
    std::lock_guard lock(mutex_);
    if (started_) return;
    started_ = true;
    for (auto& slot : slots_) slot->thread = std::thread([this, &slot = *slot] { worker(slot); });
}

void Service::stop() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
        for (auto& slot : slots_) {
            if (!slot->execution) continue;
            slot->intent = Intent::shutdown;
            slot->execution->request_stop("the service stops");
        }
    }
    changed_.notify_all();
    for (auto& slot : slots_)
        if (slot->thread.joinable()) slot->thread.join();
    deliver();
}

}  // namespace optio::service
