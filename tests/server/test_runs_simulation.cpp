// POST /api/runs: a simulation of the saved use case against the simulated
// robot, on the virtual clock, recorded in the project's history; pause,
// step one command, resume, speed and stop.
#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsSimulation : public RunsTest {};

TEST_F(RunsSimulation, ASimulationRunsToItsEndAndIsRecordedInTheProjectHistory) {
    const auto id =
        start_run({{"usecase", "videocall"}, {"scenario", "videocall-call-cancelled"}, {"speed", 0}});
    Follower follower(*api_, id);
    ASSERT_EQ(follower.status(), 200);
    const auto& events = follower.to_end();
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.front().type, "hello");
    EXPECT_EQ(events.back().type, "end");
    const auto trace = run_events(events);
    ASSERT_GE(trace.size(), 3U);
    EXPECT_EQ(trace.front()["event"], "run_started");
    EXPECT_EQ(trace.back()["event"], "run_finished");
    for (std::size_t i = 1; i < trace.size(); ++i) EXPECT_LT(trace[i - 1]["seq"], trace[i]["seq"]);

    const auto read = call("GET", "/api/runs/" + std::to_string(id));
    ASSERT_EQ(read.status, 200);
    const auto& run = read.body["run"];
    EXPECT_EQ(run["usecase"], "videocall");
    EXPECT_EQ(run["origin"], "studio");
    EXPECT_EQ(run["live"], false);
    EXPECT_EQ(run["controllable"], false);
    EXPECT_EQ(run["status"], events.back().data["status"]);
    EXPECT_NE(run["status"], "running");
    EXPECT_GE(run["replans"].get<int>(), 1);  // the cancelled call changes the plan
    EXPECT_EQ(run["sim"]["scenario"], "videocall-call-cancelled");
    ASSERT_EQ(read.body["events"].size(), trace.size());
    for (std::size_t i = 0; i < trace.size(); ++i) EXPECT_EQ(read.body["events"][i], trace[i]);
    EXPECT_TRUE(std::filesystem::exists(root_ / ".optio" / "runs.sqlite"));

    const auto list = call("GET", "/api/runs");
    ASSERT_EQ(list.status, 200);
    ASSERT_FALSE(list.body["runs"].empty());
    const auto& first = list.body["runs"][0];
    EXPECT_EQ(first["id"], id);
    for (const char* key : {"usecase", "problem", "robot", "started", "duration_s", "status", "replans",
                            "alerts", "live", "origin"}) {
        EXPECT_TRUE(first.contains(key)) << key;
    }
}

TEST_F(RunsSimulation, StepRunsOneCommandThenPausesAgain) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Follower follower(*api_, id);
    // Paused from the start: the first command is sent and cannot finish.
    follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_sent"); });
    auto run = call("GET", "/api/runs/" + std::to_string(id)).body["run"];
    EXPECT_EQ(run["sim"]["paused"], true);
    EXPECT_EQ(run["controllable"], true);

    ASSERT_EQ(control(id, {{"action", "step"}}).status, 200);
    const auto& events = follower.until([](const std::vector<SseEvent>& e) {
        bool done_seen = false;
        for (const auto& event : e) {
            if (event.type == "run" && event.data["event"] == "command_done") done_seen = true;
            if (done_seen && event.type == "control" && event.data["paused"] == true) return true;
        }
        return false;
    });
    EXPECT_EQ(run_events(events, "command_done").size(), 1U);
    // Held again: still one command done, whatever the time.
    const auto after = call("GET", "/api/runs/" + std::to_string(id)).body;
    EXPECT_EQ(after["run"]["sim"]["paused"], true);
    int done = 0;
    for (const auto& event : after["events"]) done += event["event"] == "command_done";
    EXPECT_EQ(done, 1);

    ASSERT_EQ(control(id, {{"action", "resume"}}).status, 200);
    const auto& all = follower.to_end();
    EXPECT_EQ(all.back().type, "end");
    EXPECT_GT(run_events(all, "command_done").size(), 1U);
}

TEST_F(RunsSimulation, StopEndsTheRunWithStopped) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Follower follower(*api_, id);
    follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_sent"); });
    const auto stopped = control(id, {{"action", "stop"}});
    EXPECT_EQ(stopped.status, 200) << stopped.body.dump();
    const auto& events = follower.to_end();
    EXPECT_EQ(events.back().data["status"], "stopped");
    EXPECT_EQ(call("GET", "/api/runs/" + std::to_string(id)).body["run"]["status"], "stopped");
    // A finished run takes no more controls.
    EXPECT_EQ(control(id, {{"action", "pause"}}).body["error"]["code"], "studio.run-finished");
}

TEST_F(RunsSimulation, SpeedIsAControl) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 1}, {"paused", true}});
    const auto changed = control(id, {{"action", "speed"}, {"speed", 10}});
    ASSERT_EQ(changed.status, 200);
    EXPECT_EQ(changed.body["run"]["sim"]["speed"], 10);
    EXPECT_EQ(control(id, {{"action", "speed"}, {"speed", -1}}).body["error"]["code"], "studio.bad-speed");
    EXPECT_EQ(control(id, {{"action", "speed"}}).body["error"]["code"], "studio.bad-speed");
    EXPECT_EQ(control(id, {{"action", "jump"}}).body["error"]["code"], "studio.bad-action");
    EXPECT_EQ(control(id, {{"action", "stop"}}).status, 200);
}

TEST_F(RunsSimulation, BadStartsAreRefusedWithACode) {
    EXPECT_EQ(call("POST", "/api/runs", {{"usecase", "nope"}}).body["error"]["code"], "studio.not-found");
    EXPECT_EQ(
        call("POST", "/api/runs", {{"usecase", "videocall"}, {"scenario", "nope"}}).body["error"]["code"],
        "studio.not-found");
    EXPECT_EQ(call("POST", "/api/runs", {{"usecase", "videocall"}, {"speed", "fast"}}).body["error"]["code"],
              "studio.bad-speed");
    EXPECT_EQ(call("POST", "/api/runs", {{"usecase", "../x"}}).body["error"]["code"], "studio.bad-name");
    EXPECT_EQ(call("POST", "/api/runs", json::object()).body["error"]["code"], "studio.missing-field");
    const auto bad_problem = call("POST", "/api/runs", {{"usecase", "videocall"}, {"problem", "nope"}});
    EXPECT_EQ(bad_problem.status, 422);
    EXPECT_FALSE(bad_problem.body["error"]["diagnostics"].empty());
    EXPECT_EQ(call("GET", "/api/runs/abc").body["error"]["code"], "studio.bad-id");
    EXPECT_EQ(call("GET", "/api/runs/999").status, 404);
}

TEST_F(RunsSimulation, ScenariosAreListedFromTheProject) {
    const auto list = call("GET", "/api/scenarios");
    ASSERT_EQ(list.status, 200);
    bool found = false;
    for (const auto& s : list.body["scenarios"]) found = found || s["id"] == "videocall-call-cancelled";
    EXPECT_TRUE(found);
    EXPECT_EQ(list.body["scenarios"][0]["file"].get<std::string>().rfind("scenarios/", 0), 0U);
}

}  // namespace
}  // namespace optio::server::testing
