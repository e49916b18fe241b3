// Metrics are honoured or refused, never dropped: maximize, negative costs,
// state-dependent costs and non-linear metrics (docs/planner.md, "Metrics").
#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

using testing::fixture;
using testing::load;
using testing::load_fixture;
using testing::plan_is_valid;

PlanResult plan_with(const testing::Loaded& t, SearchAlgorithm algorithm) {
    PlanOptions options;
    options.algorithm = algorithm;
    options.time_limit_seconds = 20;
    EmbeddedPlanner planner;
    return planner.plan(t.domain, t.problem, options);
}

// The first diagnostic of a refused grounding, checked for its code and position (file:line:col).
Diagnostic refused_at(const testing::Loaded& t, const std::string& code, const std::string& file,
                      std::uint32_t line) {
    const Result<GroundTask> grounded = ground(t.domain, t.problem);
    EXPECT_FALSE(grounded.ok());
    if (grounded.ok() || grounded.diagnostics().empty()) return {};
    const Diagnostic d = grounded.diagnostics().items().front();
    EXPECT_EQ(d.code, code) << d.message;
    EXPECT_EQ(d.span.file, fixture(file));
    EXPECT_EQ(d.span.line, line);
    EXPECT_GT(d.span.column, 0u);
    return d;
}

TEST(Metrics, MaximizeFindsThePlanWithTheMostFuelLeft) {
    const auto t = load_fixture("maximize");
    for (SearchAlgorithm a : {SearchAlgorithm::astar, SearchAlgorithm::gbfs, SearchAlgorithm::wastar}) {
        const PlanResult r = plan_with(t, a);
        ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
        ASSERT_TRUE(r.plan);
        EXPECT_TRUE(plan_is_valid(t, *r.plan));
        ASSERT_EQ(r.plan->steps.size(), 2u);  // hop, hop: the jump leaves 10
        EXPECT_EQ(t.domain.action(r.plan->steps[0].action).name, "hop");
        EXPECT_DOUBLE_EQ(r.cost, 14.0);  // the metric's value, as the validator evaluates it
    }
}

TEST(Metrics, TotalTimeInALinearMetricCountsTheSteps) {
    const auto t = load(fixture("domain_ok_maximize.pddl"), fixture("problem_ok_time_and_fuel.pddl"));
    const PlanResult r = plan_with(t, SearchAlgorithm::astar);
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_TRUE(plan_is_valid(t, *r.plan));
    EXPECT_EQ(r.plan->steps.size(), 2u);
    EXPECT_DOUBLE_EQ(r.cost, -10.0);
}

TEST(Metrics, MaximizeBecomesNonNegativeActionCosts) {
    auto g = testing::ground_task(load_fixture("maximize"));
    EXPECT_TRUE(g.ground.has_costs);
    EXPECT_TRUE(g.ground.metric_maximize);
    for (const GroundAction& a : g.ground.actions) {
        const std::string& name = g.loaded.domain.action(a.schema).name;
        EXPECT_DOUBLE_EQ(a.cost, name == "hop" ? 3.0 : 10.0) << name;
    }
}

TEST(Metrics, ANegativeActionCostIsRefusedAtItsEffect) {
    const auto t =
        load(fixture("domain_refused_negative_cost.pddl"), fixture("problem_refused_negative_cost.pddl"));
    const Diagnostic d = refused_at(t, "planner.negative-cost", "domain_refused_negative_cost.pddl", 15);
    EXPECT_NE(d.message.find("(refuel a)"), std::string::npos) << d.message;  // (increase (fuel) 5)
    EXPECT_NE(d.message.find("-5"), std::string::npos) << d.message;
    const PlanResult r = plan_with(t, SearchAlgorithm::gbfs);
    EXPECT_EQ(r.status, PlanStatus::input_error);
    EXPECT_FALSE(r.plan);
}

TEST(Metrics, AStateDependentCostIsRefusedAtItsEffect) {
    const auto t =
        load(fixture("domain_refused_state_cost.pddl"), fixture("problem_refused_state_cost.pddl"));
    const Diagnostic d = refused_at(t, "planner.unsupported-metric", "domain_refused_state_cost.pddl", 15);
    EXPECT_NE(d.message.find("depends on the state"), std::string::npos) << d.message;
}

TEST(Metrics, AConditionalCostIsRefusedAtItsEffect) {
    const auto t = load(fixture("domain_refused_conditional_cost.pddl"),
                        fixture("problem_refused_conditional_cost.pddl"));
    const Diagnostic d =
        refused_at(t, "planner.unsupported-metric", "domain_refused_conditional_cost.pddl", 13);
    EXPECT_NE(d.message.find("conditional"), std::string::npos) << d.message;
}

TEST(Metrics, ANonLinearMetricIsRefusedAtTheMetric) {
    const auto t = load(fixture("domain_ok_maximize.pddl"), fixture("problem_refused_nonlinear_metric.pddl"));
    refused_at(t, "planner.unsupported-metric", "problem_refused_nonlinear_metric.pddl", 7);
}

TEST(Metrics, MaximizeTotalTimeIsRefused) {
    const auto t = load(fixture("domain_ok_maximize.pddl"), fixture("problem_refused_maximize_time.pddl"));
    refused_at(t, "planner.unsupported-metric", "problem_refused_maximize_time.pddl", 7);
}

}  // namespace
}  // namespace optio::planner
