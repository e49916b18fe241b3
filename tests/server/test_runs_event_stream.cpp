// GET /api/runs/{id}/events over a real socket: `id:` per event, resume with
// Last-Event-ID, two tabs both see every event, a run of another process
// followed from the history as it is written, and the stream limits.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "executor/run_history.h"
#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsEventStream : public StudioServerTest {
protected:
    void SetUp() override {
        root_ = make_runs_project("optio-runs-sse");
        project_ = root_;
        web_ = root_ / "no-web";
        start_server();
    }
    ServerOptions options() override {
        auto o = StudioServerTest::options();
        o.max_streams_per_client = 3;
        return o;
    }

    // One tab's EventSource: reads the stream on a thread of its own.
    class Tab {
    public:
        Tab(int port, std::int64_t run, const std::string& last_event_id = "") {
            thread_ = std::thread([this, port, run, last_event_id] {
                httplib::Client c("127.0.0.1", port);
                c.set_read_timeout(60, 0);
                httplib::Headers headers;
                if (!last_event_id.empty()) headers.emplace("Last-Event-ID", last_event_id);
                auto result = c.Get("/api/runs/" + std::to_string(run) + "/events", headers,
                                    [&](const char* data, std::size_t length) {
                                        std::lock_guard lock(mutex_);
                                        text_.append(data, length);
                                        changed_.notify_all();
                                        return !closing_.load();
                                    });
                std::lock_guard lock(mutex_);
                status_ = result ? result->status : -1;
                closed_ = true;
                changed_.notify_all();
            });
        }
        ~Tab() {
            closing_ = true;
            if (thread_.joinable()) thread_.join();
        }
        // Waits until `needle` arrived (or the stream closed); the text so far.
        std::string wait_for(const std::string& needle) {
            std::unique_lock lock(mutex_);
            changed_.wait_for(lock, std::chrono::seconds(60),
                              [&] { return closed_ || text_.find(needle) != std::string::npos; });
            return text_;
        }
        std::string wait_closed() {
            std::unique_lock lock(mutex_);
            changed_.wait_for(lock, std::chrono::seconds(60), [&] { return closed_; });
            return text_;
        }
        int status() {
            std::lock_guard lock(mutex_);
            return status_;
        }

    private:
        std::mutex mutex_;
        std::condition_variable changed_;
        std::string text_;
        bool closed_ = false;
        int status_ = 0;
        std::atomic<bool> closing_{false};
        std::thread thread_;
    };

    std::int64_t start(const json& body) {
        auto answer = post_json("/api/runs", body);
        EXPECT_TRUE(answer);
        EXPECT_EQ(answer->status, 201) << answer->body;
        return body_of(answer)["id"];
    }
    static std::vector<std::string> ids_of(const std::string& text) {
        std::vector<std::string> ids;
        for (const auto& event : parse_sse(text)) {
            if (event.type == "run") ids.push_back(event.id);
        }
        return ids;
    }
};

