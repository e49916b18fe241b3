// The history survives a killed studio: a simulation running in an
// `optio studio` killed with SIGKILL is found by the next studio as
// `interrupted`, with every event recorded before the kill.
#include <thread>

#include <signal.h>

#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsKilledStudio : public RunsTest {};

// The port `optio studio --port 0` printed, once it did (0 if it did not in time).
int port_printed_in(const std::filesystem::path& out) {
    const std::string marker = "Optio Studio: http://127.0.0.1:";
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (std::chrono::steady_clock::now() < deadline) {
        const auto text = read_text(out);
        const auto at = text.find(marker);
        if (at != std::string::npos && text.find('\n', at) != std::string::npos) {
            return std::stoi(text.substr(at + marker.size()));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return 0;
}

TEST_F(RunsKilledStudio, ARunOfAKilledStudioIsInterruptedAndCompleteUpToTheKill) {
    const auto out = root_ / "studio.txt";
    const pid_t studio = spawn_optio(
        {"studio", root_.string(), "--port", "0", "--web-dir", (root_ / "no-web").string()}, out.string());
    const int port = port_printed_in(out);
    ASSERT_GT(port, 0) << read_text(out);
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(30, 0);
    // Real time: the run is still going when the studio dies.
    auto started =
        client.Post("/api/runs", json({{"usecase", "videocall"}, {"speed", 1}}).dump(), "application/json");
    ASSERT_TRUE(started);
    ASSERT_EQ(started->status, 201) << started->body;
    const std::int64_t id = json::parse(started->body)["id"];
    std::string text;
    client.Get("/api/runs/" + std::to_string(id) + "/events", [&](const char* data, std::size_t length) {
        text.append(data, length);
        return text.find("\"event\":\"command_sent\"") == std::string::npos;
    });
    ASSERT_NE(text.find("command_sent"), std::string::npos);
    ::kill(studio, SIGKILL);
    EXPECT_EQ(wait_exit(studio), 128 + SIGKILL);

    // The next studio on the project (this test's handler) finds it.
    const auto read = call("GET", "/api/runs/" + std::to_string(id));
    ASSERT_EQ(read.status, 200);
    EXPECT_EQ(read.body["run"]["status"], "interrupted");
    EXPECT_EQ(read.body["run"]["origin"], "studio");
    const auto& events = read.body["events"];
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events[0]["event"], "run_started");
    bool sent = false;
    for (const auto& event : events) sent = sent || event["event"] == "command_sent";
    EXPECT_TRUE(sent);
    EXPECT_NE(events.back()["event"], "run_finished");
    for (std::size_t i = 1; i < events.size(); ++i) EXPECT_LT(events[i - 1]["seq"], events[i]["seq"]);
}

}  // namespace
}  // namespace optio::server::testing
