// Numeric goals compiled: a problem's comparisons join its PDDL :goal after
// the facts (PDDL 2.1 fluents), the embedded planner plans them and the plan
// validates; a mission's parameter renames them; the fallback's comparisons
// are kept function first for the executor. (A fallback comparing two
// functions is in the corpus: usecase_error_fallback_numeric_goal.yaml.)
#include <gtest/gtest.h>

#include "compiled.h"

namespace optio::compiler {
namespace {

using testing::clarc;
using testing::reread;

const std::string FILE_PATH =
    std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/numeric/usecase_ok_numeric_goals.yaml";

Bundle compile_announcements(const Options& options = {}) {
    auto result = compile_file(FILE_PATH, clarc(), options);
    EXPECT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_FALSE(result.diagnostics().has_warnings()) << format_diagnostics(result.diagnostics());
    return result.ok() ? std::move(result.value()) : Bundle{};
}

// The embedded planner's plan, checked by the independent validator too.
std::vector<std::string> validated_plan(const testing::Reread& task) {
    const auto lines = testing::plan_lines(task);
    testing::expect_valid(task, lines);
    return lines;
}

TEST(NumericGoals, TheProblemGoalHoldsTheComparisonAfterTheFacts) {
    const Bundle bundle = compile_announcements();
    const auto task = reread(bundle, "twice");
    const auto goal = task.problem_text.find("(:goal");
    ASSERT_NE(goal, std::string::npos) << task.problem_text;
    const auto fact = task.problem_text.find("(robot_at base)", goal);
    const auto comparison = task.problem_text.find("(>= (announcements hall) 2)", goal);
    EXPECT_NE(fact, std::string::npos) << task.problem_text;
    EXPECT_NE(comparison, std::string::npos) << task.problem_text;
    EXPECT_LT(fact, comparison) << task.problem_text;
    EXPECT_NE(task.domain_text.find(":fluents"), std::string::npos) << task.domain_text;
}

TEST(NumericGoals, TheEmbeddedPlannerReachesANumericGoal) {
    const auto task = reread(compile_announcements(), "twice");
    const std::vector<std::string> expected = {
        "0: (MOVE BASE HALL)",
        "1: (ANNOUNCE HALL)",
        "2: (ANNOUNCE HALL)",
        "3: (MOVE HALL BASE)",
    };
    EXPECT_EQ(validated_plan(task), expected);
}

TEST(NumericGoals, AMissionParameterReachesTheCompiledGoal) {
    Options options;
    options.extension.parameters = {"place=lobby"};
    options.extension.bind_parameters = true;
    const auto task = reread(compile_announcements(options), "twice");
    EXPECT_NE(task.problem_text.find("(>= (announcements lobby) 2)"), std::string::npos) << task.problem_text;
    EXPECT_EQ(task.problem_text.find("(announcements hall)"), std::string::npos) << task.problem_text;
    const std::vector<std::string> expected = {
        "0: (MOVE BASE LOBBY)",
        "1: (ANNOUNCE LOBBY)",
        "2: (ANNOUNCE LOBBY)",
        "3: (MOVE LOBBY BASE)",
    };
    EXPECT_EQ(validated_plan(task), expected);
}

TEST(NumericGoals, TheFallbackKeepsItsComparisonFunctionFirst) {
    const Bundle bundle = compile_announcements();
    ASSERT_EQ(bundle.fallback.size(), 1u);
    ASSERT_EQ(bundle.fallback_conditions.size(), 1u);
    EXPECT_EQ(bundle.fallback_conditions[0].text(),
              "(>= (battery_level) 10)");  // written (<= 10 (battery_level))
    EXPECT_EQ(bundle.manifest.fallback,
              (std::vector<std::string>{"(robot_at base)", "(>= (battery_level) 10)"}));
}

TEST(NumericGoals, AFallbackComparingTwoFunctionsIsRefusedAtItsLine) {
    auto result = compile_file(
        std::string(OPTIO_SOURCE_DIR) + "/tests/compiler/usecases/usecase_error_fallback_numeric_goal.yaml",
        clarc());
    ASSERT_FALSE(result.ok());
    bool found = false;
    for (const auto& d : result.diagnostics()) {
        if (d.code != "compiler.fallback-numeric-goal") continue;
        found = true;
        EXPECT_EQ(d.element, "fallback");
        EXPECT_NE(d.message.find("(>= (battery_level) (announcements base))"), std::string::npos)
            << d.message;
    }
    EXPECT_TRUE(found) << format_diagnostics(result.diagnostics());
}

}  // namespace
}  // namespace optio::compiler
