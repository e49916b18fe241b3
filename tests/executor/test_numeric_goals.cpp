// Numeric goals at run time: a problem's comparison is a numeric goal of the
// goal set, judged against the belief's function values; a run on the
// simulated robot reaches it; the fallback's comparison (written
// "(<= 10 (battery_level))", kept function first) is judged and planned the
// same way, from the use case and from a compiled bundle folder.
// tests/usecase/numeric/usecase_ok_numeric_goals.yaml.
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include "compiler/bundle.h"
#include "compiler/compiler.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "sim_run.h"
#include "support.h"

using namespace optio;
using namespace optio::executor;
using optio::executor::testing::atom_of;
using optio::executor::testing::clarc_dir;

namespace {

namespace fs = std::filesystem;

const std::string FILE_PATH =
    std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/numeric/usecase_ok_numeric_goals.yaml";

Mission announcements(const std::string& path = FILE_PATH) {
    auto loaded = load_mission(path, {}, clarc_dir());
    if (!loaded.ok()) throw std::runtime_error(format_diagnostics(loaded.diagnostics()));
    return std::move(loaded->mission);
}

pddl::FunctionId function(const Mission& mission, const std::string& name) {
    return *mission.domain->find_function(name);
}

pddl::ObjectId object(const Mission& mission, const std::string& name) {
    return *mission.problem->find_object(name);
}

TEST(NumericGoals, TheProblemsComparisonIsJudgedAgainstTheBelief) {
    const Mission mission = announcements();
    const GoalSet goals = problem_goals(*mission.problem);
    EXPECT_FALSE(goals.use_problem_goal);
    ASSERT_EQ(goals.positive.size(), 1u);
    ASSERT_EQ(goals.numeric.size(), 1u);
    EXPECT_EQ(goals.numeric[0].comparator, pddl::Comparator::greater_equal);
    EXPECT_EQ(goals.numeric[0].value, 2.0);

    Belief belief(*mission.domain, *mission.problem);
    EXPECT_EQ(goal_set_explain(goals, belief), "(>= (announcements hall) 2), (announcements hall) is 0");
    belief.set(function(mission, "announcements"), {object(mission, "hall")}, 1.5);
    EXPECT_FALSE(goal_set_holds(goals, belief));
    belief.set(function(mission, "announcements"), {object(mission, "hall")}, 2);
    EXPECT_TRUE(goal_set_holds(goals, belief)) << goal_set_explain(goals, belief);
    EXPECT_TRUE(belief.goal_holds());  // the problem's PDDL goal agrees
}

TEST(NumericGoals, ARunOnTheSimulatedRobotReachesTheNumericGoal) {
    const auto run = executor::testing::run_on_sim(announcements());
    EXPECT_EQ(run.result.status, RunStatus::goals_reached) << run.result.reason;
    EXPECT_EQ(run.actions_done, (std::vector<std::string>{"(move base hall)", "(announce hall)",
                                                          "(announce hall)", "(move hall base)"}));
}

// The fallback from the robot in the hall: back to the base with at least 10% left.
void expect_fallback_judged_and_planned(const Mission& mission) {
    ASSERT_TRUE(mission.fallback.has_value());
    const GoalSet& fallback = *mission.fallback;
    ASSERT_EQ(fallback.numeric.size(), 1u);
    EXPECT_EQ(fallback.numeric[0].comparator, pddl::Comparator::greater_equal);
    EXPECT_EQ(fallback.numeric[0].value, 10.0);

    // Announcing has no battery condition, so the numeric states never run out and
    // no search can prove the 15% case unsolvable: a time limit ends it.
    planner::PlanOptions options;
    options.time_limit_seconds = 1.0;
    auto source = ReplannerSource::create(mission, options);
    ASSERT_TRUE(source.ok()) << format_diagnostics(source.diagnostics());
    Belief belief(*mission.domain, *mission.problem);
    belief.remove(atom_of(mission, "robot_at", {"base"}));
    belief.add(atom_of(mission, "robot_at", {"hall"}));
    belief.set(function(mission, "battery_level"), {}, 25);
    EXPECT_EQ(goal_set_explain(fallback, belief), "(robot_at base)");
    const auto plan = (*source)->plan(belief, fallback);
    ASSERT_EQ(plan.status, PlanStatus::found) << plan.message;
    ASSERT_EQ(plan.plan.steps.size(), 1u);
    Belief after = belief;
    after.apply(plan.plan.steps[0]);
    EXPECT_TRUE(goal_set_holds(fallback, after)) << goal_set_explain(fallback, after);

    // 15% left: the way back leaves 5%, under the fallback's 10%.
    belief.set(function(mission, "battery_level"), {}, 15);
    Belief low = belief;
    low.apply(plan.plan.steps[0]);
    EXPECT_EQ(goal_set_explain(fallback, low), "(>= (battery_level) 10), (battery_level) is 5");
    EXPECT_NE((*source)->plan(belief, fallback).status, PlanStatus::found);
}

TEST(NumericGoals, TheFallbacksComparisonFromTheUseCase) {
    expect_fallback_judged_and_planned(announcements());
}

TEST(NumericGoals, TheFallbacksComparisonFromABundleFolder) {
    auto compiled = compiler::compile_file(FILE_PATH, clarc_dir());
    ASSERT_TRUE(compiled.ok()) << format_diagnostics(compiled.diagnostics());
    const fs::path folder = fs::temp_directory_path() / ("optio-numeric-goals-" + std::to_string(::getpid()));
    auto written = compiler::write_bundle(compiled.value(), folder.string());
    ASSERT_TRUE(written.ok()) << format_diagnostics(written.diagnostics());
    expect_fallback_judged_and_planned(announcements(folder.string()));
    fs::remove_all(folder);
}

}  // namespace
