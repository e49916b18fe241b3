#include "server/studio_api.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/json_text.h"
#include "core/version.h"
#include "server/api_support.h"
#include "server/catalogues.h"
#include "server/json_yaml.h"
#include "server/runs_api.h"
#include "server/studio_api_route.h"

namespace optio::server {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::vector<std::string> split_path(const std::string& path) {
    std::vector<std::string> segments;
    std::string current;
    for (char c : path) {
        if (c == '/') {
            if (!current.empty()) segments.push_back(std::move(current));
            current.clear();
        } else {
            current += c;
        }
    }
    if (!current.empty()) segments.push_back(std::move(current));
    return segments;
}

// The YAML text of a use case from a body with "model" (JSON) or "text" (YAML).
std::string use_case_text(const json& body) {
    const bool has_model = body.contains("model") && !body["model"].is_null();
    const bool has_text = body.contains("text") && !body["text"].is_null();
    if (has_model == has_text) {
        throw ApiError{400,
                       "studio.missing-field",
                       "request body: give the use case either as 'model' (JSON) or as 'text' (YAML)",
                       {{"field", "model"}}};
    }
    if (has_model) {
        if (!body["model"].is_object()) {
            throw ApiError{
                400,
                "studio.bad-field",
                std::string("request body: field 'model' must be an object, got ") + type_name(body["model"]),
                {{"field", "model"}}};
        }
        return json_to_yaml(body["model"]);
    }
    std::string text = string_field(body, "text", true);
    try {
        (void)yaml_to_json(text);
    } catch (const YamlSyntaxError& error) {
        throw ApiError{400,
                       "studio.bad-yaml",
                       "use case text, line " + std::to_string(error.line) + ", column " +
                           std::to_string(error.column) + ": " + error.message,
                       {{"line", error.line}, {"column", error.column}, {"field", "text"}}};
    }
    return text;
}

json use_case_json(const StoredFile& file, bool with_content) {
    json out = {{"id", file.name}, {"revision", file.revision}, {"file", "usecases/" + file.name + ".yaml"}};
    if (with_content) {
        out["text"] = file.content;
        try {
            out["model"] = yaml_to_json(file.content);
        } catch (const YamlSyntaxError& error) {
            out["model"] = nullptr;
            out["parse_error"] = {{"message", error.message}, {"line", error.line}, {"column", error.column}};
        }
    }
    return out;
}

bool constant_time_equal(const std::string& a, const std::string& b) {
    if (a.size() != b.size()) return false;
    unsigned char diff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
    return diff == 0;
}

std::string host_without_port(const std::string& host) {
    if (!host.empty() && host.front() == '[') {
        const auto close = host.find(']');
        return close == std::string::npos ? host : host.substr(0, close + 1);
    }
    const auto colon = host.rfind(':');
    return colon == std::string::npos ? host : host.substr(0, colon);
}

std::string content_type_for(const fs::path& path) {
    const std::string extension = path.extension().string();
    if (extension == ".html") return "text/html; charset=utf-8";
    if (extension == ".js" || extension == ".mjs") return "application/javascript; charset=utf-8";
    if (extension == ".css") return "text/css; charset=utf-8";
    if (extension == ".json" || extension == ".map") return "application/json; charset=utf-8";
    if (extension == ".svg") return "image/svg+xml; charset=utf-8";
    if (extension == ".png") return "image/png";
    if (extension == ".ico") return "image/x-icon";
    if (extension == ".woff2") return "font/woff2";
    if (extension == ".txt") return "text/plain; charset=utf-8";
    return "application/octet-stream";
}

std::string lower(std::string text) {
    for (auto& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return text;
}

std::string trim(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) return {};
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

// application/json, alone or with charset=utf-8 (quoted or not, any case); nothing else.
bool is_json_media_type(const std::string& header) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
        const auto semicolon = header.find(';', start);
        parts.push_back(trim(
            header.substr(start, semicolon == std::string::npos ? std::string::npos : semicolon - start)));
        if (semicolon == std::string::npos) break;
        start = semicolon + 1;
    }
    if (lower(parts[0]) != "application/json") return false;
    bool charset_seen = false;
    for (std::size_t i = 1; i < parts.size(); ++i) {
        const auto equals = parts[i].find('=');
        if (equals == std::string::npos) return false;
        const std::string name = lower(trim(parts[i].substr(0, equals)));
        std::string value = trim(parts[i].substr(equals + 1));
        if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
            value = value.substr(1, value.size() - 2);
        if (name != "charset" || lower(value) != "utf-8" || charset_seen) return false;
        charset_seen = true;
    }
    return true;
}

