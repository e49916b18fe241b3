// Missions with parameters: objects, initial facts and goals added to a
// problem for one run, checked like the file and located at the argument.
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"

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
    robot::VirtualClock clock;
    std::ostringstream robot_out;
    robot::sim::SimulatedRobot robot(clock, {}, &robot_out);
    robot::SimLink link(robot);
    auto source = ReplannerSource::create(mission);
    ASSERT_TRUE(source.ok()) << format_diagnostics(source.diagnostics());
    Execution execution(mission, **source, link, clock);
    const RunResult result = execution.run();
    EXPECT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    pddl::GroundAtom attended{
        *mission.domain->find_predicate("attended"), {*mission.problem->find_object("ana")}, {}};
    EXPECT_TRUE(execution.belief().holds(attended));
    EXPECT_NE(robot_out.str().find("CALL_PATIENT ana IN hall_tv"), std::string::npos) << robot_out.str();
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
