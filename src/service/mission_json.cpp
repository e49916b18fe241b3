#include "service/mission_json.h"

#include <limits>

#include <nlohmann/json.hpp>

#include "service/arbiter.h"

namespace optio::service {

namespace {

Diagnostic bad_request(const std::string& field, const std::string& message) {
    Diagnostic diagnostic;
    diagnostic.code = "service.bad-request";
    diagnostic.span.file = "$." + field;
    diagnostic.element = field;
    diagnostic.message = "$." + field + ": " + message;
    return diagnostic;
}

// Throws DiagnosticError; caught in request_from_json.
std::string text_field(const nlohmann::json& value, const std::string& field) {
    if (!value.is_string()) throw DiagnosticError(bad_request(field, "expected a string"));
    const auto& text = value.get_ref<const std::string&>();
    if (text.size() > MAX_REQUEST_TEXT)
        throw DiagnosticError(
            bad_request(field, "longer than " + std::to_string(MAX_REQUEST_TEXT) + " characters"));
    return text;
}

std::vector<std::string> list_field(const nlohmann::json& value, const std::string& field) {
    if (!value.is_array()) throw DiagnosticError(bad_request(field, "expected a list of strings"));
    if (value.size() > MAX_REQUEST_ITEMS)
        throw DiagnosticError(
            bad_request(field, "more than " + std::to_string(MAX_REQUEST_ITEMS) + " items"));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value.size(); ++i)
        out.push_back(text_field(value[i], field + "[" + std::to_string(i) + "]"));
    return out;
}

// {"patient": "ana"}: names to values, each checked as a text.
std::map<std::string, std::string> parameters_field(const nlohmann::json& value, const std::string& field) {
    if (!value.is_object())
        throw DiagnosticError(
            bad_request(field, "expected an object of parameter values, e.g. {\"patient\": \"ana\"}"));
    if (value.size() > MAX_REQUEST_ITEMS)
        throw DiagnosticError(
            bad_request(field, "more than " + std::to_string(MAX_REQUEST_ITEMS) + " parameters"));
    std::map<std::string, std::string> out;
    for (const auto& [name, item] : value.items()) {
        if (name.size() > MAX_REQUEST_TEXT)
            throw DiagnosticError(bad_request(field, "a parameter name is longer than " +
                                                         std::to_string(MAX_REQUEST_TEXT) + " characters"));
        out[name] = text_field(item, field + "." + name);
    }
    return out;
}

Time time_field(const nlohmann::json& value, const std::string& field) {
    const auto text = text_field(value, field);
    const auto at = parse_iso_time(text);
    if (!at)
        throw DiagnosticError(bad_request(
            field,
            "expected a time such as 2026-12-17T12:45:00Z or 2026-12-17T13:45:00+01:00, got '" + text + "'"));
    return *at;
}

int priority_field(const nlohmann::json& value) {
    if (!value.is_number_integer()) throw DiagnosticError(bad_request("priority", "expected an integer"));
    const auto number = value.get<std::int64_t>();
    if (number < -1000 || number > 1000)
        throw DiagnosticError(bad_request("priority", "expected an integer from -1000 to 1000"));
    return static_cast<int>(number);
}

nlohmann::json optional_time(const std::optional<Time>& at) {
    return at ? nlohmann::json(iso_text(*at)) : nlohmann::json(nullptr);
}

}  // namespace

const Diagnostic& first_error(const DiagnosticList& diagnostics) {
    for (const auto& diagnostic : diagnostics)
        if (diagnostic.severity == Severity::error) return diagnostic;
    return diagnostics.items().front();
}

Result<MissionRequest> request_from_json(const nlohmann::json& json) {
    if (!json.is_object()) return bad_request("", "a mission request must be a JSON object");
    MissionRequest request;
    try {
        for (const auto& [key, value] : json.items()) {
            if (value.is_null()) continue;
            if (key == "usecase") {
                request.use_case = text_field(value, key);
            } else if (key == "problem") {
                request.problem = text_field(value, key);
            } else if (key == "parameters") {
                request.parameters = parameters_field(value, key);
            } else if (key == "objects") {
                request.objects = list_field(value, key);
            } else if (key == "init") {
                request.init = list_field(value, key);
            } else if (key == "goals") {
                request.goals = list_field(value, key);
            } else if (key == "priority") {
                request.priority = priority_field(value);
            } else if (key == "earliest_start") {
                request.earliest_start = time_field(value, key);
            } else if (key == "deadline") {
                request.deadline = time_field(value, key);
            } else if (key == "requester") {
                request.requester = text_field(value, key);
            } else if (key == "robot") {
                request.robot = text_field(value, key);
            } else if (key == "label") {
                request.label = text_field(value, key);
            } else {
                return bad_request(
                    key,
                    "unknown key (usecase, problem, parameters, objects, init, goals, priority, "
                    "earliest_start, deadline, requester, robot, label)");
            }
        }
    } catch (const DiagnosticError& error) {
        return error.diagnostic();
    }
    if (request.use_case.empty()) return bad_request("usecase", "missing: which use case to run");
    return request;
}

