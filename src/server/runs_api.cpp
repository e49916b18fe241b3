// The Runs routes of StudioApi (docs/api.md, "Runs") and what they share.
#include "server/runs_api.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <ctime>
#include <fstream>

#include "robot/mqtt/fleet.h"
#include "robot/mqtt/mqtt_settings.h"
#include "robot/wire/protocol.h"
#include "rules/catalogue.h"
#include "server/api_support.h"
#include "server/json_yaml.h"
#include "server/studio_api.h"
#include "server/studio_api_route.h"
#include "usecase/robot_profile.h"

namespace optio::server {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int DEFAULT_LIST = 50;
constexpr int MAX_LIST = 500;
constexpr int MAX_SPEED = 100;
// How long GET /api/robots/status listens to each broker, as `optio robots`.
constexpr std::chrono::milliseconds FLEET_QUIET{300};
constexpr std::chrono::milliseconds FLEET_MAX_WAIT{1000};

// "2026-12-17T07:01:02Z" -> seconds since the epoch; nullopt when not that form.
std::optional<std::int64_t> parse_iso(const std::string& text) {
    std::tm tm{};
    if (text.size() != 20 || strptime(text.c_str(), "%Y-%m-%dT%H:%M:%SZ", &tm) == nullptr)
        return std::nullopt;
    return static_cast<std::int64_t>(timegm(&tm));
}

std::int64_t parse_run_id(const std::string& text) {
    std::int64_t id = 0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (ec != std::errc() || ptr != text.data() + text.size() || id <= 0) {
        throw ApiError{
            400, "studio.bad-id", "run id '" + text + "' is not a positive whole number", {{"id", text}}};
    }
    return id;
}

// The value of an injection as the robot would send it: text, a number or true/false.
std::string value_text(const json& value) {
    if (value.is_string()) return value.get<std::string>();
    if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
    if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
    if (value.is_number()) return value.dump();
    throw ApiError{400,
                   "studio.bad-field",
                   std::string("request body: field 'value' must be a string, number or boolean, got ") +
                       type_name(value),
                   {{"field", "value"}}};
}

int speed_field(const json& body) {
    const auto it = body.find("speed");
    if (it == body.end() || it->is_null()) return -1;
    if (!it->is_number_integer() || it->get<std::int64_t>() < 0 || it->get<std::int64_t>() > MAX_SPEED) {
        throw ApiError{400,
                       "studio.bad-speed",
                       "request body: 'speed' is a whole number from 0 (as fast as possible) to " +
                           std::to_string(MAX_SPEED) + ", e.g. 1 or 10",
                       {{"field", "speed"}}};
    }
    return static_cast<int>(it->get<std::int64_t>());
}

bool bool_field(const json& body, const std::string& name) {
    const auto it = body.find(name);
    if (it == body.end() || it->is_null()) return false;
    if (!it->is_boolean()) {
        throw ApiError{400,
                       "studio.bad-field",
                       "request body: field '" + name + "' must be true or false, got " + type_name(*it),
                       {{"field", name}}};
    }
    return it->get<bool>();
}

void check_name(const std::string& name, const std::string& field) {
    if (!is_valid_name(name)) {
        throw ApiError{400,
                       "studio.bad-name",
                       "'" + name + "' is not a valid name: 1-64 letters, digits, '_' or '-'",
                       {{"field", field}}};
    }
}

// PROJECT/scenarios/<name>.yaml, checked to lie inside the project.
fs::path scenario_path(const fs::path& root, const std::string& name) {
    check_name(name, "scenario");
    const fs::path path = root / "scenarios" / (name + ".yaml");
    std::error_code error;
    const auto canonical_root = fs::weakly_canonical(root, error);
    const auto resolved = fs::weakly_canonical(path, error);
    const auto relative = resolved.lexically_relative(canonical_root);
    if (error || relative.empty() || *relative.begin() == "..") {
        throw ApiError{403, "studio.outside-project", "scenario '" + name + "' lies outside the project"};
    }
    return path;
}

json diagnostics_json(const DiagnosticList& diagnostics, const fs::path& root) {
    json list = json::array();
    for (const auto& d : diagnostics) {
        std::string file = d.span.file;
        const auto relative = fs::path(file).lexically_relative(root);
        if (!relative.empty() && *relative.begin() != "..") file = relative.string();
        list.push_back({{"code", d.code},
                        {"severity", to_string(d.severity)},
                        {"message", d.message},
                        {"file", file},
                        {"line", d.span.line},
                        {"column", d.span.column}});
    }
    return list;
}

}  // namespace

