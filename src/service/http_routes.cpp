#include "service/http_routes.h"

#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "core/json_text.h"
#include "service/arbiter.h"
#include "service/mission_json.h"

namespace optio::service {

namespace {

using json = nlohmann::json;
using server::HttpRequest;
using server::HttpResponse;
using server::MountedRoute;

constexpr std::size_t REQUEST_BODY_LIMIT = 64 * 1024;

HttpResponse json_response(int status, const json& body) {
    HttpResponse response;
    response.status = status;
    response.body = dump_json_text(body);
    return response;
}

int status_of(const std::string& code) {
    if (code == "service.unknown-mission" || code == "schedule.unknown-entry") return 404;
    if (code == "service.mission-final" || code == "service.not-paused" || code == "schedule.duplicate-id")
        return 409;
    if (code == "schedule.write-failed") return 500;
    return 400;
}

HttpResponse entry_answer(const Result<ScheduleEntry>& result, int status) {
    if (!result.ok())
        return error_response(status_of(first_error(result.diagnostics()).code), result.diagnostics());
    return json_response(status, {{"entry", to_json(*result)}});
}

json occurrence_json(const ScheduledOccurrence& occurrence) {
    return {{"entry", occurrence.entry},
            {"at", iso_text(occurrence.at)},
            {"usecase", occurrence.use_case},
            {"label", occurrence.label},
            {"robot", occurrence.robot.empty() ? json(nullptr) : json(occurrence.robot)},
            {"mission", occurrence.mission ? json(occurrence.mission) : json(nullptr)},
            {"state", occurrence.state}};
}

// ?from=ISO&to=ISO: absent is the default (today in the schedule's zone); malformed is refused.
std::optional<Diagnostic> window_of(const HttpRequest& request, std::optional<Time>& from,
                                    std::optional<Time>& to) {
    for (const auto& [name, out] : {std::pair{"from", &from}, std::pair{"to", &to}}) {
        const auto text = request.query_value(name);
        if (text.empty()) continue;
        *out = parse_iso_time(text);
        if (!*out) {
            Diagnostic diagnostic;
            diagnostic.code = "schedule.bad-window";
            diagnostic.span.file = std::string("?") + name;
            diagnostic.message =
                std::string(name) + ": expected a time with its zone such as 2026-12-17T00:00:00Z";
            return diagnostic;
        }
    }
    if (from && to && (*to <= *from || *to - *from > MAX_WINDOW_DAYS * 24LL * 3600 * 1000)) {
        Diagnostic diagnostic;
        diagnostic.code = "schedule.bad-window";
        diagnostic.span.file = "?to";
        diagnostic.message =
            "to: expected after from, and at most " + std::to_string(MAX_WINDOW_DAYS) + " days later";
        return diagnostic;
    }
    return std::nullopt;
}

HttpResponse refused(int status, Diagnostic diagnostic) {
    DiagnosticList list;
    list.add(std::move(diagnostic));
    return error_response(status, list);
}

// "42" -> 42; nullopt for anything else (no sign, no leading zeros beyond "0", at most 18 digits).
std::optional<std::int64_t> id_of(const std::string& text) {
    if (text.empty() || text.size() > 18 || text.find_first_not_of("0123456789") != std::string::npos)
        return std::nullopt;
    return std::stoll(text);
}

HttpResponse mission_answer(const Result<MissionRecord>& result, int status = 200) {
    if (!result.ok())
        return error_response(status_of(first_error(result.diagnostics()).code), result.diagnostics());
    return json_response(status, {{"mission", to_json(*result)}});
}

HttpResponse bad_id(const std::string& text) {
    Diagnostic diagnostic;
    diagnostic.code = "service.unknown-mission";
    diagnostic.message = "'" + text.substr(0, 32) + "' is not a mission id";
    DiagnosticList list;
    list.add(diagnostic);
    return error_response(404, list);
}

}  // namespace

nlohmann::json status_json(Service& service) {
    json robots = json::array();
    for (const auto& robot : service.robots()) {
        robots.push_back({{"name", robot.name},
                          {"link", robot.link},
                          {"online", robot.online},
                          {"running", robot.running ? json(robot.running) : json(nullptr)},
                          {"queue", robot.queue},
                          {"variables", robot.variables}});
    }
    std::map<std::string, int> counts;
    for (const auto& mission : service.missions()) ++counts[to_string(mission.state)];
    // Today's schedule (in its zone), so the retained MQTT status shows it too.
    const auto schedule = service.schedule();
    json today = json::array();
    for (const auto& occurrence : schedule.occurrences) today.push_back(occurrence_json(occurrence));
    return {{"now", iso_text(service.now())},
            {"robots", robots},
            {"missions", counts},
            {"schedule", {{"timezone", schedule.timezone}, {"today", today}}}};
}

HttpResponse error_response(int status, const DiagnosticList& diagnostics) {
    json errors = json::array();
    for (const auto& diagnostic : diagnostics) {
        if (diagnostic.severity != Severity::error) continue;
        errors.push_back({{"code", diagnostic.code},
                          {"message", diagnostic.message},
                          {"where", diagnostic.span.to_string()},
                          {"notes", diagnostic.notes}});
    }
    json first = errors.empty() ? json{{"code", "service.error"}, {"message", "refused"}} : errors.front();
    first["all"] = errors;
    return json_response(status, {{"error", first}});
}

std::vector<MountedRoute> http_routes(Service& service) {
    std::vector<MountedRoute> routes;
    routes.push_back({"GET",
                      {"api", "service", "status"},
                      0,
                      [&service](const HttpRequest&, const std::vector<std::string>&, const json&) {
                          return json_response(200, status_json(service));
                      }});
    routes.push_back({"GET",
                      {"api", "service", "missions"},
                      0,
                      [&service](const HttpRequest&, const std::vector<std::string>&, const json&) {
                          json missions = json::array();
                          for (const auto& mission : service.missions()) missions.push_back(to_json(mission));
                          return json_response(200, {{"missions", missions}});
                      }});
    routes.push_back({"POST",
                      {"api", "service", "missions"},
                      REQUEST_BODY_LIMIT,
                      [&service](const HttpRequest&, const std::vector<std::string>&, const json& body) {
                          auto request = request_from_json(body);
                          if (!request.ok()) return error_response(400, request.diagnostics());
                          return mission_answer(service.request(std::move(request).value()), 201);
                      }});
    routes.push_back({"GET",
                      {"api", "service", "missions", "{}"},
                      0,
                      [&service](const HttpRequest&, const std::vector<std::string>& params, const json&) {
                          const auto id = id_of(params[0]);
                          const auto mission = id ? service.mission(*id) : std::nullopt;
                          if (!mission) return bad_id(params[0]);
                          return json_response(200, {{"mission", to_json(*mission)}});
                      }});
    // cancel, pause and resume take no body; priority takes {"priority": N}.
    const auto control = [&service](const std::string& action) {
        return MountedRoute{
            "POST",
            {"api", "service", "missions", "{}", action},
            action == "priority" ? REQUEST_BODY_LIMIT : 0,
            [&service, action](const HttpRequest&, const std::vector<std::string>& params, const json& body) {
                const auto id = id_of(params[0]);
                if (!id) return bad_id(params[0]);
                if (action == "cancel") return mission_answer(service.cancel(*id, "the API"));
                if (action == "pause") return mission_answer(service.pause(*id));
                if (action == "resume") return mission_answer(service.resume(*id));
                // priority
                const auto it = body.is_object() ? body.find("priority") : body.end();
                if (!body.is_object() || it == body.end() || !it->is_number_integer() ||
                    it->get<std::int64_t>() < -1000 || it->get<std::int64_t>() > 1000) {
                    Diagnostic diagnostic;
                    diagnostic.code = "service.bad-request";
                    diagnostic.span.file = "$.priority";
                    diagnostic.message = "$.priority: expected an integer from -1000 to 1000";
                    DiagnosticList list;
                    list.add(diagnostic);
                    return error_response(400, list);
                }
                return mission_answer(service.reprioritise(*id, static_cast<int>(it->get<std::int64_t>())));
            }};
    };
    for (const auto* action : {"cancel", "pause", "resume", "priority"}) routes.push_back(control(action));
    routes.push_back({"GET",
                      {"api", "service", "events"},
                      0,
                      [&service](const HttpRequest& request, const std::vector<std::string>&, const json&) {
                          const auto after = id_of(request.query_value("after")).value_or(0);
                          const auto wait = id_of(request.query_value("wait")).value_or(0);
                          const auto timeout = std::chrono::seconds(std::min<std::int64_t>(wait, 10));
                          json events = json::array();
                          for (const auto& event :
                               service.events_since(static_cast<std::uint64_t>(after), timeout))
                              events.push_back(to_json(event));
                          return json_response(200, {{"events", events}});
                      }});
    routes.push_back(
        {"GET",
         {"api", "service", "schedule"},
         0,
         [&service](const HttpRequest& request, const std::vector<std::string>&, const json&) {
             std::optional<Time> from;
             std::optional<Time> to;
             if (auto bad = window_of(request, from, to)) return refused(400, *bad);
             const auto view = service.schedule(from, to);
             json entries = json::array();
             for (const auto& entry : view.entries) entries.push_back(to_json(entry));
             json occurrences = json::array();
             for (const auto& occurrence : view.occurrences)
                 occurrences.push_back(occurrence_json(occurrence));
             return json_response(
                 200, {{"timezone", view.timezone}, {"entries", entries}, {"occurrences", occurrences}});
         }});
    routes.push_back({"POST",
                      {"api", "service", "schedule", "entries"},
                      REQUEST_BODY_LIMIT,
                      [&service](const HttpRequest&, const std::vector<std::string>&, const json& body) {
                          auto entry = entry_from_json(body);
                          if (!entry.ok()) return error_response(400, entry.diagnostics());
                          return entry_answer(service.add_schedule_entry(std::move(entry).value()), 201);
                      }});
    routes.push_back(
        {"PUT",
         {"api", "service", "schedule", "entries", "{}"},
         REQUEST_BODY_LIMIT,
         [&service](const HttpRequest&, const std::vector<std::string>& params, const json& body) {
             auto entry = entry_from_json(body);
             if (!entry.ok()) return error_response(400, entry.diagnostics());
             return entry_answer(service.replace_schedule_entry(params[0], std::move(entry).value()), 200);
         }});
    routes.push_back({"DELETE",
                      {"api", "service", "schedule", "entries", "{}"},
                      0,
                      [&service](const HttpRequest&, const std::vector<std::string>& params, const json&) {
                          const auto removed = service.remove_schedule_entry(params[0]);
                          if (!removed.ok())
                              return error_response(status_of(first_error(removed.diagnostics()).code),
                                                    removed.diagnostics());
                          return json_response(200, {{"deleted", *removed}});
                      }});
    return routes;
}

std::vector<MountedRoute> virtual_clock_routes(Service& service) {
    auto running = std::make_shared<std::mutex>();  // one run at a time
    const auto clock_json = [&service] { return json{{"virtual", true}, {"now", iso_text(service.now())}}; };
    std::vector<MountedRoute> routes;
    routes.push_back({"GET",
                      {"api", "service", "clock"},
                      0,
                      [clock_json](const HttpRequest&, const std::vector<std::string>&, const json&) {
                          return json_response(200, clock_json());
                      }});
    routes.push_back({"POST",
                      {"api", "service", "clock"},
                      REQUEST_BODY_LIMIT,
                      [&service, running, clock_json](const HttpRequest&, const std::vector<std::string>&,
                                                      const json& body) {
                          const auto it = body.is_object() ? body.find("until") : body.end();
                          const auto parsed = it != body.end() && it->is_string()
                                                  ? parse_iso_time(it->get<std::string>())
                                                  : std::optional<Time>();
                          Diagnostic diagnostic;
                          diagnostic.span.file = "$.until";
                          if (!parsed) {
                              diagnostic.code = "service.bad-request";
                              diagnostic.message =
                                  "$.until: expected a time in ISO 8601, such as \"2026-12-17T16:00:00Z\"";
                              return refused(400, diagnostic);
                          }
                          const Time until = parsed.value_or(0);
                          if (until < service.now()) {
                              diagnostic.code = "service.clock-past";
                              diagnostic.message = "$.until: " + iso_text(until) +
                                                   " is before the service's time " + iso_text(service.now());
                              return refused(400, diagnostic);
                          }
                          std::unique_lock lock(*running, std::try_to_lock);
                          if (!lock.owns_lock()) {
                              diagnostic.code = "service.clock-busy";
                              diagnostic.message =
                                  "the virtual clock is already running; wait for its answer";
                              return refused(409, diagnostic);
                          }
                          service.run_until(until);
                          return json_response(200, clock_json());
                      }});
    return routes;
}

}  // namespace optio::service