bool is_safe_method(const std::string& method) {
    return method == "GET" || method == "HEAD" || method == "OPTIONS";
}

// The value of a Content-Length header: digits only, or nullopt.
std::optional<std::size_t> parse_length(const std::string& text) {
    if (text.empty() || text.size() > 18) return std::nullopt;
    std::size_t value = 0;
    for (char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        value = value * 10 + static_cast<std::size_t>(c - '0');
    }
    return value;
}

std::string join(const std::vector<std::string>& items, const char* separator) {
    std::string out;
    for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
    return out;
}

constexpr std::size_t KIB = 1024;
constexpr std::size_t MIB = 1024 * KIB;
const char* CORS_ALLOWED_HEADERS = "Authorization, Content-Type, X-Optio-Client, X-Optio-Token";

const char* NOT_BUILT_PAGE =
    "<!doctype html><html><head><meta charset=\"utf-8\"><title>Optio Studio</title></head>"
    "<body style=\"font-family:sans-serif;max-width:40em;margin:4em auto\"><h1>Optio Studio</h1>"
    "<p>The studio's web app has not been built yet. From the repository, run</p>"
    "<pre>cd web &amp;&amp; npm ci &amp;&amp; npm run build</pre>"
    "<p>then start <code>optio studio</code> again (or pass <code>--web-dir</code>). "
    "The HTTP API under <code>/api/</code> works meanwhile.</p></body></html>";

}  // namespace

std::optional<std::string> normalise_origin(const std::string& text) {
    std::string origin = lower(trim(text));
    const auto scheme_end = origin.find("://");
    if (scheme_end == std::string::npos) return std::nullopt;
    const std::string scheme = origin.substr(0, scheme_end);
    if (scheme != "http" && scheme != "https") return std::nullopt;
    std::string authority = origin.substr(scheme_end + 3);
    if (!authority.empty() && authority.back() == '/') authority.pop_back();
    if (authority.empty() || authority.find_first_of("/?#@\\ ") != std::string::npos) return std::nullopt;
    std::string host = authority;
    std::string port;
    const auto close = authority.rfind(']');
    const auto colon = authority.rfind(':');
    if (colon != std::string::npos && (close == std::string::npos || colon > close)) {
        host = authority.substr(0, colon);
        port = authority.substr(colon + 1);
        const auto number = parse_length(port);
        if (!number || *number == 0 || *number > 65535) return std::nullopt;
        port = std::to_string(*number);
    }
    if (host.empty() || (host.front() == '[') != (host.back() == ']')) return std::nullopt;
    if ((scheme == "http" && port == "80") || (scheme == "https" && port == "443")) port.clear();
    return scheme + "://" + host + (port.empty() ? "" : ":" + port);
}