nlohmann::json to_json(const MissionRequest& request) {
    nlohmann::json json = {{"usecase", request.use_case},
                           {"problem", request.problem},
                           {"parameters", request.parameters},
                           {"objects", request.objects},
                           {"init", request.init},
                           {"goals", request.goals},
                           {"earliest_start", optional_time(request.earliest_start)},
                           {"deadline", optional_time(request.deadline)},
                           {"requester", request.requester},
                           {"robot", request.robot},
                           {"label", request.label}};
    json["priority"] = request.priority ? nlohmann::json(*request.priority) : nlohmann::json(nullptr);
    return json;
}

nlohmann::json to_json(const MissionRecord& mission) {
    return {{"id", mission.id},
            {"request", to_json(mission.request)},
            {"priority", mission.priority},
            {"state", to_string(mission.state)},
            {"robot", mission.robot},
            {"label", mission.label},
            {"accepted_at", iso_text(mission.accepted_at)},
            {"started_at", mission.started_at ? nlohmann::json(iso_text(mission.started_at)) : nullptr},
            {"finished_at", mission.finished_at ? nlohmann::json(iso_text(mission.finished_at)) : nullptr},
            {"estimate_s", mission.estimate_ms / 1000.0},
            {"runs", mission.runs},
            {"outcome", mission.outcome},
            {"resume_facts", mission.resume_facts},
            {"abandon_pending", mission.abandon_pending},
            {"pause_requested", mission.pause_requested},
            {"deadline_warned", mission.deadline_warned},
            {"schedule_entry", mission.schedule_entry},
            {"idle", mission.idle}};
}

Result<MissionRecord> record_from_json(const nlohmann::json& json) {
    try {
        MissionRecord mission;
        mission.id = json.at("id").get<std::int64_t>();
        auto request = request_from_json(json.at("request"));
        if (!request.ok()) return request.diagnostics();
        mission.request = std::move(request).value();
        mission.priority = json.at("priority").get<int>();
        const auto state = mission_state_from(json.at("state").get<std::string>());
        if (!state) return bad_request("state", "unknown mission state");
        mission.state = *state;
        mission.robot = json.at("robot").get<std::string>();
        mission.label = json.at("label").get<std::string>();
        const auto time_of = [&](const char* key) -> Time {
            const auto& value = json.at(key);
            if (value.is_null()) return 0;
            return parse_iso_time(value.get<std::string>()).value_or(0);
        };
        mission.accepted_at = time_of("accepted_at");
        mission.started_at = time_of("started_at");
        mission.finished_at = time_of("finished_at");
        mission.estimate_ms = static_cast<std::int64_t>(json.at("estimate_s").get<double>() * 1000.0);
        mission.runs = json.at("runs").get<int>();
        mission.outcome = json.at("outcome").get<std::string>();
        mission.resume_facts = json.at("resume_facts").get<std::vector<std::string>>();
        mission.abandon_pending = json.at("abandon_pending").get<bool>();
        mission.pause_requested = json.at("pause_requested").get<bool>();
        mission.deadline_warned = json.at("deadline_warned").get<bool>();
        mission.schedule_entry = json.at("schedule_entry").get<std::string>();
        mission.idle = json.at("idle").get<bool>();
        return mission;
    } catch (const nlohmann::json::exception& error) {
        return bad_request("", std::string("a stored mission is damaged: ") + error.what());
    }
}

nlohmann::json to_json(const ServiceEvent& event) {
    nlohmann::json json = {{"seq", event.sequence},
                           {"at", iso_text(event.at)},
                           {"event", event.kind},
                           {"message", event.message}};
    if (event.mission) json["mission"] = event.mission;
    if (!event.robot.empty()) json["robot"] = event.robot;
    return json;
}

}  // namespace optio::service
