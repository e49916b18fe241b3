// A project holding the paper's videocall use case, the clarc robot and the
// example scenarios, with the studio's handler (no socket) over it, and a
// reader of a run's event stream that waits on events (no sleeps).
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "optio_process.h"
#include "server/http.h"
#include "server/studio_api.h"
#include "studio_fixture.h"

namespace optio::server::testing {

inline const std::string EXAMPLES = std::string(OPTIO_SOURCE_DIR) + "/examples";
using optio::testing::spawn_optio;
using optio::testing::wait_exit;

// PROJECT/usecases/videocall.yaml, robots/clarc/, scenarios/*.yaml from examples/.
inline std::filesystem::path make_runs_project(const std::string& prefix) {
    namespace fs = std::filesystem;
    const auto root = make_temp_dir(prefix);
    fs::create_directories(root / "usecases");
    fs::create_directories(root / "robots");
    fs::copy_file(EXAMPLES + "/usecases/videocall.yaml", root / "usecases" / "videocall.yaml");
    fs::copy(EXAMPLES + "/robots/clarc", root / "robots" / "clarc", fs::copy_options::recursive);
    fs::copy(EXAMPLES + "/scenarios", root / "scenarios", fs::copy_options::recursive);
    return root;
}

struct Answer {
    int status = 0;
    nlohmann::json body;
};

// What a stream sent so far, cut into server-sent events.
struct SseEvent {
    std::string id;
    std::string type;
    nlohmann::json data;
};

inline std::vector<SseEvent> parse_sse(const std::string& text) {
    std::vector<SseEvent> events;
    std::size_t start = 0;
    while (true) {
        const auto end = text.find("\n\n", start);
        if (end == std::string::npos) break;
        SseEvent event;
        std::size_t line_start = start;
        while (line_start < end) {
            auto line_end = text.find('\n', line_start);
            if (line_end == std::string::npos || line_end > end) line_end = end;
            const std::string line = text.substr(line_start, line_end - line_start);
            if (line.rfind("id: ", 0) == 0) event.id = line.substr(4);
            if (line.rfind("event: ", 0) == 0) event.type = line.substr(7);
            if (line.rfind("data: ", 0) == 0)
                event.data = nlohmann::json::parse(line.substr(6), nullptr, false);
            line_start = line_end + 1;
        }
        if (!event.type.empty()) events.push_back(std::move(event));
        start = end + 2;
    }
    return events;
}

class RunsTest : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = make_runs_project("optio-runs");
        ApiOptions options;
        options.project_dir = root_;
        options.web_dir = root_ / "no-web";
        api_ = std::make_unique<StudioApi>(options);
    }
    void TearDown() override {
        api_.reset();
        std::filesystem::remove_all(root_);
    }

    static HttpRequest request(std::string method, std::string path, const nlohmann::json& body = nullptr) {
        HttpRequest r;
        r.method = std::move(method);
        // "?a=1&b=2" goes into `query`, as the adapter decodes it.
        if (const auto mark = path.find('?'); mark != std::string::npos) {
            std::string rest = path.substr(mark + 1);
            path.resize(mark);
            while (!rest.empty()) {
                const auto amp = rest.find('&');
                const std::string pair = rest.substr(0, amp);
                const auto equals = pair.find('=');
                r.query[pair.substr(0, equals)] = equals == std::string::npos ? "" : pair.substr(equals + 1);
                rest = amp == std::string::npos ? "" : rest.substr(amp + 1);
            }
        }
        r.path = std::move(path);
        r.headers["host"] = "127.0.0.1:8080";
        r.remote_address = "127.0.0.1";
        if (!body.is_null()) {
            r.body = body.dump();
            r.headers["content-type"] = "application/json";
            r.headers["content-length"] = std::to_string(r.body.size());
        }
        return r;
    }
    Answer call(const std::string& method, const std::string& path, const nlohmann::json& body = nullptr) {
        const auto response = api_->handle(request(method, path, body));
        return {response.status, nlohmann::json::parse(response.body, nullptr, false)};
    }
    std::int64_t start_run(nlohmann::json body) {
        const auto answer = call("POST", "/api/runs", body);
        EXPECT_EQ(answer.status, 201) << answer.body.dump();
        return answer.body.value("id", std::int64_t{0});
    }
    // The robots of GET /api/robots/status, by value (safe to loop over).
    nlohmann::json robots_status() { return call("GET", "/api/robots/status").body["robots"]; }
    Answer control(std::int64_t id, const nlohmann::json& body) {
        return call("POST", "/api/runs/" + std::to_string(id) + "/control", body);
    }

    // Follows /api/runs/{id}/events as the adapter does, until `done(events)`
    // holds or the stream ends; a generous limit only guards a hang.
    class Follower {
    public:
        Follower(StudioApi& api, std::int64_t id, const std::string& last_event_id = "") {
            auto r = request("GET", "/api/runs/" + std::to_string(id) + "/events");
            if (!last_event_id.empty()) r.headers["last-event-id"] = last_event_id;
            response_ = api.handle(r);
        }
        [[nodiscard]] int status() const { return response_.status; }
        template <class Done>
        const std::vector<SseEvent>& until(Done done, std::chrono::seconds limit = std::chrono::seconds(60)) {
            const auto deadline = std::chrono::steady_clock::now() + limit;
            while (!ended_ && !done(events_) && std::chrono::steady_clock::now() < deadline) {
                const auto chunk = response_.chunks->next(std::chrono::milliseconds(250));
                if (!chunk) {
                    ended_ = true;
                    break;
                }
                text_ += *chunk;
                events_ = parse_sse(text_);
            }
            return events_;
        }
        const std::vector<SseEvent>& to_end() {
            return until([](const std::vector<SseEvent>& e) { return !e.empty() && e.back().type == "end"; });
        }
        [[nodiscard]] const std::string& text() const { return text_; }

    private:
        HttpResponse response_;
        std::string text_;
        std::vector<SseEvent> events_;
        bool ended_ = false;
    };

    static std::vector<nlohmann::json> run_events(const std::vector<SseEvent>& events,
                                                  const std::string& kind = "") {
        std::vector<nlohmann::json> out;
        for (const auto& event : events) {
            if (event.type == "run" && (kind.empty() || event.data.value("event", "") == kind))
                out.push_back(event.data);
        }
        return out;
    }
    // The last command the robot accepted (so it runs there: command_sent may
    // come just before the robot has it) that has no result yet (done,
    // failed, timed out, cancelled).
    static std::optional<nlohmann::json> running_command(const std::vector<SseEvent>& events) {
        std::optional<nlohmann::json> running;
        std::map<std::string, nlohmann::json> sent;  // command id -> its command_sent
        for (const auto& event : events) {
            if (event.type != "run") continue;
            const std::string kind = event.data.value("event", "");
            if (kind == "command_sent") sent[event.data.value("command_id", "")] = event.data;
            if (kind == "command_accepted" && sent.count(event.data.value("command_id", "")) != 0)
                running = sent[event.data.value("command_id", "")];
            if (running &&
                (kind == "command_done" || kind == "command_failed" || kind == "command_timeout" ||
                 kind == "command_cancelled") &&
                event.data.value("command_id", "") == running->value("command_id", "")) {
                running.reset();
            }
        }
        return running;
    }
    static bool has_run_event(const std::vector<SseEvent>& events, const std::string& kind) {
        return !run_events(events, kind).empty();
    }

    std::filesystem::path root_;
    std::unique_ptr<StudioApi> api_;
};

}  // namespace optio::server::testing