// Every API route. Bodies: a use case or a robot's files up to 8 MiB, a rename a few bytes.
const std::vector<StudioApi::Route>& StudioApi::routes() {
    static const std::vector<Route> table = {
        {"GET", {"api", "info"}, 0, &StudioApi::info},
        {"GET", {"api", "events"}, 0, &StudioApi::open_events},
        {"GET", {"api", "usecases"}, 0, &StudioApi::list_use_cases},
        {"POST", {"api", "usecases"}, 8 * MIB, &StudioApi::create_use_case},
        {"GET", {"api", "usecases", "{}"}, 0, &StudioApi::read_use_case},
        {"PUT", {"api", "usecases", "{}"}, 8 * MIB, &StudioApi::save_use_case},
        {"DELETE", {"api", "usecases", "{}"}, 0, &StudioApi::delete_use_case},
        {"POST", {"api", "usecases", "{}", "rename"}, 16 * KIB, &StudioApi::rename_use_case},
        {"GET", {"api", "usecases", "{}", "bundle"}, 0, &StudioApi::bundle_use_case},
        {"POST", {"api", "check"}, 8 * MIB, &StudioApi::run_service},
        {"POST", {"api", "compile"}, 8 * MIB, &StudioApi::run_service},
        {"POST", {"api", "plan"}, 8 * MIB, &StudioApi::run_service},
        {"POST", {"api", "refresh"}, 8 * MIB, &StudioApi::run_service},
        {"POST", {"api", "rules", "read"}, 8 * MIB, &StudioApi::rules_service},
        {"POST", {"api", "rules", "write"}, 8 * MIB, &StudioApi::rules_service},
        {"GET", {"api", "robots"}, 0, &StudioApi::list_robots},
        {"POST", {"api", "robots"}, 8 * MIB, &StudioApi::create_robot},
        // Before robots/{}: the first matching row runs, so "status" is this route, not a profile.
        {"GET", {"api", "robots", "status"}, 0, &StudioApi::robots_status},
        {"GET", {"api", "robots", "{}"}, 0, &StudioApi::read_robot},
        {"DELETE", {"api", "robots", "{}"}, 0, &StudioApi::delete_robot},
        {"POST", {"api", "robots", "{}", "rename"}, 16 * KIB, &StudioApi::rename_robot},
        {"PUT", {"api", "robots", "{}", "files", "{}"}, 8 * MIB, &StudioApi::write_robot_file},
        {"DELETE", {"api", "robots", "{}", "files", "{}"}, 0, &StudioApi::delete_robot_file},
        {"GET", {"api", "robots", "{}", "catalogues", "{}"}, 0, &StudioApi::read_catalogue},
        {"PUT", {"api", "robots", "{}", "catalogues", "{}"}, 4 * MIB, &StudioApi::save_catalogue},
        {"POST", {"api", "robots", "{}", "catalogues", "{}", "check"}, 4 * MIB, &StudioApi::check_catalogue},
        {"GET", {"api", "runs"}, 0, &StudioApi::list_runs},
        {"POST", {"api", "runs"}, 64 * KIB, &StudioApi::start_run},
        {"GET", {"api", "runs", "{}"}, 0, &StudioApi::read_run},
        {"GET", {"api", "runs", "{}", "events"}, 0, &StudioApi::run_events},
        {"GET", {"api", "runs", "{}", "trace.jsonl"}, 0, &StudioApi::run_trace},
        {"POST", {"api", "runs", "{}", "control"}, 16 * KIB, &StudioApi::control_run},
        {"POST", {"api", "runs", "{}", "inject"}, 16 * KIB, &StudioApi::inject_run},
        {"POST", {"api", "runs", "{}", "scenario"}, 16 * KIB, &StudioApi::record_scenario},
        {"GET", {"api", "scenarios"}, 0, &StudioApi::list_scenarios},
    };
    return table;
}

namespace {

using Route = StudioApi::Route;

// The methods a path answers to, for Allow: its routes' methods, HEAD where GET is, and OPTIONS.
std::vector<std::string> allowed_methods(const std::vector<const Route*>& matching) {
    std::vector<std::string> methods;
    for (const Route* route : matching) {
        methods.push_back(route->method);
        if (route->method == "GET") methods.emplace_back("HEAD");
    }
    methods.emplace_back("OPTIONS");
    return methods;
}

HttpResponse no_content(const std::vector<std::string>& allow) {
    HttpResponse response;
    response.status = 204;
    response.content_type.clear();
    response.headers.emplace_back("Allow", join(allow, ", "));
    return response;
}

HttpResponse method_not_allowed(const HttpRequest& request, const std::vector<std::string>& allow) {
    HttpResponse response = error_response(
        405, "studio.method-not-allowed",
        request.method + " is not allowed on " + request.path + " (allowed: " + join(allow, ", ") + ")",
        {{"allow", allow}});
    response.headers.emplace_back("Allow", join(allow, ", "));
    return response;
}

}  // namespace

