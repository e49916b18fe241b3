// Plan text formats and validation on the feature fixtures.
#include <gtest/gtest.h>

#include "pddl/plan.h"
#include "pddl/reader.h"
#include "pddl/validator.h"
#include "support.h"

using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

class PlanTest : public ::testing::Test {
protected:
    void SetUp() override {
        auto d = read_domain_file(fixture("good/domain_ok_adl.pddl"));
        ASSERT_TRUE(d.ok());
        domain = std::move(d).value();
        auto p = read_problem_file(fixture("good/problem_ok_adl.pddl"), domain);
        ASSERT_TRUE(p.ok());
        problem = std::move(p).value();
    }
    Domain domain;
    Problem problem;
};

TEST_F(PlanTest, NumberedFormatReadsAndWritesLikeThePaper) {
    auto plan = read_plan(slurp(fixture("good/plan_ok_adl.plan")), domain, problem, "plan_ok_adl.plan");
    ASSERT_TRUE(plan.ok()) << format_diagnostics(plan.diagnostics());
    ASSERT_EQ(plan->steps.size(), 4u);
    ASSERT_TRUE(plan->cost.has_value());
    EXPECT_EQ(*plan->cost, 20.0);
    EXPECT_EQ(plan->steps[1].span.line, 3u);
    const std::string numbered = write_plan(*plan, domain, problem, PlanFormat::numbered);
    EXPECT_EQ(numbered.substr(0, numbered.find('\n')), "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)");
    const std::string ipc = write_plan(*plan, domain, problem, PlanFormat::ipc);
    EXPECT_EQ(ipc,
              "(move charging_base hall_announce)\n(announce hall_announce)\n(call-all)\n"
              "(move hall_announce charging_base)\n; cost = 20\n");
    for (PlanFormat format : {PlanFormat::ipc, PlanFormat::numbered, PlanFormat::ff}) {
        auto again = read_plan(write_plan(*plan, domain, problem, format), domain, problem);
        ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
        EXPECT_EQ(again->steps, plan->steps);
        EXPECT_EQ(again->cost, plan->cost);
    }
}

TEST_F(PlanTest, FfStyleOutputIsAccepted) {
    auto plan = read_plan("step    0: MOVE CHARGING_BASE HALL_ANNOUNCE\n        1: ANNOUNCE HALL_ANNOUNCE\n",
                          domain, problem);
    ASSERT_TRUE(plan.ok()) << format_diagnostics(plan.diagnostics());
    EXPECT_EQ(plan->steps.size(), 2u);
    EXPECT_EQ(step_to_string(plan->steps[1], domain, problem), "(announce hall_announce)");
}

TEST_F(PlanTest, ValidatorAppliesConditionalAndNumericEffects) {
    auto plan = read_plan(slurp(fixture("good/plan_ok_adl.plan")), domain, problem);
    ASSERT_TRUE(plan.ok());
    const ValidationReport report = validate_plan(domain, problem, *plan);
    EXPECT_TRUE(report.valid) << format_diagnostics(report.diagnostics);
    EXPECT_EQ(report.cost, 20.0);  // metric (total-cost): 10 + 1 - 1 + 10
    EXPECT_TRUE(report.diagnostics.empty()) << format_diagnostics(report.diagnostics);
    // Without call-all, the universally quantified goal on (calls ?x) fails.
    auto short_plan = read_plan(
        "(move charging_base hall_announce)\n(announce hall_announce)\n"
        "(move hall_announce charging_base)\n",
        domain, problem);
    ASSERT_TRUE(short_plan.ok());
    const ValidationReport failed = validate_plan(domain, problem, *short_plan);
    EXPECT_FALSE(failed.valid);
    EXPECT_EQ(failed.diagnostics.items()[0].code, "plan.goal-unsatisfied");
    EXPECT_NE(failed.reason.find("forall"), std::string::npos) << failed.reason;
}

TEST_F(PlanTest, NumericPreconditionFailureNamesTheStep) {
    // Battery 100, each move costs distance/2: ten round trips of 10 drain it.
    std::string text;
    for (int i = 0; i < 12; ++i)
        text += "(move charging_base hall_announce)\n(move hall_announce charging_base)\n";
    auto plan = read_plan(text, domain, problem);
    ASSERT_TRUE(plan.ok());
    const ValidationReport report = validate_plan(domain, problem, *plan);
    EXPECT_FALSE(report.valid);
    ASSERT_TRUE(report.failed_step.has_value());
    EXPECT_EQ(*report.failed_step, 20u);
    EXPECT_EQ(report.reason, "(>= (battery) (* 0.5 (distance charging_base hall_announce)))");
}

TEST_F(PlanTest, StatedCostThatDisagreesIsAWarning) {
    auto plan = read_plan(slurp(fixture("good/plan_ok_adl.plan")) + "; cost = 99\n", domain, problem);
    ASSERT_TRUE(plan.ok());
    const ValidationReport report = validate_plan(domain, problem, *plan);
    EXPECT_TRUE(report.valid);
    ASSERT_EQ(report.diagnostics.size(), 1u);
    EXPECT_EQ(report.diagnostics.items()[0].code, "plan.cost-mismatch");
}

TEST_F(PlanTest, BadPlansGiveLocatedDiagnostics) {
    struct Case {
        std::string text, code;
        std::uint32_t line, column;
    };
    const std::vector<Case> cases = {
        {"(move charging_base hall_announce)\n(anounce hall_announce)\n", "plan.unknown-action", 2, 2},
        {"(move charging_base)\n", "plan.wrong-arity", 1, 2},
        {"0: (MOVE CHARGING_BASE KITCHEN)\n", "plan.unknown-object", 1, 24},
        {"(move charging_base hall_announce\n", "plan.syntax", 1, 1},
        {"(move \x01 x)\n", "plan.invalid-character", 1, 7},
        {"()\n", "plan.syntax", 1, 2},
    };
    for (const auto& c : cases) {
        auto plan = read_plan(c.text, domain, problem, "bad.plan");
        ASSERT_FALSE(plan.ok()) << c.text;
        const Diagnostic& d = plan.diagnostics().items()[0];
        EXPECT_EQ(d.code, c.code) << c.text;
        EXPECT_EQ(d.span.file, "bad.plan");
        EXPECT_EQ(d.span.line, c.line) << c.text;
        EXPECT_EQ(d.span.column, c.column) << c.text << format_diagnostic(d);
    }
    auto plan = read_plan("(anounce hall_announce)\n", domain, problem);
    ASSERT_FALSE(plan.ok());
    ASSERT_FALSE(plan.diagnostics().items()[0].notes.empty());
    EXPECT_EQ(plan.diagnostics().items()[0].notes[0], "did you mean 'announce'?");
}

TEST_F(PlanTest, WrongArgumentTypeIsRejectedAtThatStep) {
    auto plan = read_plan("(move charging_base hall_announce)\n(announce ana)\n", domain, problem);
    ASSERT_TRUE(plan.ok());
    const ValidationReport report = validate_plan(domain, problem, *plan);
    ASSERT_TRUE(report.failed_step.has_value());
    EXPECT_EQ(*report.failed_step, 1u);
    EXPECT_EQ(report.diagnostics.items()[0].code, "plan.type-mismatch");
}
