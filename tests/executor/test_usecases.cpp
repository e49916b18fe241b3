// The paper's use cases end to end: the example use cases compiled by the
// compiler, planned by the embedded planner (grounded once, replanned from
// the belief), run on the simulated robot in virtual time with the example
// scenarios of examples/scenarios.
#include <algorithm>
#include <sstream>

#include <gtest/gtest.h>

#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;

namespace {

using optio::executor::testing::EXAMPLES;
using optio::executor::testing::UseCaseRun;

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

}  // namespace

TEST(UseCases, AnnouncerEmitsExactlyTheCommandsOfFigure11) {
    UseCaseRun run("announcer", "");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    const auto commands = run.commands();
    ASSERT_EQ(commands.size(), 9u);
    EXPECT_EQ(commands[0], "print(\"MOVE TO hall_announce\")");
    EXPECT_EQ(commands[1], "move(\"hall_announce\")");
    EXPECT_EQ(commands[2], "print(\"PLAY_SOUND\")");
    EXPECT_EQ(commands[3], "playSound()");
    EXPECT_EQ(commands[4], "print(\"SAY_MENU hall_announce\")");
    EXPECT_TRUE(starts_with(commands[5], "say(\"Today's lunch")) << commands[5];
    EXPECT_EQ(commands[6], "print(\"MOVE TO charging_base\")");
    // say("rest"): the rest speech, only when moving to the charging base.
    EXPECT_EQ(commands[7], "say(\"I have finished for now, I am going back to my charging base.\")");
    EXPECT_EQ(commands[8], "move(\"charging_base\")");
    EXPECT_EQ(run.robot->history().size(), 9u);
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));
}

TEST(UseCases, VideocallCancelledDuringIdentificationReturnsToTheChargingBase) {
    UseCaseRun run("videocall", "videocall-call-cancelled.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    const auto* divergence = run.first(EventKind::divergence);
    ASSERT_NE(divergence, nullptr);
    EXPECT_EQ(divergence->added, std::vector<std::string>{"(call_cancelled patient01)"});
    EXPECT_NE(divergence->reason.find("(not (call_cancelled patient01))"), std::string::npos)
        << divergence->reason;
    const auto* replan = run.first(EventKind::replan);
    ASSERT_NE(replan, nullptr);
    ASSERT_FALSE(replan->plan.empty());
    EXPECT_EQ(replan->plan.back(), "(move hall_call charging_base)");
    // The call never started, and the robot went home.
    const auto commands = run.commands();
    EXPECT_EQ(std::count(commands.begin(), commands.end(), "start_videocall(\"patient01\")"), 0);
    EXPECT_EQ(commands.back(), "move(\"charging_base\")");
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));
    EXPECT_EQ(result.replans, 1);
}

TEST(UseCases, HospitalVariantDisinfectsAfterTheCall) {
    UseCaseRun run("videocall-hospital", "videocall-hospital-disinfection.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    const auto commands = run.commands();
    const auto finish = std::find(commands.begin(), commands.end(), "finish_videocall()");
    ASSERT_NE(finish, commands.end());
    const auto disinfection = std::find(finish, commands.end(), "request_disinfection()");
    EXPECT_NE(disinfection, commands.end()) << "no disinfection after the call";
    // Every call is followed by a disinfection before the next call or the end.
    int open_calls = 0;
    for (const auto& command : commands) {
        if (command == "start_videocall(\"patient01\")") {
            EXPECT_EQ(open_calls, 0) << "a call started before the robot was disinfected";
            ++open_calls;
        }
        if (command == "request_disinfection()") open_calls = 0;
    }
    EXPECT_EQ(open_calls, 0);
    EXPECT_TRUE(run.holds("robot_clean", {}));
}

TEST(UseCases, CheckpointExampleResumesFromItsCheckpoint) {
    UseCaseRun run("videocall-checkpoint", "videocall-person-left.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    const auto* divergence = run.first(EventKind::divergence);
    ASSERT_NE(divergence, nullptr);
    EXPECT_EQ(divergence->added, std::vector<std::string>{"(person_left patient01)"});
    const auto* recovery = run.first(EventKind::checkpoint_recovery);
    ASSERT_NE(recovery, nullptr);
    EXPECT_TRUE(starts_with(recovery->action, "(recover_in_call_room")) << recovery->action;
    const auto* replan = run.first(EventKind::replan);
    ASSERT_NE(replan, nullptr);
    EXPECT_EQ(replan->plan.front(), recovery->action);
    EXPECT_FALSE(run.holds("person_left", {"patient01"}));
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));

    // The flow resumes at the checkpoint: the patient is detected and identified
    // again and the call restarts, it does not jump to the end of the call.
    std::vector<std::string> after_recovery;
    bool recovered = false;
    for (const auto& event : run.events) {
        if (event.kind == EventKind::checkpoint_recovery) recovered = true;
        if (recovered && event.kind == EventKind::action_done) after_recovery.push_back(event.action);
    }
    const std::vector<std::string> resumed = {
        "(recover_in_call_room_after_person_left patient01)",
        "(detect_patient patient01 hall_call)",
        "(identify_patient patient01)",
        "(start_videocall patient01)",
        "(finish_videocall patient01)",
        "(say_bye patient01)",
        "(move hall_call charging_base)",
    };
    EXPECT_EQ(after_recovery, resumed);
    // On the robot: the dropped call is ended, then detection, identification and a new call.
    const auto commands = run.commands();
    auto count = [&](const std::string& command) {
        return std::count(commands.begin(), commands.end(), command);
    };
    EXPECT_EQ(count("detect_person()"), 2);
    EXPECT_EQ(count("identify_person(\"patient01\")"), 2);
    EXPECT_EQ(count("start_videocall(\"patient01\")"), 2);
    const auto hang_up = std::find(commands.begin(), commands.end(), "finish_videocall()");
    ASSERT_NE(hang_up, commands.end());
    EXPECT_EQ(std::find(hang_up, commands.end(), "detect_person()") - hang_up, 2)
        << "after the call is ended the robot prints the step and detects the patient again";
}

TEST(UseCases, UnknownProblemIsAnInputErrorWithSuggestion) {
    const auto loaded = load_mission(EXAMPLES + "usecases/videocall.yaml", "cal");
    ASSERT_FALSE(loaded.ok());
    const auto& first = loaded.diagnostics().items().front();
    EXPECT_EQ(first.code, "executor.unknown-problem");
    ASSERT_FALSE(first.notes.empty());
    EXPECT_EQ(first.notes.front(), "did you mean 'call'?");
    EXPECT_FALSE(load_mission(EXAMPLES + "usecases/no-such-file.yaml").ok());
}

TEST(UseCases, CallCancelledWhileMovingBindsThePatientOfThePlan) {
    UseCaseRun run("videocall", "videocall-cancelled-on-the-way.yaml");
    const auto result = run.execution->run();
    ASSERT_EQ(result.status, RunStatus::goals_reached) << result.reason;
    EXPECT_EQ(run.first(EventKind::malformed_message), nullptr)
        << run.first(EventKind::malformed_message)->message;
    const auto* divergence = run.first(EventKind::divergence);
    ASSERT_NE(divergence, nullptr);
    EXPECT_EQ(divergence->added, std::vector<std::string>{"(call_cancelled patient01)"});
    EXPECT_TRUE(run.holds("robot_at", {"charging_base"}));
}