StudioApi::StudioApi(ApiOptions options)
    : options_(std::move(options)),
      project_(options_.project_dir),
      service_(project_),
      streams_(options_.max_streams_per_client, options_.max_streams),
      runs_(std::make_shared<RunRegistry>(project_.root())) {
    table_ = routes();
    for (const auto& route : options_.mounted)
        table_.push_back(Route{route.method, route.pattern, route.body_limit, nullptr, &route});
    std::error_code error;
    if (!options_.web_dir.empty() && fs::is_directory(options_.web_dir, error)) {
        web_root_ = fs::canonical(options_.web_dir, error);
        if (error) web_root_.clear();
    }
}

StudioApi::~StudioApi() = default;

HttpResponse StudioApi::handle(const HttpRequest& request) {
    HttpResponse response;
    try {
        response = dispatch(request);
    } catch (const ApiError& error) {
        response = error_response(error.status, error.code, error.message, error.extra);
    } catch (const NestingTooDeep& error) {
        response = error_response(400, "studio.too-deep",
                                  "request body: nested deeper than " + std::to_string(MAX_NESTING) +
                                      " levels at '" + error.pointer + "'",
                                  {{"pointer", error.pointer}});
    } catch (const ProjectError& error) {
        json extra = json::object();
        if (!error.current_revision().empty()) extra["current_revision"] = error.current_revision();
        response = error_response(error.status(), error.code(), error.what(), extra);
    } catch (const json::exception& error) {
        // A body that parsed but does not fit where a handler reads it.
        response = error_response(400, "studio.bad-body", std::string("request body: ") + error.what());
    } catch (const std::exception& error) {
        // Never a stack trace: a plain message the UI can show.
        response = error_response(500, "studio.internal-error",
                                  std::string("internal error in the studio server: ") + error.what());
    }
    add_cors_headers(request, response);
    return response;
}

bool StudioApi::origin_allowed(const std::string& origin) const {
    return std::find(options_.allowed_origins.begin(), options_.allowed_origins.end(), origin) !=
           options_.allowed_origins.end();
}

void StudioApi::add_cors_headers(const HttpRequest& request, HttpResponse& response) const {
    const auto origin = normalise_origin(request.header("origin"));
    if (!origin || !origin_allowed(*origin)) return;
    response.headers.emplace_back("Access-Control-Allow-Origin", *origin);
    response.headers.emplace_back("Vary", "Origin");
}