// ---- RunRegistry ----

RunRegistry::RunRegistry(fs::path project_root) : history_path_(std::move(project_root) / RUN_HISTORY_FILE) {}

RunRegistry::~RunRegistry() {
    std::map<std::int64_t, std::shared_ptr<SimulationSession>> sessions;
    {
        std::lock_guard lock(mutex_);
        sessions.swap(sessions_);
    }
    sessions.clear();  // each stops its run and waits for it
}

executor::RunHistory& RunRegistry::history() {
    std::lock_guard lock(mutex_);
    if (!history_) {
        auto opened = executor::RunHistory::open(history_path_.string());
        if (!opened.ok()) {
            throw ApiError{500, "studio.history-unavailable",
                           "the run history cannot be opened: " + format_diagnostics(opened.diagnostics())};
        }
        history_ = std::move(opened).value();
    }
    return *history_;
}

std::shared_ptr<SimulationSession> RunRegistry::session(std::int64_t id) const {
    std::lock_guard lock(mutex_);
    const auto it = sessions_.find(id);
    return it == sessions_.end() ? nullptr : it->second;
}

void RunRegistry::check_room() const {
    std::lock_guard lock(mutex_);
    const auto live = std::count_if(sessions_.begin(), sessions_.end(),
                                    [](const auto& entry) { return !entry.second->finished(); });
    if (static_cast<std::size_t>(live) >= MAX_LIVE_SIMULATIONS) {
        throw ApiError{429,
                       "studio.too-many-runs",
                       "this studio already runs " + std::to_string(MAX_LIVE_SIMULATIONS) +
                           " simulations; stop one first",
                       {{"limit", MAX_LIVE_SIMULATIONS}}};
    }
}

void RunRegistry::add(std::shared_ptr<SimulationSession> session) {
    std::lock_guard lock(mutex_);
    sessions_[session->id()] = std::move(session);
}

// ---- summaries and chunks ----

json run_summary(const executor::RunRecord& run, const SimulationSession* session) {
    const bool live = run.status == "running";
    json duration = nullptr;
    if (const auto started = parse_iso(run.started_at)) {
        const auto finished =
            live ? std::optional<std::int64_t>(std::time(nullptr)) : parse_iso(run.finished_at);
        if (finished) duration = static_cast<double>(std::max<std::int64_t>(*finished - *started, 0));
    }
    json summary = {{"id", run.id},
                    {"usecase", run.use_case},
                    {"problem", run.problem},
                    {"robot", run.robot},
                    {"planner", run.planner},
                    {"started", run.started_at},
                    {"finished", run.finished_at.empty() ? json(nullptr) : json(run.finished_at)},
                    {"duration_s", duration},
                    {"status", run.status},
                    {"reason", run.reason},
                    {"actions", run.actions},
                    {"commands", run.commands},
                    {"replans", run.replans},
                    {"alerts", run.alerts},
                    {"events", run.event_count},
                    {"live", live},
                    {"origin", run.origin},
                    {"controllable", session != nullptr && live && !session->finished()}};
    if (session != nullptr) {
        const auto control = session->control();
        summary["sim"] = {
            {"paused", control.paused},
            {"speed", control.speed},
            {"t_ms", control.t_ms},
            {"scenario",
             session->spec().scenario_name.empty() ? json(nullptr) : json(session->spec().scenario_name)}};
        if (const auto error = session->history_error(); !error.empty()) summary["history_error"] = error;
    }
    return summary;
}

