// The reachieve recovery style of a checkpoint, on the videocall whose patient
// leaves during the call (examples/scenarios/videocall-person-left.yaml): the
// robot forgets that the patient was called, goes back to their hall and calls
// them again. The keep style (the default) on the same scenario is
// UseCases.CheckpointExampleResumesFromItsCheckpoint in test_usecases.cpp.
#include <algorithm>

#include <gtest/gtest.h>

#include "executor/mission_loader.h"
#include "sim_run.h"

using namespace optio;
using namespace optio::executor;

namespace {

const std::string EXAMPLES = std::string(OPTIO_SOURCE_DIR) + "/examples/";

executor::testing::SimRun person_leaves(const std::string& use_case) {
    auto loaded = load_mission(EXAMPLES + "usecases/" + use_case + ".yaml");
    if (!loaded.ok()) throw std::runtime_error(format_diagnostics(loaded.diagnostics()));
    return executor::testing::run_on_sim(loaded->mission, EXAMPLES + "scenarios/videocall-person-left.yaml");
}

// The actions done from the checkpoint recovery on.
std::vector<std::string> after_recovery(const executor::testing::SimRun& run) {
    std::vector<std::string> out;
    bool recovered = false;
    for (const auto& event : run.events) {
        if (event.kind == EventKind::checkpoint_recovery) recovered = true;
        if (recovered && event.kind == EventKind::action_done) out.push_back(event.action);
    }
    return out;
}

TEST(CheckpointRecovery, ReachieveRedoesTheCheckpointsOwnStep) {
    const auto run = person_leaves("videocall-checkpoint-reachieve");
    ASSERT_EQ(run.result.status, RunStatus::goals_reached) << run.result.reason;
    EXPECT_EQ(after_recovery(run), (std::vector<std::string>{
                                       "(recover_in_call_room_after_person_left patient01)",
                                       "(move hall_call hall_announce)",
                                       "(call_patient hall_announce patient01)",
                                       "(move hall_announce hall_call)",
                                       "(detect_patient patient01 hall_call)",
                                       "(identify_patient patient01)",
                                       "(start_videocall patient01)",
                                       "(finish_videocall patient01)",
                                       "(say_bye patient01)",
                                       "(move hall_call charging_base)",
                                   }));
    const auto calls = std::count_if(run.commands.begin(), run.commands.end(), [](const std::string& c) {
        return c.rfind("print(\"CALL_PATIENT", 0) == 0;
    });
    EXPECT_EQ(calls, 2);
}

}  // namespace