std::optional<HttpResponse> StudioApi::screen(const HttpRequest& head) const {
    const auto host_header = head.headers.find("host");
    if (host_header == head.headers.end() || trim(host_header->second).empty()) {
        return error_response(400, "studio.missing-host",
                              "request without a Host header (HTTP/1.1 requires one)");
    }
    const std::string host = lower(trim(host_header->second));
    if (options_.check_host && options_.token.empty()) {
        const std::string name = host_without_port(host);
        if (name != "localhost" && name != "127.0.0.1" && name != "[::1]") {
            return error_response(
                403, "studio.bad-host",
                "this studio only answers to localhost; start it with --host and --token to "
                "reach it from elsewhere");
        }
    }
    const auto segments = split_path(head.path);
    if (segments.empty() || segments[0] != "api") {
        const std::vector<std::string> allow = {"GET", "HEAD", "OPTIONS"};
        if (head.method == "OPTIONS") return no_content(allow);
        if (head.method != "GET" && head.method != "HEAD") return method_not_allowed(head, allow);
        return std::nullopt;
    }

    std::vector<const Route*> matching;
    const Route* route = nullptr;
    std::vector<std::string> params;
    for (const Route& candidate : table_) {
        if (!candidate.matches(segments, params)) continue;
        matching.push_back(&candidate);
        if (candidate.method == head.method || (head.method == "HEAD" && candidate.method == "GET")) {
            route = &candidate;
        }
    }
    if (matching.empty()) return error_response(404, "studio.no-route", "no such API route: " + head.path);
    const auto allow = allowed_methods(matching);
    if (head.method == "OPTIONS") {
        // A preflight carries no credentials: answered before the token check,
        // with CORS permissions only for a configured origin.
        HttpResponse response = no_content(allow);
        const auto origin = normalise_origin(head.header("origin"));
        if (origin && origin_allowed(*origin)) {
            response.headers.emplace_back("Access-Control-Allow-Methods", join(allow, ", "));
            response.headers.emplace_back("Access-Control-Allow-Headers", CORS_ALLOWED_HEADERS);
            response.headers.emplace_back("Access-Control-Max-Age", "600");
        }
        return response;
    }
    if (route == nullptr) return method_not_allowed(head, allow);

    if (!is_safe_method(head.method)) {
        // Cross-site request forgery: a browser names the page that sends a
        // request in Origin and Sec-Fetch-Site; tools such as curl send neither.
        const std::string origin_header = trim(head.header("origin"));
        const auto origin = normalise_origin(origin_header);
        const bool listed = origin && origin_allowed(*origin);
        const auto own = normalise_origin("http://" + host);
        if (!origin_header.empty() && !listed && (!origin || origin != own)) {
            return error_response(403, "studio.cross-origin",
                                  origin ? "a page at " + *origin +
                                               " may not change this studio; start it with --allow-origin " +
                                               *origin + " to allow that page"
                                         : "a page without an origin of its own (Origin: " + origin_header +
                                               ") may not change this studio",
                                  {{"origin", origin_header}});
        }
        const std::string site = lower(trim(head.header("sec-fetch-site")));
        if (!site.empty() && site != "same-origin" && site != "none" && !listed) {
            return error_response(
                403, "studio.cross-origin",
                "a " + site + " page may not change this studio (Sec-Fetch-Site: " + site + ")",
                {{"origin", origin_header}});
        }
    }
    if (!options_.token.empty()) {
        std::string given;
        const std::string authorization = head.header("authorization");
        if (authorization.rfind("Bearer ", 0) == 0) given = authorization.substr(7);
        if (given.empty()) given = head.header("x-optio-token");
        // In the address only for reads (EventSource cannot set headers): a
        // write must carry it in a header, which a foreign page cannot add
        // without a preflight this studio refuses.
        if (given.empty() && is_safe_method(head.method)) given = head.query_value("token");
        if (!constant_time_equal(given, options_.token)) {
            return error_response(
                401, "studio.unauthorized",
                is_safe_method(head.method)
                    ? "this studio requires its access token (the one printed when it started)"
                    : "this studio requires its access token in an 'Authorization: Bearer' header on writes");
        }
    }
    if (route->body_limit > 0) {
        const std::string length_header = head.header("content-length");
        const bool chunked = !head.header("transfer-encoding").empty();
        if (length_header.empty() && !chunked && head.body.empty()) {
            return error_response(
                411, "studio.length-required",
                head.method + " " + head.path + " takes a JSON body: send it with a Content-Length header");
        }
        const auto length =
            length_header.empty() ? std::optional<std::size_t>(0) : parse_length(length_header);
        if (!length) {
            return error_response(400, "studio.bad-length",
                                  "Content-Length '" + length_header + "' is not a number of bytes");
        }
        if (std::max(*length, head.body.size()) > route->body_limit) {
            return error_response(413, "studio.too-large",
                                  "request body larger than " + std::to_string(route->body_limit / KIB) +
                                      " KiB, the most " + head.method + " " + head.path + " takes");
        }
        if (*length > 0 || chunked || !head.body.empty()) {
            const std::string type = head.header("content-type");
            if (!is_json_media_type(type)) {
                const bool multipart = lower(type).rfind("multipart/", 0) == 0;
                return error_response(
                    415, "studio.bad-content-type",
                    std::string("request body: ") +
                        (multipart      ? "multipart bodies (forms, file uploads) are not accepted; "
                         : type.empty() ? "no Content-Type given; "
                                        : "'" + type + "' is not accepted; ") +
                        "send JSON with 'Content-Type: application/json'",
                    {{"content_type", type}});
            }
        }
    }
    return std::nullopt;
}