std::string run_event_chunk(std::int64_t seq, const std::string& json_text) {
    return "id: " + std::to_string(seq) + "\nevent: run\ndata: " + json_text + "\n\n";
}

// ---- RunEventStream ----

RunEventStream::RunEventStream(std::shared_ptr<RunRegistry> registry, std::int64_t run, std::int64_t after)
    : registry_(std::move(registry)), run_(run), after_(after), session_(registry_->session(run)) {}

std::string RunEventStream::end_chunk(const std::string& status) {
    ended_ = true;
    return "event: end\ndata: " + json{{"run", run_}, {"status", status}}.dump() + "\n\n";
}

std::optional<std::string> RunEventStream::next(std::chrono::milliseconds timeout) {
    if (ended_) return std::nullopt;
    if (!hello_sent_) {
        hello_sent_ = true;
        const auto record = registry_->history().find(run_);
        const std::string status = record ? record->status : "unknown";
        if (session_) control_generation_ = session_->control().generation;
        return "retry: 2000\nevent: hello\ndata: " +
               json{{"run", run_}, {"status", status}, {"live", status == "running"}, {"after", after_}}
                   .dump() +
               "\n\n";
    }
    return session_ ? follow_session(*session_, timeout) : follow_history(timeout);
}

std::string RunEventStream::follow_session(SimulationSession& session, std::chrono::milliseconds timeout) {
    const auto feed = session.wait_events(after_, control_generation_, timeout);
    std::string out;
    for (const auto& [seq, text] : feed.events) {
        out += run_event_chunk(seq, text);
        after_ = seq;
    }
    if (feed.control.generation != control_generation_) {
        control_generation_ = feed.control.generation;
        out +=
            "event: control\ndata: " +
            json{{"paused", feed.control.paused}, {"speed", feed.control.speed}, {"t_ms", feed.control.t_ms}}
                .dump() +
            "\n\n";
    }
    if (feed.finished) {
        const auto record = registry_->history().find(run_);
        out += end_chunk(record ? record->status : "unknown");
    }
    return out;
}

std::string RunEventStream::follow_history(std::chrono::milliseconds timeout) {
    auto& history = registry_->history();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
        // The status first: a run that ended has all its events in by then.
        const auto record = history.find(run_);
        const auto events = history.events_after(run_, after_);
        std::string out;
        for (const auto& event : events) {
            out += run_event_chunk(event.sequence, event.json);
            after_ = event.sequence;
        }
        if (!record) return out + end_chunk("unknown");
        if (record->status != "running" && events.size() < 1000) return out + end_chunk(record->status);
        if (!out.empty() || std::chrono::steady_clock::now() >= deadline) return out;
        std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
            HISTORY_POLL, std::max<std::chrono::steady_clock::duration>(
                              deadline - std::chrono::steady_clock::now(), std::chrono::milliseconds(1))));
    }
}

// ---- StudioApi routes ----

std::shared_ptr<SimulationSession> StudioApi::own_session(std::int64_t id, bool must_be_live) {
    auto session = runs_->session(id);
    const auto record = runs_->history().find(id);
    if (!record)
        throw ApiError{404, "studio.not-found", "no run with id " + std::to_string(id), {{"id", id}}};
    if (must_be_live && record->status != "running") {
        throw ApiError{409,
                       "studio.run-finished",
                       "run " + std::to_string(id) + " has ended (" + record->status + ")",
                       {{"id", id}, {"status", record->status}}};
    }
    if (!session) {
        throw ApiError{409,
                       "studio.not-controllable",
                       "run " + std::to_string(id) + " is not a simulation of this studio; only stop applies",
                       {{"id", id}}};
    }
    return session;
}

