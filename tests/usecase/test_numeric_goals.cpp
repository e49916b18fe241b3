// Numeric goals: comparisons such as "(>= (announcements hall) 2)" in a
// problem's `goals:` and in `fallback.goals`, read from the same list as the
// facts, checked like a state's conditions, written back after the facts, and
// renamed by a mission's parameters. (Their located errors are in the corpus:
// usecases/usecase_error_goal_*.yaml, usecase_error_fallback_*.yaml.)
#include <gtest/gtest.h>

#include "usecase/problem_extension.h"
#include "usecase/reader.h"
#include "usecase/validation.h"
#include "usecase/writer.h"

namespace optio::usecase {
namespace {

const std::string FILE_PATH =
    std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/numeric/usecase_ok_numeric_goals.yaml";

UseCase announcements() {
    auto read = read_use_case_file(FILE_PATH);
    EXPECT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
    return read.ok() ? read.value() : UseCase{};
}

std::vector<std::string> texts(const std::vector<NumericCondition>& conditions) {
    std::vector<std::string> out;
    for (const auto& c : conditions) out.push_back(c.text());
    return out;
}

TEST(NumericGoals, AComparisonInGoalsIsANumericGoalNotAFact) {
    const UseCase use_case = announcements();
    ASSERT_EQ(use_case.problems.size(), 1u);
    const Problem& problem = use_case.problems.front();
    ASSERT_EQ(problem.goals.size(), 1u);
    EXPECT_EQ(problem.goals[0].text(), "(robot_at base)");
    EXPECT_EQ(texts(problem.goal_conditions), std::vector<std::string>{"(>= (announcements hall) 2)"});
    EXPECT_EQ(problem.goal_conditions[0].span.line, 71u);
    EXPECT_EQ(problem.goal_conditions[0].span.column, 9u);
    ASSERT_TRUE(use_case.fallback.has_value());
    EXPECT_EQ(use_case.fallback->goals.size(), 1u);
    EXPECT_EQ(texts(use_case.fallback->conditions), std::vector<std::string>{"(<= 10 (battery_level))"});
    const DiagnosticList validation = validate(use_case);
    EXPECT_FALSE(validation.has_errors()) << format_diagnostics(validation);
}

TEST(NumericGoals, TheWriterKeepsThemAfterTheFactsAndReadsThemBack) {
    const std::string written = write_use_case(announcements());
    EXPECT_NE(written.find("    goals:\n      - (robot_at base)\n      - (>= (announcements hall) 2)\n"),
              std::string::npos)
        << written;
    EXPECT_NE(written.find("fallback:\n  goals:\n    - (robot_at base)\n    - (<= 10 (battery_level))\n"),
              std::string::npos)
        << written;
    auto again = read_use_case(written, "written.yaml");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
    EXPECT_EQ(write_use_case(again.value()), written);
    EXPECT_EQ(texts(again->problems.front().goal_conditions),
              texts(announcements().problems.front().goal_conditions));
}

TEST(NumericGoals, GoalsThatAreOnlyNumbersAreWrittenAsAList) {
    UseCase use_case = announcements();
    use_case.problems.front().goals.clear();
    use_case.fallback->goals.clear();
    const std::string written = write_use_case(use_case);
    EXPECT_NE(written.find("    goals:\n      - (>= (announcements hall) 2)\n"), std::string::npos)
        << written;
    EXPECT_EQ(written.find("goals: []"), std::string::npos) << written;
    EXPECT_NE(written.find("fallback:\n  goals:\n    - (<= 10 (battery_level))\n"), std::string::npos)
        << written;
    auto again = read_use_case(written, "written.yaml");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
    EXPECT_TRUE(again->problems.front().goals.empty());
    EXPECT_EQ(again->problems.front().goal_conditions.size(), 1u);
    EXPECT_EQ(again->fallback->conditions.size(), 1u);
}

TEST(NumericGoals, InterleavedFactsAndComparisonsReadInBothLists) {
    auto read = read_use_case(
        "name: n\nrobot: clarc\nproblems:\n  - name: p\n    goals:\n      - (< (f) 3)\n      - (a)\n"
        "      - (not (b))\n      - (= 4 (g x))\n",
        "n.yaml");
    ASSERT_TRUE(read.ok()) << format_diagnostics(read.diagnostics());
    const Problem& problem = read->problems.front();
    ASSERT_EQ(problem.goals.size(), 2u);
    EXPECT_TRUE(problem.goals[1].negated);
    EXPECT_EQ(texts(problem.goal_conditions), (std::vector<std::string>{"(< (f) 3)", "(= 4 (g x))"}));
}

TEST(NumericGoals, AMissionParameterIsRenamedInsideNumericGoals) {
    UseCase use_case = announcements();
    ProblemExtension mission;
    mission.parameters = {"place=lobby"};
    mission.bind_parameters = true;
    const DiagnosticList diagnostics = extend_problem(use_case, mission);
    ASSERT_FALSE(diagnostics.has_errors()) << format_diagnostics(diagnostics);
    const Problem& problem = use_case.problems.front();
    EXPECT_EQ(texts(problem.goal_conditions), std::vector<std::string>{"(>= (announcements lobby) 2)"});
    EXPECT_EQ(problem.init_values.back().text(), "(= (announcements lobby) 0)");
    const DiagnosticList validation = validate(use_case);
    EXPECT_FALSE(validation.has_errors()) << format_diagnostics(validation);
}

TEST(NumericGoals, AGoalGivenForOneRunMayBeAComparison) {
    UseCase use_case = announcements();
    ProblemExtension mission;
    mission.goals = {"(robot_at hall)", "(>= (battery_level) 50)", "(>= (battery_level) inf)"};
    const DiagnosticList diagnostics = extend_problem(use_case, mission);
    const Problem& problem = use_case.problems.front();
    EXPECT_EQ(problem.goals.back().text(), "(robot_at hall)");
    EXPECT_EQ(texts(problem.goal_conditions),
              (std::vector<std::string>{"(>= (announcements hall) 2)", "(>= (battery_level) 50)"}));
    ASSERT_EQ(diagnostics.size(), 1u) << format_diagnostics(diagnostics);
    const Diagnostic& d = diagnostics.items().front();
    EXPECT_EQ(d.code, "usecase.bad-expression");
    EXPECT_EQ(d.span.file, "--goal");
    EXPECT_EQ(d.span.line, 3u);  // the third --goal
    EXPECT_EQ(d.span.column, 21u);
}

TEST(NumericGoals, ParseConditionLocatesItsError) {
    SourceSpan at;
    at.file = "--goal";
    at.line = 1;
    at.column = 1;
    EXPECT_TRUE(is_numeric_goal("(>= (f) 2)"));
    EXPECT_TRUE(is_numeric_goal(" ( < 1 (f))"));
    EXPECT_FALSE(is_numeric_goal("(robot_at base)"));
    auto good = parse_condition("(>= (announcements hall) 2)", at);
    ASSERT_TRUE(good.ok());
    EXPECT_EQ(good->text(), "(>= (announcements hall) 2)");
    auto bad = parse_condition("(>= (f) inf)", at);
    ASSERT_FALSE(bad.ok());
    const Diagnostic& d = bad.diagnostics().items().front();
    EXPECT_EQ(d.code, "usecase.bad-expression");
    EXPECT_EQ(d.span.column, 9u);
}

}  // namespace
}  // namespace optio::usecase
