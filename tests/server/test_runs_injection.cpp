// POST /api/runs/{id}/inject: values checked against the robot's
// Variables.csv, set in the simulated world while a command runs (the
// divergence and the replan follow), and the running command made to fail
// or hang.
#include "runs_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RunsInjection : public RunsTest {
protected:
    Answer inject(std::int64_t id, const json& body) {
        return call("POST", "/api/runs/" + std::to_string(id) + "/inject", body);
    }
    // Steps a paused run command by command until the running one starts with `name`.
    bool step_until_running(std::int64_t id, Follower& follower, const std::string& name) {
        std::string seen;
        for (int steps = 0; steps < 80; ++steps) {
            const auto& events = follower.until([&](const std::vector<SseEvent>& e) {
                const auto running = running_command(e);
                return (running && running->value("command_id", "") != seen) ||
                       (!e.empty() && e.back().type == "end");
            });
            const auto running = running_command(events);
            if (!running) return false;
            if (running->value("command", "").rfind(name, 0) == 0) return true;
            seen = running->value("command_id", "");
            if (control(id, {{"action", "step"}}).status != 200) return false;
        }
        return false;
    }
};

TEST_F(RunsInjection, ValuesAreCheckedAgainstTheVariablesCatalogue) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    const auto unknown = inject(id, {{"variable", "teleported"}, {"value", true}});
    EXPECT_EQ(unknown.status, 400);
    EXPECT_EQ(unknown.body["error"]["code"], "studio.unknown-variable");
    EXPECT_FALSE(unknown.body["error"]["known"].empty());
    const auto not_bool = inject(id, {{"variable", "call_cancelled"}, {"value", "maybe"}});
    EXPECT_EQ(not_bool.body["error"]["code"], "studio.bad-value");
    EXPECT_EQ(not_bool.body["error"]["type"], "bool");
    const auto not_enum = inject(id, {{"variable", "robot_state"}, {"value", "flying"}});
    EXPECT_EQ(not_enum.body["error"]["code"], "studio.bad-value");
    EXPECT_EQ(not_enum.body["error"]["values"], json({"idle", "moving", "speaking", "calling", "charging"}));
    EXPECT_EQ(inject(id, {{"variable", "battery_level"}, {"value", 12.5}}).body["error"]["code"],
              "studio.bad-value");
    EXPECT_EQ(inject(id, {{"variable", "battery_level"}}).body["error"]["code"], "studio.missing-field");
    EXPECT_EQ(inject(id, json::object()).body["error"]["code"], "studio.bad-injection");
    EXPECT_EQ(inject(id, {{"command", "explode"}}).body["error"]["code"], "studio.bad-injection");

    const auto fine = inject(id, {{"variable", "battery_level"}, {"value", 42}});
    EXPECT_EQ(fine.status, 200) << fine.body.dump();
    EXPECT_EQ(fine.body["injected"]["value"], "42");
    EXPECT_EQ(inject(id, {{"variable", "robot_state"}, {"value", "charging"}}).status, 200);
    EXPECT_EQ(control(id, {{"action", "stop"}}).status, 200);
}

TEST_F(RunsInjection, CallCancelledDuringIdentificationMakesTheRunReplan) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Follower follower(*api_, id);
    ASSERT_TRUE(step_until_running(id, follower, "identify_person"));

    const auto injected = inject(id, {{"variable", "call_cancelled"}, {"value", true}});
    ASSERT_EQ(injected.status, 200) << injected.body.dump();
    EXPECT_EQ(injected.body["injected"]["command"].get<std::string>().rfind("identify_person(", 0), 0U);
    ASSERT_EQ(control(id, {{"action", "resume"}}).status, 200);
    const auto& events = follower.to_end();
    bool update_seen = false;
    for (const auto& e : run_events(events, "variable_update")) {
        update_seen =
            update_seen || (e.value("variable", "") == "call_cancelled" && e.value("value", "") == "true");
    }
    EXPECT_TRUE(update_seen);
    EXPECT_TRUE(has_run_event(events, "divergence") || has_run_event(events, "replan"));
    EXPECT_TRUE(has_run_event(events, "replan"));
    EXPECT_NE(events.back().data["status"], "failed");
}

TEST_F(RunsInjection, TheRunningCommandCanBeMadeToFail) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Follower follower(*api_, id);
    follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_sent"); });
    const auto failed = inject(id, {{"command", "fail"}, {"reason", "wheel blocked"}});
    ASSERT_EQ(failed.status, 200) << failed.body.dump();
    EXPECT_EQ(failed.body["injected"]["fault"], "fail");
    const auto& events =
        follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_failed"); });
    const auto failures = run_events(events, "command_failed");
    ASSERT_FALSE(failures.empty());
    EXPECT_NE(failures.front().dump().find("wheel blocked"), std::string::npos);
    EXPECT_EQ(control(id, {{"action", "stop"}}).status, 200);
}

TEST_F(RunsInjection, AHungCommandTimesOut) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}, {"paused", true}});
    Follower follower(*api_, id);
    follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_sent"); });
    const auto hung = inject(id, {{"command", "hang"}});
    ASSERT_EQ(hung.status, 200) << hung.body.dump();
    ASSERT_EQ(control(id, {{"action", "resume"}}).status, 200);
    // Virtual time at full speed: the executor's per-command timeout passes at once.
    const auto& events =
        follower.until([](const std::vector<SseEvent>& e) { return has_run_event(e, "command_timeout"); });
    EXPECT_TRUE(has_run_event(events, "command_timeout"));
    EXPECT_EQ(control(id, {{"action", "stop"}}).status, 200);
}

TEST_F(RunsInjection, OnlyALiveSimulationOfThisStudioTakesInjections) {
    const auto id = start_run({{"usecase", "videocall"}, {"speed", 0}});
    Follower(*api_, id).to_end();
    EXPECT_EQ(inject(id, {{"variable", "call_cancelled"}, {"value", true}}).body["error"]["code"],
              "studio.run-finished");
    EXPECT_EQ(inject(999, {{"variable", "call_cancelled"}, {"value", true}}).status, 404);
}

}  // namespace
}  // namespace optio::server::testing