HttpResponse StudioApi::list_runs(const Call& call) {
    int limit = DEFAULT_LIST;
    if (const auto text = call.request.query_value("limit"); !text.empty()) {
        const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), limit);
        if (ec != std::errc() || ptr != text.data() + text.size() || limit < 1 || limit > MAX_LIST) {
            throw ApiError{400, "studio.bad-limit",
                           "'limit' is a whole number from 1 to " + std::to_string(MAX_LIST)};
        }
    }
    json list = json::array();
    for (const auto& run : runs_->history().list(limit)) {
        const auto session = runs_->session(run.id);
        list.push_back(run_summary(run, session.get()));
    }
    return json_response(200, {{"runs", list}});
}

HttpResponse StudioApi::start_run(const Call& call) {
    const json body = parse_body(call.request);
    const std::string use_case = string_field(body, "usecase", true);
    check_name(use_case, "usecase");
    if (!project_.has_use_case(use_case)) {
        throw ApiError{404, "studio.not-found", "no use case '" + use_case + "'", {{"id", use_case}}};
    }
    SimulationSpec spec;
    spec.use_case_path = (project_.root() / "usecases" / (use_case + ".yaml")).string();
    spec.problem = string_field(body, "problem", false);
    spec.scenario_name = string_field(body, "scenario", false);
    if (!spec.scenario_name.empty()) {
        const auto path = scenario_path(project_.root(), spec.scenario_name);
        std::error_code error;
        if (!fs::is_regular_file(path, error)) {
            throw ApiError{404,
                           "studio.not-found",
                           "no scenario '" + spec.scenario_name + "' in scenarios/",
                           {{"scenario", spec.scenario_name}}};
        }
        spec.scenario_path = path.string();
    }
    const int speed = speed_field(body);
    spec.speed = speed < 0 ? 1 : speed;
    spec.paused = bool_field(body, "paused");
    spec.history_path = runs_->history_path().string();
    runs_->check_room();
    auto started = SimulationSession::start(spec);
    if (!started.ok()) {
        throw ApiError{422,
                       "studio.does-not-compile",
                       "the simulation cannot start: " + format_diagnostics(started.diagnostics()),
                       {{"diagnostics", diagnostics_json(started.diagnostics(), project_.root())}}};
    }
    std::shared_ptr<SimulationSession> session = std::move(started).value();
    const auto id = session->id();
    runs_->add(session);
    const auto record = runs_->history().find(id);
    json answer = {{"id", id}};
    if (record) answer["run"] = run_summary(*record, session.get());
    return json_response(201, answer);
}

HttpResponse StudioApi::read_run(const Call& call) {
    const auto id = parse_run_id(call.params[0]);
    const auto record = runs_->history().find(id);
    if (!record)
        throw ApiError{404, "studio.not-found", "no run with id " + std::to_string(id), {{"id", id}}};
    json events = json::array();
    const auto add = [&events](std::int64_t sequence, const std::string& text) {
        auto parsed = json::parse(text, nullptr, false);
        if (parsed.is_discarded()) {
            parsed = {{"seq", sequence}, {"unreadable", "not valid JSON in the run history"}};
        }
        events.push_back(std::move(parsed));
    };
    const auto session = runs_->session(id);
    if (session) {
        // A run of this studio: its own events, which this studio's streams got before the
        // history did (so the answer never lags behind what a client was already sent).
        for (const auto& [sequence, text] : session->wait_events(0, 0, std::chrono::milliseconds(0)).events)
            add(sequence, text);
    } else {
        for (const auto& event : runs_->history().events(id)) add(event.sequence, event.json);
    }
    return json_response(200, {{"run", run_summary(*record, session.get())}, {"events", events}});
}

