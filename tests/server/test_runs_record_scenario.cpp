// POST /api/runs/{id}/scenario: what was injected during a simulation,
// written as PROJECT/scenarios/<name>.yaml; `optio run --scenario` on it
// (recording into the project's history by default) ends the same way.
#include "executor/run_history.h"
#include "robot/sim/scenario.h"
#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsRecordScenario : public RunsTest {};

TEST_F(RunsRecordScenario, ARecordedScenarioReplaysWithTheSameOutcomeOnTheCommandLine) {
    // The paper's field trial by hand: call_cancelled while the robot identifies the patient.
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Follower follower(*api_, id);
    std::string seen;
    bool identifying = false;
    for (int steps = 0; steps < 80 && !identifying; ++steps) {
        const auto& events = follower.until([&](const std::vector<SseEvent>& e) {
            const auto running = running_command(e);
            return (running && running->value("command_id", "") != seen) ||
                   (!e.empty() && e.back().type == "end");
        });
        const auto running = running_command(events);
        ASSERT_TRUE(running.has_value());
        identifying = running->value("command", "").rfind("identify_person", 0) == 0;
        seen = running->value("command_id", "");
        if (!identifying) {
            ASSERT_EQ(control(id, {{"action", "step"}}).status, 200);
        }
    }
    ASSERT_TRUE(identifying);
    ASSERT_EQ(call("POST", "/api/runs/" + std::to_string(id) + "/inject",
                   {{"variable", "call_cancelled"}, {"value", true}})
                  .status,
              200);
    ASSERT_EQ(control(id, {{"action", "resume"}}).status, 200);
    follower.to_end();
    const auto studio_run = call("GET", "/api/runs/" + std::to_string(id)).body["run"];

    const auto recorded =
        call("POST", "/api/runs/" + std::to_string(id) + "/scenario", {{"name", "cancel-recorded"}});
    ASSERT_EQ(recorded.status, 201) << recorded.body.dump();
    EXPECT_EQ(recorded.body["file"], "scenarios/cancel-recorded.yaml");
    const auto file = root_ / "scenarios" / "cancel-recorded.yaml";
    ASSERT_TRUE(std::filesystem::exists(file));
    const auto scenario = robot::sim::read_scenario_file(file.string());
    ASSERT_TRUE(scenario.ok()) << format_diagnostics(scenario.diagnostics());
    ASSERT_EQ(scenario->events.size(), 1U);
    EXPECT_EQ(scenario->events[0].when.kind, robot::sim::TriggerKind::during_command);
    EXPECT_EQ(scenario->events[0].when.command.name, "identify_person");
    EXPECT_EQ(scenario->events[0].set,
              (std::vector<std::pair<std::string, std::string>>{{"call_cancelled", "true"}}));
    EXPECT_EQ(
        call("POST", "/api/runs/" + std::to_string(id) + "/scenario", {{"name", "cancel-recorded"}}).status,
        409);
    EXPECT_EQ(call("POST", "/api/runs/" + std::to_string(id) + "/scenario", {{"name", "../x"}})
                  .body["error"]["code"],
              "studio.bad-name");

    // The CLI, on the project's use case: it records into PROJECT/.optio/runs.sqlite by default.
    const auto out = (root_ / "cli.txt").string();
    const int code = wait_exit(spawn_optio({"run", (root_ / "usecases" / "videocall.yaml").string(),
                                            "--scenario", file.string(), "--virtual-time", "-q"},
                                           out));
    EXPECT_TRUE(code == 0 || code == 30) << read_text(out);  // goals or fallback reached
    const auto list = call("GET", "/api/runs").body["runs"];
    ASSERT_GE(list.size(), 2U);
    const auto& cli_run = list[0];
    EXPECT_EQ(cli_run["origin"], "cli");
    EXPECT_EQ(cli_run["status"], studio_run["status"]);
    EXPECT_EQ(cli_run["replans"], studio_run["replans"]);
    EXPECT_EQ(cli_run["actions"], studio_run["actions"]);
    EXPECT_EQ(cli_run["commands"], studio_run["commands"]);
}

}  // namespace
}  // namespace optio::server::testing