HttpResponse StudioApi::dispatch(const HttpRequest& request) {
    if (auto answer = screen(request)) return std::move(*answer);
    const auto segments = split_path(request.path);
    if (segments.empty() || segments[0] != "api") return serve_static(request);
    const std::string method = request.method == "HEAD" ? "GET" : request.method;
    std::vector<std::string> params;
    for (const Route& route : table_) {
        if (route.method == method && route.matches(segments, params)) {
            if (route.mounted) {
                const json body = route.body_limit > 0 ? parse_body(request) : json();
                return route.mounted->handler(request, params, body);
            }
            return (this->*route.handler)(Call{request, route, params, request.header("x-optio-client")});
        }
    }
    return error_response(404, "studio.no-route",
                          "no such API route: " + request.path);  // screen() answers first
}

HttpResponse StudioApi::info(const Call&) {
    return json_response(200, {{"name", "Optio Studio"},
                               {"version", version()},
                               {"revision", git_revision()},
                               {"project", project_.root().filename().string()},
                               {"web_app_built", !web_root_.empty()}});
}

HttpResponse StudioApi::open_events(const Call& call) {
    const std::string client = call.request.remote_address.empty() ? "-" : call.request.remote_address;
    ClientQuota::Refusal refusal = ClientQuota::Refusal::none;
    auto slot = streams_.acquire(client, refusal);
    if (!slot) {
        HttpResponse refused =
            refusal == ClientQuota::Refusal::client_full
                ? error_response(429, "studio.too-many-streams",
                                 "this client already holds " +
                                     std::to_string(options_.max_streams_per_client) +
                                     " event streams; close a tab",
                                 {{"limit", options_.max_streams_per_client}})
                : error_response(503, "studio.busy",
                                 "the studio already serves " + std::to_string(options_.max_streams) +
                                     " event streams; try again later",
                                 {{"limit", options_.max_streams}});
        refused.headers.emplace_back("Retry-After", "5");
        return refused;
    }
    HttpResponse response;
    response.event_stream = true;
    response.stream_slot = std::move(slot);
    response.content_type = "text/event-stream";
    return response;
}

HttpResponse StudioApi::list_use_cases(const Call&) {
    json list = json::array();
    for (const auto& entry : project_.list_use_cases()) {
        list.push_back({{"id", entry.name},
                        {"revision", entry.revision},
                        {"size", entry.size},
                        {"file", "usecases/" + entry.name + ".yaml"}});
    }
    return json_response(200, {{"usecases", list}});
}

HttpResponse StudioApi::create_use_case(const Call& call) {
    const json body = parse_body(call.request);
    const std::string id = string_field(body, "id", true);
    const bool has_content = body.contains("model") || body.contains("text");
    const std::string text =
        has_content ? service_.canonical_text(use_case_text(body)) : json_to_yaml(json::object());
    const auto file = project_.create_use_case(id, text);
    call.publish(events_, "created", {{"kind", "usecase"}, {"id", id}, {"revision", file.revision}});
    return json_response(201, use_case_json(file, true));
}

HttpResponse StudioApi::read_use_case(const Call& call) {
    return json_response(200, use_case_json(project_.read_use_case(call.params[0]), true));
}

HttpResponse StudioApi::save_use_case(const Call& call) {
    const std::string& id = call.params[0];
    const json body = parse_body(call.request);
    const std::string revision = string_field(body, "revision", true);
    const std::string text = service_.canonical_text(use_case_text(body));
    try {
        const auto file = project_.save_use_case(id, text, revision);
        call.publish(events_, "saved", {{"kind", "usecase"}, {"id", id}, {"revision", file.revision}});
        return json_response(200, use_case_json(file, false));
    } catch (const ProjectError& error) {
        if (error.status() != 409) throw;
        return error_response(
            409, error.code(), error.what(),
            {{"your_revision", revision}, {"current_revision", error.current_revision()}, {"id", id}});
    }
}