HttpResponse StudioApi::run_events(const Call& call) {
    const auto id = parse_run_id(call.params[0]);
    if (!runs_->history().find(id)) {
        throw ApiError{404, "studio.not-found", "no run with id " + std::to_string(id), {{"id", id}}};
    }
    std::int64_t after = 0;
    std::string from = call.request.header("last-event-id");
    const bool resume = !from.empty();
    if (!resume) from = call.request.query_value("from");
    if (!from.empty()) {
        const auto [ptr, ec] = std::from_chars(from.data(), from.data() + from.size(), after);
        if (ec != std::errc() || ptr != from.data() + from.size() || after < 0) {
            throw ApiError{400, "studio.bad-event-id",
                           std::string(resume ? "Last-Event-ID" : "'from'") + " '" + from +
                               "' is not an event seq (a whole number from 0)"};
        }
    }
    auto response = open_events(call);  // the stream limits of /api/events
    if (response.status != 200) return response;
    response.event_stream = false;
    response.chunks = std::make_shared<RunEventStream>(runs_, id, after);
    return response;
}

HttpResponse StudioApi::control_run(const Call& call) {
    const auto id = parse_run_id(call.params[0]);
    const json body = parse_body(call.request);
    const std::string action = string_field(body, "action", true);
    if (action == "stop") {
        const auto record = runs_->history().find(id);
        if (!record)
            throw ApiError{404, "studio.not-found", "no run with id " + std::to_string(id), {{"id", id}}};
        if (record->status != "running") {
            throw ApiError{409,
                           "studio.run-finished",
                           "run " + std::to_string(id) + " has ended (" + record->status + ")",
                           {{"id", id}, {"status", record->status}}};
        }
        if (auto session = runs_->session(id)) {
            session->stop("stopped from the studio");
            return json_response(200, {{"run", run_summary(*runs_->history().find(id), session.get())}});
        }
        runs_->history().request_stop(id, "stopped from the studio");
        return json_response(202, {{"run", run_summary(*record, nullptr)}, {"requested", true}});
    }
    const int speed = speed_field(body);
    if (action != "pause" && action != "resume" && action != "step" && action != "speed") {
        throw ApiError{
            400,
            "studio.bad-action",
            "request body: 'action' is one of pause, resume, step, stop, speed (got '" + action + "')",
            {{"field", "action"}}};
    }
    if (action == "speed" && speed < 0) {
        throw ApiError{400,
                       "studio.bad-speed",
                       "request body: action 'speed' needs 'speed' (0, 1, 10, ...)",
                       {{"field", "speed"}}};
    }
    const auto session = own_session(id, true);
    if (action == "pause") session->pause();
    if (action == "resume") session->resume();
    if (action == "step") session->step();
    if (action == "speed") session->set_speed(speed);
    return json_response(200, {{"run", run_summary(*runs_->history().find(id), session.get())}});
}

