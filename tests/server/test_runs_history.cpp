// The runs list and a run's record from the project's history: a run whose
// process died shows `interrupted` with its events up to then; the trace
// export is the run's JSON lines.
#include <sys/wait.h>
#include <unistd.h>

#include "executor/run_history.h"
#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsHistory : public RunsTest {};

TEST_F(RunsHistory, ARunWhoseProcessDiedIsInterruptedAndCompleteUpToTheKill) {
    const pid_t child = ::fork();
    if (child == 0) ::_exit(0);
    ASSERT_EQ(::waitpid(child, nullptr, 0), child);  // that pid is gone now
    auto opened = executor::RunHistory::open((root_ / ".optio" / "runs.sqlite").string());
    ASSERT_TRUE(opened.ok());
    executor::RunRecord record;
    record.use_case = "videocall";
    record.problem = "p";
    record.robot = "simulator";
    record.pid = child;
    const auto id = opened.value()->begin(record);
    for (std::uint64_t seq = 1; seq <= 3; ++seq) {
        executor::RunEvent event;
        event.sequence = seq;
        event.kind = seq == 2 ? executor::EventKind::replan : executor::EventKind::command_sent;
        opened.value()->record(id, event);
    }
    const auto read = call("GET", "/api/runs/" + std::to_string(id));
    ASSERT_EQ(read.status, 200);
    EXPECT_EQ(read.body["run"]["status"], "interrupted");
    EXPECT_EQ(read.body["run"]["live"], false);
    EXPECT_EQ(read.body["run"]["replans"], 1);
    EXPECT_EQ(read.body["run"]["commands"], 2);
    EXPECT_EQ(read.body["events"].size(), 3U);
    // Its stream gives what there is, then ends.
    Follower follower(*api_, id);
    const auto& events = follower.to_end();
    EXPECT_EQ(run_events(events).size(), 3U);
    EXPECT_EQ(events.back().data["status"], "interrupted");
}

TEST_F(RunsHistory, TheTraceExportIsTheRunsJsonLines) {
    const auto id =
        start_run({{"usecase", "videocall"}, {"scenario", "videocall-call-cancelled"}, {"speed", 0}});
    Follower(*api_, id).to_end();
    const auto response = api_->handle(request("GET", "/api/runs/" + std::to_string(id) + "/trace.jsonl"));
    ASSERT_EQ(response.status, 200);
    EXPECT_EQ(response.content_type.rfind("application/x-ndjson", 0), 0U);
    bool attachment = false;
    for (const auto& [key, value] : response.headers) {
        attachment = attachment || (key == "Content-Disposition" &&
                                    value.find("run-" + std::to_string(id)) != std::string::npos);
    }
    EXPECT_TRUE(attachment);
    const auto events = call("GET", "/api/runs/" + std::to_string(id)).body["events"];
    std::vector<json> lines;
    std::size_t start = 0;
    while (start < response.body.size()) {
        const auto end = response.body.find('\n', start);
        ASSERT_NE(end, std::string::npos);
        lines.push_back(json::parse(response.body.substr(start, end - start)));
        start = end + 1;
    }
    ASSERT_EQ(lines.size(), events.size());
    for (std::size_t i = 0; i < lines.size(); ++i) EXPECT_EQ(lines[i], events[i]);
    EXPECT_EQ(lines.back()["event"], "run_finished");
}

TEST_F(RunsHistory, TheListCountsAlertsAndIsNewestFirst) {
    auto opened = executor::RunHistory::open((root_ / ".optio" / "runs.sqlite").string());
    ASSERT_TRUE(opened.ok());
    executor::RunRecord record;
    record.use_case = "a";
    const auto older = opened.value()->begin(record);
    const auto newer = opened.value()->begin(record);
    executor::RunEvent alert;
    alert.sequence = 1;
    alert.kind = executor::EventKind::alert;
    opened.value()->record(newer, alert);
    executor::RunResult result;
    result.status = executor::RunStatus::goals_reached;
    opened.value()->finish(newer, result);
    opened.value()->finish(older, result);
    const auto list = call("GET", "/api/runs?limit=2").body["runs"];
    ASSERT_EQ(list.size(), 2U);
    EXPECT_EQ(list[0]["id"], newer);
    EXPECT_EQ(list[0]["alerts"], 1);
    EXPECT_EQ(list[0]["status"], "goals-reached");
    EXPECT_TRUE(list[0]["duration_s"].is_number());
    EXPECT_EQ(list[1]["id"], older);
    EXPECT_EQ(call("GET", "/api/runs?limit=0").body["error"]["code"], "studio.bad-limit");
}

}  // namespace
}  // namespace optio::server::testing