HttpResponse StudioApi::delete_use_case(const Call& call) {
    const std::string& id = call.params[0];
    project_.delete_use_case(id, call.request.query_value("revision"));
    call.publish(events_, "deleted", {{"kind", "usecase"}, {"id", id}});
    return json_response(200, {{"deleted", id}});
}

HttpResponse StudioApi::rename_use_case(const Call& call) {
    const std::string& id = call.params[0];
    const json body = parse_body(call.request);
    const std::string to = string_field(body, "to", true);
    const auto file = project_.rename_use_case(id, to);
    call.publish(events_, "renamed",
                 {{"kind", "usecase"}, {"id", id}, {"to", to}, {"revision", file.revision}});
    return json_response(200, use_case_json(file, false));
}

HttpResponse StudioApi::bundle_use_case(const Call& call) {
    const std::string& id = call.params[0];
    const auto file = project_.read_use_case(id);
    json diagnostics;
    auto entries = service_.bundle(file.content, "usecases/" + id + ".yaml", diagnostics);
    if (entries.empty()) {
        return error_response(422, "studio.does-not-compile",
                              "use case '" + id + "' has errors; fix them before downloading its bundle",
                              {{"diagnostics", diagnostics}});
    }
    for (auto& entry : entries) entry.name = id + "/" + entry.name;
    HttpResponse response;
    response.content_type = "application/zip";
    response.body = write_zip(entries);
    response.headers.emplace_back("Content-Disposition", "attachment; filename=\"" + id + ".zip\"");
    return response;
}

// check / compile / plan / refresh, on a model in the body or a saved use case.
HttpResponse StudioApi::run_service(const Call& call) {
    const std::string& what = call.route.pattern[1];
    const json body = parse_body(call.request);
    std::string text;
    std::string file_name = "<editor>";
    const std::string id = string_field(body, "id", false);
    if (!id.empty() && !body.contains("model") && !body.contains("text")) {
        text = project_.read_use_case(id).content;
        file_name = "usecases/" + id + ".yaml";
    } else {
        text = use_case_text(body);
        if (!id.empty()) file_name = "usecases/" + id + ".yaml";
    }
    if (what == "check") return json_response(200, service_.check(text, file_name));
    if (what == "compile") return json_response(200, service_.compile(text, file_name));
    const std::string problem = string_field(body, "problem", false);
    if (what == "refresh") return json_response(200, service_.refresh(text, file_name, problem));
    return json_response(200, service_.plan(text, file_name, problem));
}

// The rule editors' reader and writer: the rules library behind the API.
HttpResponse StudioApi::rules_service(const Call& call) {
    const json body = parse_body(call.request);
    if (call.route.pattern[2] == "read")
        return json_response(200, service_.read_rules(string_field(body, "text", true)));
    return json_response(200, service_.write_rules(body));
}

HttpResponse StudioApi::list_robots(const Call&) {
    json list = json::array();
    for (const auto& robot : project_.list_robots()) {
        json files = json::array();
        for (const auto& file : robot.files) {
            files.push_back({{"name", file.name}, {"revision", file.revision}, {"size", file.size}});
        }
        list.push_back({{"name", robot.name}, {"files", files}});
    }
    return json_response(200, {{"robots", list}});
}

HttpResponse StudioApi::create_robot(const Call& call) {
    const json body = parse_body(call.request);
    const std::string name = string_field(body, "name", true);
    std::map<std::string, std::string> files;
    if (body.contains("files")) {
        if (!body["files"].is_object()) {
            throw ApiError{400,
                           "studio.bad-field",
                           "request body: field 'files' must map file names to their text",
                           {{"field", "files"}}};
        }
        for (const auto& [file, content] : body["files"].items()) {
            if (!content.is_string()) {
                throw ApiError{400,
                               "studio.bad-field",
                               "request body: files['" + file + "'] must be a string",
                               {{"field", "files." + file}}};
            }
            files[file] = content.get<std::string>();
        }
    }
    project_.create_robot(name, files);
    call.publish(events_, "created", {{"kind", "robot"}, {"id", name}});
    return json_response(201, {{"name", name}});
}

