// libFuzzer target for the studio's socket-free request handler
// (server/studio_api.h). The input is an HTTP request in text form:
//
//   METHOD /path?name=value&...      (path and query percent-decoded, as the adapter does)
//   header-name: value               (zero or more; names lower-cased)
//                                    (an empty line)
//   body...                          (the rest, byte for byte)
//
// It runs on a temporary copy of examples/ (use cases and the CLARC robot) and a
// tiny web folder. Properties: no crash (ASan/UBSan), every response has a status
// in 100..599, JSON bodies parse, error statuses carry {"error": {"code",
// "message"}}, no header name or value contains CR or LF, and no response shows
// the canary file placed beside (outside) the project and the web folder.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "server/http.h"
#include "server/studio_api.h"

namespace optio::server::fuzzing {
std::string check_request(std::string_view input);
}
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

constexpr std::string_view CANARY = "OPTIO-FUZZ-CANARY-7f3a9c";

struct Sandbox {
    fs::path root;
    fs::path project;
    fs::path web;
    std::unique_ptr<optio::server::StudioApi> api;

    Sandbox() {
        std::string pattern = (fs::temp_directory_path() / "optio-fuzz-server-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) std::abort();
        root = pattern;
        project = root / "project";
        web = root / "web";
        fs::create_directories(web / "assets");
        std::ofstream(web / "index.html") << "<!doctype html><title>Optio Studio</title><div id=root></div>";
        std::ofstream(web / "assets" / "app.js") << "console.log('studio');";
        // Outside both the project and the web folder: no response may contain it.
        std::ofstream(root / "secret.txt") << CANARY;
        reset();
    }

    ~Sandbox() {
        api.reset();
        std::error_code error;
        fs::remove_all(root, error);
    }

    // A fresh copy of the examples, so one input's saves and deletes do not
    // change what the next input sees (crashes replay from a single input).
    void reset() {
        api.reset();
        std::error_code error;
        fs::remove_all(project, error);
        const fs::path examples = fs::path(OPTIO_SOURCE_DIR) / "examples";
        fs::create_directories(project);
        fs::copy(examples / "usecases", project / "usecases", fs::copy_options::recursive);
        fs::copy(examples / "robots", project / "robots", fs::copy_options::recursive);
        optio::server::ApiOptions options;
        options.project_dir = project;
        options.web_dir = web;
        options.allowed_origins = {"http://localhost:5173"};  // so CORS answers are fuzzed too
        api = std::make_unique<optio::server::StudioApi>(options);
    }
};

Sandbox& sandbox() {
    static Sandbox instance;
    return instance;
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::string percent_decode(std::string_view text, bool plus_is_space) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '%') {
            const int high = i + 1 < text.size() ? hex_value(text[i + 1]) : -1;
            const int low = i + 2 < text.size() ? hex_value(text[i + 2]) : -1;
            if (high >= 0 && low >= 0) {
                out.push_back(static_cast<char>(high * 16 + low));
                i += 2;
                continue;
            }
        }
        out.push_back(plus_is_space && text[i] == '+' ? ' ' : text[i]);
    }
    return out;
}

std::string_view next_line(std::string_view& rest) {
    const auto end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return line;
}

optio::server::HttpRequest parse_request(std::string_view input) {
    optio::server::HttpRequest request;
    request.remote_address = "127.0.0.1";
    std::string_view rest = input;
    const std::string_view first = next_line(rest);
    const auto space = first.find(' ');
    request.method = std::string(first.substr(0, space));
    for (char& c : request.method) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string_view target =
        space == std::string_view::npos ? std::string_view("/") : first.substr(space + 1);
    const auto question = target.find('?');
    request.path = percent_decode(target.substr(0, question), false);
    if (question != std::string_view::npos) {
        std::string_view query = target.substr(question + 1);
        while (!query.empty()) {
            const auto amp = query.find('&');
            const std::string_view pair = query.substr(0, amp);
            const auto eq = pair.find('=');
            request.query[percent_decode(pair.substr(0, eq), true)] =
                eq == std::string_view::npos ? std::string() : percent_decode(pair.substr(eq + 1), true);
            query = amp == std::string_view::npos ? std::string_view() : query.substr(amp + 1);
        }
    }
    while (!rest.empty()) {
        const std::string_view line = next_line(rest);
        if (line.empty()) break;
        const auto colon = line.find(':');
        if (colon == std::string_view::npos) continue;
        std::string name(line.substr(0, colon));
        for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        std::string_view value = line.substr(colon + 1);
        while (!value.empty() && value.front() == ' ') value.remove_prefix(1);
        request.headers[name] = std::string(value);
    }
    request.body = std::string(rest);
    return request;
}

std::string describe(const char* what, const optio::server::HttpRequest& request,
                     const optio::server::HttpResponse& response) {
    return std::string(what) + "\n  request: " + request.method + " " + request.path + "\n  response " +
           std::to_string(response.status) + " " + response.content_type + "\n" +
           response.body.substr(0, 2000);
}

bool has_line_break(const std::string& text) {
    return text.find_first_of("\r\n") != std::string::npos;
}

}  // namespace

namespace optio::server::fuzzing {

// One input through the handler; "" when every property holds, else what broke.
// Also called by tests/server/test_fuzz_regressions.cpp on the seeds and the
// saved crash inputs, so they replay in CTest without clang.
std::string check_request(std::string_view input) {
    Sandbox& box = sandbox();
    const auto request = parse_request(input);
    const HttpResponse response = box.api->handle(request);

    if (response.status < 100 || response.status > 599)
        return describe("status out of range", request, response);
    for (const auto& [name, value] : response.headers) {
        if (name.empty() || has_line_break(name) || has_line_break(value))
            return describe("bad header", request, response);
    }
    if (has_line_break(response.content_type)) return describe("bad content type", request, response);
    // An error message may echo the request: only a canary the request did not carry counts.
    if (response.body.find(CANARY) != std::string::npos && input.find(CANARY) == std::string_view::npos)
        return describe("file outside the project served", request, response);
    if (!response.event_stream && response.content_type.rfind("application/json", 0) == 0) {
        const auto body = nlohmann::json::parse(response.body, nullptr, false);
        if (body.is_discarded()) return describe("JSON body does not parse", request, response);
        if (response.status >= 400) {
            const auto error = body.find("error");
            if (error == body.end() || !error->is_object() || !error->contains("code") ||
                !(*error)["code"].is_string() || !error->contains("message") ||
                !(*error)["message"].is_string())
                return describe("error without {code, message}", request, response);
        }
    }
    if (response.status >= 500) return describe("server error", request, response);
    // Writes succeeded: start the next input from the examples again.
    if (request.method != "GET" && request.method != "HEAD" && response.status < 300) box.reset();
    return {};
}

}  // namespace optio::server::fuzzing

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string broken =
        optio::server::fuzzing::check_request(std::string_view(reinterpret_cast<const char*>(data), size));
    if (!broken.empty()) {
        std::fprintf(stderr, "server_handler: %s\n", broken.c_str());
        std::abort();
    }
    return 0;
}
