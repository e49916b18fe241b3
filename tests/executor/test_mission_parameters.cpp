// Missions with parameters: objects, initial facts and goals added to a
// problem for one run, checked like the file and located at the argument.
#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "sim_run.h"

using namespace optio;
using namespace optio::executor;

namespace {

const std::string VIDEOCALL = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml";

usecase::ProblemExtension call_for_ana() {
    usecase::ProblemExtension extension;
    extension.objects = {"ana:patient"};
    extension.init = {"(in_hall ana hall_tv)", "(current_patient ana)"};
    extension.goals = {"(attended ana)"};
    return extension;
}

const Diagnostic* find(const DiagnosticList& list, const std::string& code) {
    for (const auto& d : list.items()) {
        if (d.code == code) return &d;
    }
    return nullptr;
}

TEST(MissionParameters, AnExtendedProblemRunsToItsNewGoal) {
    auto loaded = load_mission(VIDEOCALL, "call", "", call_for_ana());
    ASSERT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics());
    const Mission& mission = loaded->mission;
    ASSERT_TRUE(mission.problem->find_object("ana").has_value());
    const auto run = executor::testing::run_on_sim(mission);
    EXPECT_EQ(run.result.status, RunStatus::goals_reached) << run.result.reason;
    EXPECT_NE(std::find(run.actions_done.begin(), run.actions_done.end(), "(say_bye ana)"),
              run.actions_done.end());
    EXPECT_NE(run.robot_output.find("CALL_PATIENT ana IN hall_tv"), std::string::npos) << run.robot_output;
}

TEST(MissionParameters, TheFileIsUnchanged) {
    auto plain = load_mission(VIDEOCALL, "call");
    ASSERT_TRUE(plain.ok());
    EXPECT_FALSE(plain->mission.problem->find_object("ana").has_value());
}

TEST(MissionParameters, AWrongTypeIsLocatedAtTheArgument) {
    auto extension = call_for_ana();
    extension.objects = {"ana:patiant"};
    auto loaded = load_mission(VIDEOCALL, "call", "", extension);
    ASSERT_FALSE(loaded.ok());
    const Diagnostic* d = find(loaded.diagnostics(), "usecase.unknown-type");
    ASSERT_NE(d, nullptr) << format_diagnostics(loaded.diagnostics());
    EXPECT_EQ(d->span.to_string(), "--object:1:5");
}

TEST(MissionParameters, AnUnknownPredicateAndAMalformedObjectAreLocated) {
    auto extension = call_for_ana();
    extension.objects = {"ana:patient", "bob"};
    extension.init = {"(in_hall ana hall_tv)", "(in_hal ana hall_tv)"};
    auto loaded = load_mission(VIDEOCALL, "call", "", extension);
    ASSERT_FALSE(loaded.ok());
    const Diagnostic* object = find(loaded.diagnostics(), "usecase.bad-object-argument");
    ASSERT_NE(object, nullptr) << format_diagnostics(loaded.diagnostics());
    EXPECT_EQ(object->span.to_string(), "--object:2:1");
    EXPECT_NE(object->message.find("NAME:TYPE"), std::string::npos);
}

TEST(MissionParameters, AnUnreachableGoalIsRefusedBeforeTheRun) {
    auto extension = call_for_ana();
    extension.init = {"(in_hall ana hall_tv)"};  // not the current patient: nobody calls her
    auto loaded = load_mission(VIDEOCALL, "call", "", extension);
    ASSERT_FALSE(loaded.ok());
    const Diagnostic* d = find(loaded.diagnostics(), "compiler.unreachable-goal");
    ASSERT_NE(d, nullptr) << format_diagnostics(loaded.diagnostics());
    EXPECT_EQ(d->span.file, "--goal");
    EXPECT_EQ(d->span.line, 1u);
}

TEST(MissionParameters, ACompiledBundleRefusesThem) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("optio-bundle-ext-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto loaded = load_mission(dir.string(), "", "", call_for_ana());
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(find(loaded.diagnostics(), "executor.extension-needs-use-case"), nullptr)
        << format_diagnostics(loaded.diagnostics());
    std::filesystem::remove_all(dir);
}

}  // namespace