HttpResponse StudioApi::read_robot(const Call& call) {
    const std::string& name = call.params[0];
    json files = json::array();
    for (const auto& file : project_.read_robot(name)) {
        files.push_back({{"name", file.name}, {"revision", file.revision}, {"text", file.content}});
    }
    return json_response(200, {{"name", name}, {"files", files}});
}

HttpResponse StudioApi::delete_robot(const Call& call) {
    const std::string& name = call.params[0];
    project_.delete_robot(name);
    call.publish(events_, "deleted", {{"kind", "robot"}, {"id", name}});
    return json_response(200, {{"deleted", name}});
}

HttpResponse StudioApi::rename_robot(const Call& call) {
    const std::string& name = call.params[0];
    const json body = parse_body(call.request);
    const std::string to = string_field(body, "to", true);
    project_.rename_robot(name, to);
    call.publish(events_, "renamed", {{"kind", "robot"}, {"id", name}, {"to", to}});
    return json_response(200, {{"name", to}});
}

HttpResponse StudioApi::write_robot_file(const Call& call) {
    const std::string& name = call.params[0];
    const std::string& file = call.params[1];
    const json body = parse_body(call.request);
    const std::string text = string_field(body, "text", true);
    const std::string revision = string_field(body, "revision", false);
    check_catalogue_file(project_, name, file, text);
    try {
        const auto stored = project_.write_robot_file(name, file, text, revision);
        call.publish(events_, "saved",
                     {{"kind", "robot"}, {"id", name}, {"file", file}, {"revision", stored.revision}});
        return json_response(200, {{"name", file}, {"revision", stored.revision}});
    } catch (const ProjectError& error) {
        if (error.status() != 409) throw;
        return error_response(409, error.code(), error.what(),
                              {{"your_revision", revision}, {"current_revision", error.current_revision()}});
    }
}

HttpResponse StudioApi::delete_robot_file(const Call& call) {
    const std::string& name = call.params[0];
    const std::string& file = call.params[1];
    project_.delete_robot_file(name, file);
    call.publish(events_, "deleted", {{"kind", "robot"}, {"id", name}, {"file", file}});
    return json_response(200, {{"deleted", file}});
}

HttpResponse StudioApi::serve_static(const HttpRequest& request) const {
    HttpResponse response;
    if (web_root_.empty() || !fs::is_regular_file(web_root_ / "index.html")) {
        response.content_type = "text/html; charset=utf-8";
        response.body = NOT_BUILT_PAGE;
        return response;
    }
    const auto segments = split_path(request.path);
    for (const auto& segment : segments) {
        if (segment == ".." || segment == "." || segment.find('\\') != std::string::npos ||
            segment.find('\0') != std::string::npos) {
            return error_response(400, "studio.bad-path", "path segments '.' and '..' are not allowed");
        }
    }
    fs::path path = web_root_;
    for (const auto& segment : segments) path /= segment;
    std::error_code error;
    fs::path resolved = fs::weakly_canonical(path, error);
    auto inside_web_root = [&](const fs::path& p) {
        auto it = p.begin();
        for (auto r = web_root_.begin(); r != web_root_.end(); ++r, ++it) {
            if (it == p.end() || *it != *r) return false;
        }
        return true;
    };
    if (error || !inside_web_root(resolved)) {
        return error_response(403, "studio.outside-project", "that path lies outside the web app's folder");
    }
    if (!fs::is_regular_file(resolved, error)) {
        // App routes (no extension) get the app; missing assets get a 404.
        const bool looks_like_file = !segments.empty() && segments.back().find('.') != std::string::npos;
        if (looks_like_file) return error_response(404, "studio.not-found", "no such file: " + request.path);
        resolved = web_root_ / "index.html";
    }
    std::ifstream in(resolved, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    response.body = content.str();
    response.content_type = content_type_for(resolved);
    const bool hashed_asset = segments.size() >= 2 && segments[0] == "assets";
    response.headers.emplace_back("Cache-Control",
                                  hashed_asset ? "public, max-age=31536000, immutable" : "no-cache");
    return response;
}

}  // namespace optio::server
