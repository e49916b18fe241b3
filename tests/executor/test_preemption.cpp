// Preemption: the video call is cancelled while the robot drives 180 s to the
// call room. The executor cancels the move at once (the rest of the plan no
// longer holds), waits for the robot's confirmation, and replans from what it
// observes: cancel the call and go back to the base.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "executor/mission_loader.h"
#include "sim_run.h"

using namespace optio;
using namespace optio::executor;

namespace {

const std::string EXAMPLES = std::string(OPTIO_SOURCE_DIR) + "/examples/";

const RunEvent* first(const executor::testing::SimRun& run, EventKind kind) {
    for (const auto& event : run.events) {
        if (event.kind == kind) return &event;
    }
    return nullptr;
}

TEST(Preemption, ACallCancelledDuringALongMoveCancelsTheMove) {
    const auto scenario =
        std::filesystem::temp_directory_path() / ("optio-preempt-" + std::to_string(::getpid()));
    std::ofstream(scenario)
        << "durations:\n  default: 200ms\n  move: 180s\nevents:\n"
           "  - when: {during: move(hall_call), delay: 5s}\n    set: {call_cancelled: true}\n";
    auto loaded = load_mission(EXAMPLES + "usecases/videocall.yaml");
    ASSERT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics());
    const auto run = executor::testing::run_on_sim(loaded->mission, scenario.string());
    std::filesystem::remove(scenario);
    ASSERT_EQ(run.result.status, RunStatus::goals_reached) << run.result.reason;

    const RunEvent* move = nullptr;
    for (const auto& event : run.events) {
        if (event.kind == EventKind::command_sent && event.command == "move(\"hall_call\")") move = &event;
    }
    ASSERT_NE(move, nullptr);
    const RunEvent* cancelled = first(run, EventKind::command_cancelled);
    ASSERT_NE(cancelled, nullptr);
    EXPECT_EQ(cancelled->command_id, move->command_id);
    EXPECT_EQ(cancelled->at_ms - move->at_ms, 5000);  // at the event, not after 180 s
    EXPECT_NE(cancelled->reason.find("call_cancelled patient01"), std::string::npos) << cancelled->reason;
    const RunEvent* divergence = first(run, EventKind::divergence);
    ASSERT_NE(divergence, nullptr);
    EXPECT_EQ(divergence->added, std::vector<std::string>{"(call_cancelled patient01)"});
    const RunEvent* replan = first(run, EventKind::replan);
    ASSERT_NE(replan, nullptr);
    EXPECT_EQ(replan->plan.front(), "(cancel_call patient01)");
    EXPECT_LT(replan->at_ms - move->at_ms, 6000);
    // The move was never done: the robot confirmed it stopped, and its effects were not believed.
    EXPECT_EQ(std::find(run.actions_done.begin(), run.actions_done.end(), "(move hall_announce hall_call)"),
              run.actions_done.end());
}

}  // namespace