HttpResponse StudioApi::inject_run(const Call& call) {
    const auto id = parse_run_id(call.params[0]);
    const json body = parse_body(call.request);
    const bool has_variable = body.contains("variable");
    const bool has_command = body.contains("command");
    if (has_variable == has_command) {
        throw ApiError{400, "studio.bad-injection",
                       "request body: give either 'variable' and 'value', or 'command' (fail or hang)"};
    }
    const auto session = own_session(id, true);
    if (!session->injection_room()) {
        throw ApiError{
            429,
            "studio.too-many-injections",
            "run " + std::to_string(id) + " already holds " + std::to_string(MAX_INJECTIONS) + " injections",
            {{"limit", MAX_INJECTIONS}}};
    }
    Injection done;
    if (has_variable) {
        const std::string name = string_field(body, "variable", true);
        if (!body.contains("value") || body["value"].is_null()) {
            throw ApiError{
                400, "studio.missing-field", "request body: field 'value' is required", {{"field", "value"}}};
        }
        const std::string value = value_text(body["value"]);
        const auto& catalogue = session->mission().catalogue;
        const auto* spec = catalogue.find_variable(name);
        if (spec == nullptr) {
            json known = json::array();
            for (const auto& variable : catalogue.variables) known.push_back(variable.name);
            throw ApiError{400,
                           "studio.unknown-variable",
                           "the robot has no variable '" + name + "' (Variables.csv)",
                           {{"variable", name}, {"known", known}}};
        }
        if (!rules::value_fits(spec->type, value)) {
            json extra = {{"variable", name}, {"type", rules::to_string(spec->type)}, {"value", value}};
            if (spec->type.kind == rules::ValueType::Kind::enumeration)
                extra["values"] = spec->type.enumerators;
            throw ApiError{
                400, "studio.bad-value",
                "'" + value + "' is not a value of " + name + " (" + rules::to_string(spec->type) + ")",
                extra};
        }
        if (!session->inject_variable(name, value, done)) {
            throw ApiError{
                409, "studio.run-finished", "run " + std::to_string(id) + " has ended", {{"id", id}}};
        }
    } else {
        const std::string what = string_field(body, "command", true);
        if (what != "fail" && what != "hang") {
            throw ApiError{400,
                           "studio.bad-injection",
                           "request body: 'command' is fail or hang (got '" + what + "')",
                           {{"field", "command"}}};
        }
        std::string reason = string_field(body, "reason", false);
        if (reason.empty()) reason = "injected failure";
        const auto kind = what == "fail" ? Injection::Kind::fail : Injection::Kind::hang;
        if (session->inject_command(kind, reason, done) == 0) {
            throw ApiError{409,
                           "studio.no-running-command",
                           "no command is running in run " + std::to_string(id) + " now",
                           {{"id", id}}};
        }
    }
    json injected = {{"t_ms", done.at_ms},
                     {"command", done.command.empty() ? json(nullptr) : json(done.command)}};
    if (has_variable) {
        injected["variable"] = done.variable;
        injected["value"] = done.value;
    } else {
        injected["fault"] = done.kind == Injection::Kind::fail ? "fail" : "hang";
        if (done.kind == Injection::Kind::fail) injected["reason"] = done.reason;
    }
    return json_response(200, {{"injected", injected}});
}

HttpResponse StudioApi::run_trace(const Call& call) {
    const auto id = parse_run_id(call.params[0]);
    if (!runs_->history().find(id)) {
        throw ApiError{404, "studio.not-found", "no run with id " + std::to_string(id), {{"id", id}}};
    }
    HttpResponse response;
    response.content_type = "application/x-ndjson; charset=utf-8";
    for (const auto& event : runs_->history().events(id)) response.body += event.json + "\n";
    response.headers.emplace_back("Content-Disposition",
                                  "attachment; filename=\"run-" + std::to_string(id) + ".jsonl\"");
    return response;
}

HttpResponse StudioApi::record_scenario(const Call& call) {
    const auto id = parse_run_id(call.params[0]);
    const json body = parse_body(call.request);
    const std::string name = string_field(body, "name", true);
    const auto path = scenario_path(project_.root(), name);
    const bool overwrite = bool_field(body, "overwrite");
    if (!runs_->history().find(id)) {
        throw ApiError{404, "studio.not-found", "no run with id " + std::to_string(id), {{"id", id}}};
    }
    const auto session = own_session(id, false);
    std::error_code error;
    if (!overwrite && fs::exists(path, error)) {
        throw ApiError{409,
                       "studio.exists",
                       "scenario '" + name + "' exists; give \"overwrite\": true to replace it",
                       {{"id", name}}};
    }
    const std::string text = json_to_yaml(session->recorded_scenario(name));
    fs::create_directories(path.parent_path(), error);
    write_file_atomic(path, text);
    return json_response(201, {{"id", name}, {"file", "scenarios/" + name + ".yaml"}, {"text", text}});
}

HttpResponse StudioApi::list_scenarios(const Call&) {
    json list = json::array();
    std::error_code error;
    const auto folder = project_.root() / "scenarios";
    std::vector<std::string> names;
    if (fs::is_directory(folder, error)) {
        for (const auto& entry : fs::directory_iterator(folder, error)) {
            const auto file = entry.path();
            if (file.extension() != ".yaml" || !is_valid_name(file.stem().string())) continue;
            names.push_back(file.stem().string());
        }
    }
    std::sort(names.begin(), names.end());
    for (const auto& name : names) list.push_back({{"id", name}, {"file", "scenarios/" + name + ".yaml"}});
    return json_response(200, {{"scenarios", list}});
}

