// The product's promise: the paper's use cases, compiled and planned, give the
// paper's plans (Figures 10 and 12), the announcer's rules print as Figure 11,
// the hospital variant disinfects after the call, and the checkpoint example
// restarts from its checkpoint after the interruption.
#include <gtest/gtest.h>

#include "compiled.h"
#include "pddl/validator.h"
#include "rules/reader.h"
#include "rules/writer.h"

namespace optio::compiler {
namespace {

using testing::clarc;
using testing::example;
using testing::expect_valid;
using testing::plan_lines;
using testing::reread;

Bundle compile_example(const std::string& name) {
    auto result = compile_file(example(name), clarc());
    EXPECT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_FALSE(result.diagnostics().has_warnings()) << format_diagnostics(result.diagnostics());
    return result.ok() ? std::move(result.value()) : Bundle{};
}

TEST(PaperUseCases, AnnouncerPlansAsFigure10) {
    const Bundle bundle = compile_example("announcer.yaml");
    const auto task = reread(bundle, "lunch");
    const std::vector<std::string> figure10 = {
        "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)",
        "1: (PLAY_SOUND HALL_ANNOUNCE)",
        "2: (SAY_MENU HALL_ANNOUNCE)",
        "3: (MOVE HALL_ANNOUNCE CHARGING_BASE)",
    };
    expect_valid(task, figure10);
    EXPECT_EQ(plan_lines(task), figure10);
    EXPECT_EQ(plan_lines(task, planner::SearchAlgorithm::gbfs), figure10);
    EXPECT_EQ(plan_lines(task, planner::SearchAlgorithm::ehc), figure10);
}

TEST(PaperUseCases, AnnouncerRulesPrintAsFigure11) {
    const Bundle bundle = compile_example("announcer.yaml");
    const std::string figure11 =
        "High: move(point1, point2)\n"
        "Lows: print(\"MOVE TO \" + $point2)\n"
        "        move($point2)\n"
        "High: move(point1, point2), $point2 is charging_base\n"
        "Lows: print(\"MOVE TO \" + $point2)\n"
        "        say(\"rest\")\n"
        "        move($point2)\n"
        "High: say_menu(point)\n"
        "Lows: print(\"SAY_MENU \" + $point)\n"
        "        say(\"menu\")\n"
        "High: play_sound(point1)\n"
        "Lows: print(\"PLAY_SOUND\")\n"
        "        playSound()\n";
    const std::string written = rules::write_rules(bundle.high_to_low);
    EXPECT_EQ(written, figure11);
    // And the written rule file reads back to the same rules.
    auto again = rules::read_rules(written, "high_to_low.rules");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
    EXPECT_EQ(again.value(), bundle.high_to_low);
}

TEST(PaperUseCases, VideocallPlansAsFigure12) {
    const Bundle bundle = compile_example("videocall.yaml");
    const auto task = reread(bundle, "call");
    const std::vector<std::string> figure12 = {
        "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)", "1: (CALL_PATIENT HALL_ANNOUNCE PATIENT01)",
        "2: (MOVE HALL_ANNOUNCE HALL_CALL)",     "3: (DETECT_PATIENT PATIENT01 HALL_CALL)",
        "4: (IDENTIFY_PATIENT PATIENT01)",       "5: (START_VIDEOCALL PATIENT01)",
        "6: (FINISH_VIDEOCALL PATIENT01)",       "7: (SAY_BYE PATIENT01)",
        "8: (MOVE HALL_CALL CHARGING_BASE)",
    };
    expect_valid(task, figure12);
    EXPECT_EQ(plan_lines(task), figure12);
    // Every search gives the figure: small tasks are shortened by the planner
    // (regression: greedy search alone detoured through the charging base).
    for (auto algorithm :
         {planner::SearchAlgorithm::gbfs, planner::SearchAlgorithm::ehc, planner::SearchAlgorithm::wastar})
        EXPECT_EQ(plan_lines(task, algorithm), figure12);
}

TEST(PaperUseCases, VideocallCancelledGoesBackToTheBase) {
    // The field trial: the call is cancelled during identification; replanning
    // from that state brings in the "call cancelled" option and the way home.
    const Bundle bundle = compile_example("videocall.yaml");
    auto task = reread(bundle, "call");
    auto& p = task.problem;
    auto atom = [&](const std::string& predicate, std::vector<std::string> args) {
        pddl::GroundAtom a;
        a.predicate = *task.domain.find_predicate(predicate);
        for (const auto& o : args) a.args.push_back(*p.find_object(o));
        return a;
    };
    p.init = {atom("robot_at", {"hall_call"}),
              atom("current_patient", {"patient01"}),
              atom("in_hall", {"patient01", "hall_announce"}),
              atom("call_room", {"hall_call"}),
              atom("patient_called", {"patient01"}),
              atom("patient_detected", {"patient01"}),
              atom("call_cancelled", {"patient01"})};
    EXPECT_EQ(plan_lines(task),
              (std::vector<std::string>{"0: (CANCEL_CALL PATIENT01)", "1: (MOVE HALL_CALL CHARGING_BASE)"}));
}

TEST(PaperUseCases, HospitalDisinfectsAfterTheCall) {
    const Bundle bundle = compile_example("videocall-hospital.yaml");
    const auto task = reread(bundle, "call");
    const std::vector<std::string> expected = {
        "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)",
        "1: (CALL_PATIENT HALL_ANNOUNCE PATIENT01)",
        "2: (MOVE HALL_ANNOUNCE HALL_CALL)",
        "3: (DETECT_PATIENT PATIENT01 HALL_CALL)",
        "4: (IDENTIFY_PATIENT PATIENT01)",
        "5: (START_VIDEOCALL PATIENT01)",
        "6: (FINISH_VIDEOCALL PATIENT01)",
        "7: (SAY_BYE PATIENT01)",
        "8: (MOVE HALL_CALL DISINFECTION_ROOM)",
        "9: (DISINFECT DISINFECTION_ROOM)",
        "10: (MOVE DISINFECTION_ROOM CHARGING_BASE)",
    };
    expect_valid(task, expected);
    const auto plan = plan_lines(task);
    EXPECT_EQ(plan, expected);
}

TEST(PaperUseCases, CheckpointRestartsTheFlowAfterThePersonLeft) {
    const Bundle bundle = compile_example("videocall-checkpoint.yaml");
    // Nominal: the same plan as Figure 12.
    EXPECT_EQ(plan_lines(reread(bundle, "call")).size(), 9u);
    // Interrupted during the call: recover to the checkpoint, then the flow from there.
    const auto task = reread(bundle, "person_left_during_call");
    const std::vector<std::string> expected = {
        "0: (RECOVER_IN_CALL_ROOM_AFTER_PERSON_LEFT PATIENT01)",
        "1: (DETECT_PATIENT PATIENT01 HALL_CALL)",
        "2: (IDENTIFY_PATIENT PATIENT01)",
        "3: (START_VIDEOCALL PATIENT01)",
        "4: (FINISH_VIDEOCALL PATIENT01)",
        "5: (SAY_BYE PATIENT01)",
        "6: (MOVE HALL_CALL CHARGING_BASE)",
    };
    expect_valid(task, expected);
    EXPECT_EQ(plan_lines(task), expected);
    // The recovery is tied to its checkpoint and event in the manifest.
    const ActionOrigin* recovery = bundle.manifest.find_action("recover_in_call_room_after_person_left");
    ASSERT_NE(recovery, nullptr);
    EXPECT_EQ(recovery->kind, ActionKind::recovery);
    EXPECT_EQ(recovery->checkpoint.str(), "in_call_room");
    EXPECT_EQ(recovery->event, "person_left");
}

}  // namespace
}  // namespace optio::compiler