TEST_F(RunsEventStream, TwoTabsBothSeeEveryEventWithItsId) {
    const auto id = start({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Tab first(port_, id);
    Tab second(port_, id);
    first.wait_for("event: hello");
    second.wait_for("event: hello");
    ASSERT_EQ(post_json("/api/runs/" + std::to_string(id) + "/control", {{"action", "resume"}})->status, 200);
    const auto one = first.wait_closed();
    const auto two = second.wait_closed();
    EXPECT_NE(one.find("event: end"), std::string::npos);
    const auto events = body_of(client().Get("/api/runs/" + std::to_string(id)))["events"];
    std::vector<std::string> expected;
    for (const auto& event : events) expected.push_back(std::to_string(event["seq"].get<int>()));
    ASSERT_FALSE(expected.empty());
    EXPECT_EQ(ids_of(one), expected);
    EXPECT_EQ(ids_of(two), expected);
}

TEST_F(RunsEventStream, ALastEventIdResumesAfterThatEvent) {
    const auto id = start({{"usecase", "videocall"}, {"speed", 0}});
    Tab whole(port_, id);
    const auto all = ids_of(whole.wait_closed());
    ASSERT_GT(all.size(), 6U);
    Tab resumed(port_, id, "5");
    const auto text = resumed.wait_closed();
    const auto ids = ids_of(text);
    EXPECT_EQ(ids, std::vector<std::string>(all.begin() + 5, all.end()));
    EXPECT_NE(text.find("event: end"), std::string::npos);
    // ?from= is the same for clients that cannot set headers.
    auto from = client().Get("/api/runs/" + std::to_string(id) + "/events?from=" + all[all.size() - 2]);
    ASSERT_TRUE(from);
    EXPECT_EQ(ids_of(from->body), std::vector<std::string>{all.back()});
    EXPECT_EQ(client().Get("/api/runs/" + std::to_string(id) + "/events?from=x")->status, 400);
}

TEST_F(RunsEventStream, ARunOfAnotherProcessIsFollowedAsItsHistoryGrows) {
    // Another process's connection to the project's history, as `optio run` holds.
    auto opened = executor::RunHistory::open((project_ / ".optio" / "runs.sqlite").string());
    ASSERT_TRUE(opened.ok());
    auto& history = *opened.value();
    executor::RunRecord record;
    record.use_case = "videocall";
    record.problem = "p";
    record.robot = "mqtt://127.0.0.1:1883/clarc";
    const auto id = history.begin(record);
    Tab tab(port_, id);
    tab.wait_for("event: hello");
    for (std::uint64_t seq = 1; seq <= 3; ++seq) {
        executor::RunEvent event;
        event.sequence = seq;
        event.kind = executor::EventKind::command_sent;
        event.message = "event " + std::to_string(seq);
        history.record(id, event);
        EXPECT_NE(tab.wait_for("id: " + std::to_string(seq) + "\n")
                      .find("\"message\":\"event " + std::to_string(seq)),
                  std::string::npos);
    }
    const auto listed = body_of(client().Get("/api/runs"))["runs"][0];
    EXPECT_EQ(listed["id"], id);
    EXPECT_EQ(listed["live"], true);
    EXPECT_EQ(listed["origin"], "cli");
    EXPECT_EQ(listed["controllable"], false);

    // Stop from the studio: a request in the history, which that process reads.
    const auto stop = post_json("/api/runs/" + std::to_string(id) + "/control", {{"action", "stop"}});
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);
    EXPECT_EQ(history.stop_requested(id).value_or(""), "stopped from the studio");
    EXPECT_EQ(post_json("/api/runs/" + std::to_string(id) + "/control", {{"action", "pause"}})->status, 409);

    executor::RunEvent last;
    last.sequence = 4;
    last.kind = executor::EventKind::run_finished;
    history.record(id, last);
    executor::RunResult result;
    result.status = executor::RunStatus::stopped;
    history.finish(id, result);
    const auto text = tab.wait_closed();
    EXPECT_EQ(ids_of(text), (std::vector<std::string>{"1", "2", "3", "4"}));
    EXPECT_NE(text.find("event: end\ndata: {\"run\":" + std::to_string(id) + ",\"status\":\"stopped\"}"),
              std::string::npos);
}

TEST_F(RunsEventStream, RunStreamsCountAgainstTheStreamLimits) {
    const auto id = start({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Tab a(port_, id), b(port_, id), c(port_, id);
    a.wait_for("event: hello");
    b.wait_for("event: hello");
    c.wait_for("event: hello");
    auto refused = client().Get("/api/runs/" + std::to_string(id) + "/events");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 429);
    EXPECT_EQ(body_of(refused)["error"]["code"], "studio.too-many-streams");
    EXPECT_EQ(post_json("/api/runs/" + std::to_string(id) + "/control", {{"action", "stop"}})->status, 200);
    a.wait_closed();
    b.wait_closed();
    c.wait_closed();
}

}  // namespace
}  // namespace optio::server::testing
