// Conditions too large for disjunctive normal form are compiled to derived
// predicates (planner/condition_axioms.h) instead of being refused with
// planner.dnf-too-large; small ones are still split into ground actions.
#include <gtest/gtest.h>

#include "planner/condition_axioms.h"
#include "support.h"

namespace optio::planner {
namespace {

TEST(ConditionAxioms, NestedQuantifiersAndDisjunctionsOverTheFormerLimitArePlanned) {
    // close: forall over imply over or (3^10 alternatives); the goal: 4^10; paint-blue: forall
    // over imply over exists. All three went over 4096 before.
    const auto t = testing::load_fixture("nested_adl");
    const auto g = testing::ground_task(t);
    EXPECT_FALSE(g.ground.axioms.empty());
    PlanOptions options;
    options.time_limit_seconds = 60;
    const PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
}

TEST(ConditionAxioms, TheGuardStillNamesTheConditionWhenCompilingIsTurnedOff) {
    const auto t = testing::load_fixture("nested_adl");
    GroundingOptions options;
    options.max_dnf_before_axioms = 1'000'000'000;  // never compile: the resource guard answers
    const Result<GroundTask> g = ground(t.domain, t.problem, options);
    ASSERT_FALSE(g.ok());
    const Diagnostic& d = g.diagnostics().items().front();
    EXPECT_EQ(d.code, "planner.dnf-too-large");
    EXPECT_EQ(d.span.file, testing::fixture("domain_ok_nested_adl.pddl"));
    EXPECT_GT(d.span.line, 0u);
    EXPECT_NE(d.message.find("derived predicates"), std::string::npos) << d.message;
}

TEST(ConditionAxioms, SmallConditionsAreSplitAsBefore) {
    // One ground action per alternative, no derived predicate: tasks without large conditions
    // ground exactly as they did.
    for (const char* stem : {"quantifiers", "conditional", "keys", "videocall", "blocks"}) {
        const auto t = testing::load_fixture(stem);
        EXPECT_FALSE(compile_condition_axioms(t.domain, t.problem)) << stem;
        const auto g = testing::ground_task(t);
        EXPECT_TRUE(g.ground.axioms.empty()) << stem;
        EXPECT_FALSE(g.ground.axiom_evaluator) << stem;
    }
}

TEST(ConditionAxioms, StaticAlternativesFoldInsteadOfMultiplying) {
    // forall over (imply (fragile ?i) (padded ?i)) with 20 items: 2^20 alternatives on paper, but
    // the static (not (fragile ?i)) is true or false once grounded. Refused with
    // planner.dnf-too-large before; now one ship action and no derived predicate.
    const auto t = testing::load_fixture("static_disjunction");
    EXPECT_FALSE(compile_condition_axioms(t.domain, t.problem));
    const auto g = testing::ground_task(t);
    EXPECT_TRUE(g.ground.axioms.empty());
    const pddl::ActionId ship = *t.domain.find_action("ship");
    std::size_t ships = 0;
    for (const GroundAction& a : g.ground.actions)
        if (a.schema == ship) {
            ++ships;
            EXPECT_EQ(a.precondition.positive.size(), 3u);  // padded i2, i7, i19
        }
    EXPECT_EQ(ships, 1u);
    const PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    EXPECT_EQ(r.plan->steps.size(), 4u);
}

// With a bound of one alternative, every disjunction, existential and universal over several
// objects becomes a derived predicate: the plans found must still be valid and as short.
class EveryConditionCompiled : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryConditionCompiled, PlansAsShortAsWithDnf) {
    const auto t = testing::load_fixture(GetParam());
    GroundingOptions split;
    GroundingOptions compiled;
    compiled.max_dnf_before_axioms = 1;
    const Result<GroundTask> a = ground(t.domain, t.problem, split);
    const Result<GroundTask> b = ground(t.domain, t.problem, compiled);
    ASSERT_TRUE(a.ok() && b.ok()) << format_diagnostics(b.diagnostics());
    SearchOptions so;
    so.algorithm = SearchAlgorithm::astar;
    const SearchResult plain = run_search(a.value(), initial_state(a.value()), a.value().goal, so);
    const SearchResult derived = run_search(b.value(), initial_state(b.value()), b.value().goal, so);
    ASSERT_EQ(plain.outcome, SearchOutcome::solved);
    ASSERT_EQ(derived.outcome, SearchOutcome::solved);
    const pddl::Plan plan = to_plan(b.value(), derived.plan);
    EXPECT_TRUE(testing::plan_is_valid(t, plan));
    EXPECT_EQ(plan.steps.size(), to_plan(a.value(), plain.plan).steps.size());
}

INSTANTIATE_TEST_SUITE_P(Fixtures, EveryConditionCompiled,
                         ::testing::Values("quantifiers", "conditional", "keys", "negative_equality",
                                           "derived_stratified", "derived_recursive", "static_disjunction"));

}  // namespace
}  // namespace optio::planner
