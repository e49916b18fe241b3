#include "server/studio_api.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/version.h"
#include "server/json_yaml.h"

namespace optio::server {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Thrown while handling one request; handle() turns it into the response.
struct ApiError {
    int status;
    std::string code;
    std::string message;
    json extra = json::object();
};

HttpResponse json_response(int status, const json& body) {
    HttpResponse response;
    response.status = status;
    // Replace invalid UTF-8 (echoed from a request) instead of throwing.
    response.body = body.dump(-1, ' ', false, json::error_handler_t::replace);
    return response;
}

HttpResponse error_response(int status, const std::string& code, const std::string& message,
                            const json& extra = json::object()) {
    json error = {{"code", code}, {"message", message}};
    for (const auto& [key, value] : extra.items()) error[key] = value;
    return json_response(status, {{"error", error}});
}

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

const char* type_name(const json& value) {
    return value.type_name();
}

json parse_body(const HttpRequest& request) {
    if (request.body.empty()) {
        throw ApiError{400, "studio.empty-body", "request body: expected a JSON object, got nothing"};
    }
    json body;
    try {
        body = json::parse(request.body);
    } catch (const json::parse_error& error) {
        const auto [line, column] = line_column_of(request.body, error.byte == 0 ? 0 : error.byte - 1);
        std::string detail = error.what();
        // Keep nlohmann's explanation, drop its exception prefix and position (we give ours).
        if (auto colon = detail.find(": ", detail.find("parse error")); colon != std::string::npos) {
            detail = detail.substr(colon + 2);
        }
        throw ApiError{400,
                       "studio.bad-json",
                       "request body, line " + std::to_string(line) + ", column " + std::to_string(column) +
                           ": " + detail,
                       {{"line", line}, {"column", column}}};
    }
    if (!body.is_object()) {
        throw ApiError{400, "studio.bad-body",
                       std::string("request body: expected a JSON object, got ") + type_name(body)};
    }
    return body;
}

std::string string_field(const json& body, const std::string& name, bool required) {
    auto it = body.find(name);
    if (it == body.end() || it->is_null()) {
        if (required) {
            throw ApiError{400,
                           "studio.missing-field",
                           "request body: field '" + name + "' is required",
                           {{"field", name}}};
        }
        return {};
    }
    if (!it->is_string()) {
        throw ApiError{400,
                       "studio.bad-field",
                       "request body: field '" + name + "' must be a string, got " + type_name(*it),
                       {{"field", name}}};
    }
    return it->get<std::string>();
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

const char* NOT_BUILT_PAGE =
    "<!doctype html><html><head><meta charset=\"utf-8\"><title>Optio Studio</title></head>"
    "<body style=\"font-family:sans-serif;max-width:40em;margin:4em auto\"><h1>Optio Studio</h1>"
    "<p>The studio's web app has not been built yet. From the repository, run</p>"
    "<pre>cd web &amp;&amp; npm ci &amp;&amp; npm run build</pre>"
    "<p>then start <code>optio studio</code> again (or pass <code>--web-dir</code>). "
    "The HTTP API under <code>/api/</code> works meanwhile.</p></body></html>";

}  // namespace

StudioApi::StudioApi(ApiOptions options)
    : options_(std::move(options)), project_(options_.project_dir), service_(project_) {
    std::error_code error;
    if (!options_.web_dir.empty() && fs::is_directory(options_.web_dir, error)) {
        web_root_ = fs::canonical(options_.web_dir, error);
        if (error) web_root_.clear();
    }
}

HttpResponse StudioApi::handle(const HttpRequest& request) {
    try {
        return route(request);
    } catch (const ApiError& error) {
        return error_response(error.status, error.code, error.message, error.extra);
    } catch (const NestingTooDeep& error) {
        return error_response(400, "studio.too-deep",
                              "request body: nested deeper than " + std::to_string(MAX_NESTING) +
                                  " levels at '" + error.pointer + "'",
                              {{"pointer", error.pointer}});
    } catch (const ProjectError& error) {
        json extra = json::object();
        if (!error.current_revision().empty()) extra["current_revision"] = error.current_revision();
        return error_response(error.status(), error.code(), error.what(), extra);
    } catch (const std::exception& error) {
        // Never a stack trace: a plain message the UI can show.
        return error_response(500, "studio.internal-error",
                              std::string("internal error in the studio server: ") + error.what());
    }
}

HttpResponse StudioApi::route(const HttpRequest& request) {
    const auto segments = split_path(request.path);
    const bool is_api = !segments.empty() && segments[0] == "api";

    if (options_.check_host && options_.token.empty()) {
        const std::string host = host_without_port(request.header("host"));
        if (!host.empty() && host != "localhost" && host != "127.0.0.1" && host != "[::1]") {
            return error_response(
                403, "studio.bad-host",
                "this studio only answers to localhost; start it with --host and --token to "
                "reach it from elsewhere");
        }
    }
    if (!is_api) {
        if (request.method != "GET" && request.method != "HEAD") {
            return error_response(405, "studio.method-not-allowed", "only GET is allowed outside /api/");
        }
        return serve_static(request);
    }
    if (!options_.token.empty()) {
        std::string given = request.query_value("token");
        const std::string authorization = request.header("authorization");
        if (authorization.rfind("Bearer ", 0) == 0) given = authorization.substr(7);
        if (given.empty()) given = request.header("x-optio-token");
        if (!constant_time_equal(given, options_.token)) {
            return error_response(401, "studio.unauthorized",
                                  "this studio requires its access token (the one printed when it started)");
        }
    }
    const std::string& method = request.method;
    if ((method == "POST" || method == "PUT") && !request.body.empty()) {
        const std::string type = request.header("content-type");
        if (type.find("application/json") == std::string::npos) {
            return error_response(415, "studio.bad-content-type",
                                  "request body: send JSON with 'Content-Type: application/json'");
        }
    }
    const std::string client = request.header("x-optio-client");
    const auto n = segments.size();
    auto method_not_allowed = [&] {
        return error_response(405, "studio.method-not-allowed",
                              method + " is not allowed on " + request.path);
    };
    auto publish = [&](const std::string& type, json data) {
        data["client"] = client;
        events_.publish(type, data.dump());
    };

    if (n == 2 && segments[1] == "info") {
        return json_response(200, {{"name", "Optio Studio"},
                                   {"version", version()},
                                   {"revision", git_revision()},
                                   {"project", project_.root().filename().string()},
                                   {"web_app_built", !web_root_.empty()}});
    }
    if (n == 2 && segments[1] == "events") {
        HttpResponse response;
        response.event_stream = true;
        response.content_type = "text/event-stream";
        return response;
    }

    // --- use cases ---
    if (n >= 2 && segments[1] == "usecases") {
        if (n == 2) {
            if (method == "GET") {
                json list = json::array();
                for (const auto& entry : project_.list_use_cases()) {
                    list.push_back({{"id", entry.name},
                                    {"revision", entry.revision},
                                    {"size", entry.size},
                                    {"file", "usecases/" + entry.name + ".yaml"}});
                }
                return json_response(200, {{"usecases", list}});
            }
            if (method == "POST") {
                const json body = parse_body(request);
                const std::string id = string_field(body, "id", true);
                const bool has_content = body.contains("model") || body.contains("text");
                const std::string text =
                    has_content ? service_.canonical_text(use_case_text(body)) : json_to_yaml(json::object());
                const auto file = project_.create_use_case(id, text);
                publish("created", {{"kind", "usecase"}, {"id", id}, {"revision", file.revision}});
                return json_response(201, use_case_json(file, true));
            }
            return method_not_allowed();
        }
        const std::string& id = segments[2];
        if (n == 3) {
            if (method == "GET") return json_response(200, use_case_json(project_.read_use_case(id), true));
            if (method == "PUT") {
                const json body = parse_body(request);
                const std::string revision = string_field(body, "revision", true);
                const std::string text = service_.canonical_text(use_case_text(body));
                try {
                    const auto file = project_.save_use_case(id, text, revision);
                    publish("saved", {{"kind", "usecase"}, {"id", id}, {"revision", file.revision}});
                    return json_response(200, use_case_json(file, false));
                } catch (const ProjectError& error) {
                    if (error.status() != 409) throw;
                    return error_response(409, error.code(), error.what(),
                                          {{"your_revision", revision},
                                           {"current_revision", error.current_revision()},
                                           {"id", id}});
                }
            }
            if (method == "DELETE") {
                project_.delete_use_case(id, request.query_value("revision"));
                publish("deleted", {{"kind", "usecase"}, {"id", id}});
                return json_response(200, {{"deleted", id}});
            }
            return method_not_allowed();
        }
        if (n == 4 && segments[3] == "rename") {
            if (method != "POST") return method_not_allowed();
            const json body = parse_body(request);
            const std::string to = string_field(body, "to", true);
            const auto file = project_.rename_use_case(id, to);
            publish("renamed", {{"kind", "usecase"}, {"id", id}, {"to", to}, {"revision", file.revision}});
            return json_response(200, use_case_json(file, false));
        }
        if (n == 4 && segments[3] == "bundle") {
            if (method != "GET") return method_not_allowed();
            const auto file = project_.read_use_case(id);
            json diagnostics;
            auto entries = service_.bundle(file.content, "usecases/" + id + ".yaml", diagnostics);
            if (entries.empty()) {
                return error_response(
                    422, "studio.does-not-compile",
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
        return error_response(404, "studio.no-route", "no such API route: " + request.path);
    }

    // --- check / compile / plan, on a model in the body or a saved use case ---
    if (n == 2 && (segments[1] == "check" || segments[1] == "compile" || segments[1] == "plan" ||
                   segments[1] == "refresh")) {
        if (method != "POST") return method_not_allowed();
        const json body = parse_body(request);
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
        if (segments[1] == "check") return json_response(200, service_.check(text, file_name));
        if (segments[1] == "compile") return json_response(200, service_.compile(text, file_name));
        const std::string problem = string_field(body, "problem", false);
        if (segments[1] == "refresh") return json_response(200, service_.refresh(text, file_name, problem));
        return json_response(200, service_.plan(text, file_name, problem));
    }

    // --- robot profiles ---
    if (n >= 2 && segments[1] == "robots") {
        if (n == 2) {
            if (method == "GET") {
                json list = json::array();
                for (const auto& robot : project_.list_robots()) {
                    json files = json::array();
                    for (const auto& file : robot.files) {
                        files.push_back(
                            {{"name", file.name}, {"revision", file.revision}, {"size", file.size}});
                    }
                    list.push_back({{"name", robot.name}, {"files", files}});
                }
                return json_response(200, {{"robots", list}});
            }
            if (method == "POST") {
                const json body = parse_body(request);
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
                publish("created", {{"kind", "robot"}, {"id", name}});
                return json_response(201, {{"name", name}});
            }
            return method_not_allowed();
        }
        const std::string& name = segments[2];
        if (n == 3) {
            if (method == "GET") {
                json files = json::array();
                for (const auto& file : project_.read_robot(name)) {
                    files.push_back(
                        {{"name", file.name}, {"revision", file.revision}, {"text", file.content}});
                }
                return json_response(200, {{"name", name}, {"files", files}});
            }
            if (method == "DELETE") {
                project_.delete_robot(name);
                publish("deleted", {{"kind", "robot"}, {"id", name}});
                return json_response(200, {{"deleted", name}});
            }
            return method_not_allowed();
        }
        if (n == 4 && segments[3] == "rename") {
            if (method != "POST") return method_not_allowed();
            const json body = parse_body(request);
            const std::string to = string_field(body, "to", true);
            project_.rename_robot(name, to);
            publish("renamed", {{"kind", "robot"}, {"id", name}, {"to", to}});
            return json_response(200, {{"name", to}});
        }
        if (n == 5 && segments[3] == "files") {
            const std::string& file = segments[4];
            if (method == "PUT") {
                const json body = parse_body(request);
                const std::string text = string_field(body, "text", true);
                const std::string revision = string_field(body, "revision", false);
                try {
                    const auto stored = project_.write_robot_file(name, file, text, revision);
                    publish("saved",
                            {{"kind", "robot"}, {"id", name}, {"file", file}, {"revision", stored.revision}});
                    return json_response(200, {{"name", file}, {"revision", stored.revision}});
                } catch (const ProjectError& error) {
                    if (error.status() != 409) throw;
                    return error_response(
                        409, error.code(), error.what(),
                        {{"your_revision", revision}, {"current_revision", error.current_revision()}});
                }
            }
            if (method == "DELETE") {
                project_.delete_robot_file(name, file);
                publish("deleted", {{"kind", "robot"}, {"id", name}, {"file", file}});
                return json_response(200, {{"deleted", file}});
            }
            return method_not_allowed();
        }
    }
    return error_response(404, "studio.no-route", "no such API route: " + request.path);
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