HttpResponse StudioApi::robots_status(const Call&) {
    json robots = json::array();
    std::map<std::string, std::vector<std::int64_t>> live_runs;  // robot -> live run ids
    for (const auto& run : runs_->history().list(MAX_LIST)) {
        if (run.status == "running") live_runs[run.robot].push_back(run.id);
    }
    // The robots on the broker of each profile that names one, as `optio robots` lists them.
    for (const auto& entry : project_.list_robots()) {
        const auto folder = project_.robot_dir(entry.name);
        auto profile = usecase::read_robot_profile(folder.string());
        if (!profile.ok()) continue;
        const auto url = profile->link.options.find("mqtt_url");
        if (url == profile->link.options.end()) continue;
        auto settings = robot::mqtt::load_mqtt_settings(folder.string(), "");
        if (!settings.ok()) {
            robots.push_back({{"robot", entry.name},
                              {"profile", entry.name},
                              {"link", url->second},
                              {"state", "offline"},
                              {"current", nullptr},
                              {"detail", format_diagnostics(settings.diagnostics())},
                              {"seen_ms", nullptr},
                              {"runs", json::array()}});
            continue;
        }
        std::vector<robot::mqtt::FleetEntry> fleet;
        std::string failure;
        try {
            fleet = robot::mqtt::list_robots(*settings, FLEET_QUIET, FLEET_MAX_WAIT);
        } catch (const std::exception& error) {
            failure = error.what();
        }
        if (!failure.empty()) {
            robots.push_back({{"robot", settings->robot.empty() ? entry.name : settings->robot},
                              {"profile", entry.name},
                              {"link", url->second},
                              {"state", "offline"},
                              {"current", nullptr},
                              {"detail", failure},
                              {"seen_ms", nullptr},
                              {"runs", json::array()}});
            continue;
        }
        for (const auto& robot : fleet) {
            const auto& status = robot.status;
            const std::string link = "mqtt://" + settings->broker() + "/" + status.robot;
            json current = nullptr;
            if (status.current) {
                std::string text = status.current->name + "(";
                for (std::size_t i = 0; i < status.current->args.size(); ++i)
                    text += (i == 0 ? "\"" : ", \"") + status.current->args[i] + "\"";
                current = text + ")";
            }
            json runs = json::array();
            for (const auto& [robot_name, ids] : live_runs) {
                if (robot_name.find(status.robot) == std::string::npos) continue;
                for (const auto run_id : ids) runs.push_back(run_id);
            }
            robots.push_back(
                {{"robot", status.robot},
                 {"profile", entry.name},
                 {"link", link},
                 {"state", robot::wire::to_string(status.state)},
                 {"current", current},
                 {"detail", robot.malformed.empty() ? status.detail : robot.malformed},
                 {"seen_ms", status.timestamp_ms > 0 ? json(std::max<std::int64_t>(
                                                           robot::wire::now_ms() - status.timestamp_ms, 0))
                                                     : json(nullptr)},
                 {"runs", runs}});
        }
    }
    // The robots of live runs (simulations, other links), one entry per robot.
    for (const auto& [robot_name, ids] : live_runs) {
        const json ids_json = ids;  // clang 14 (the fuzz build) cannot capture a structured binding
        const bool listed =
            std::any_of(robots.begin(), robots.end(), [&](const json& r) { return r["runs"] == ids_json; });
        if (listed) continue;
        robots.push_back({{"robot", robot_name},
                          {"profile", nullptr},
                          {"link", robot_name},
                          {"state", "online"},
                          {"current", nullptr},
                          {"detail", "in a live run"},
                          {"seen_ms", nullptr},
                          {"runs", ids}});
    }
    return json_response(200, {{"robots", robots}});
}

}  // namespace optio::server
