// Derived predicates (':derived', PDDL 2.2): read, checked, written back and
// evaluated by the validator in every state (tests/pddl/good/*_derived*).
#include <gtest/gtest.h>

#include "pddl/plan.h"
#include "pddl/reader.h"
#include "pddl/validator.h"
#include "pddl/writer.h"
#include "support.h"

using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

struct Task {
    Domain domain;
    Problem problem;
};

Task lights() {
    auto d = read_domain_file(fixture("good/domain_ok_derived.pddl"));
    EXPECT_TRUE(d.ok()) << format_diagnostics(d.diagnostics());
    Task t{std::move(d).value(), {}};
    auto p = read_problem_file(fixture("good/problem_ok_derived.pddl"), t.domain);
    EXPECT_TRUE(p.ok()) << format_diagnostics(p.diagnostics());
    t.problem = std::move(p).value();
    return t;
}

ValidationReport validate_text(const Task& t, const std::string& text) {
    auto plan = read_plan(text, t.domain, t.problem, "plan");
    EXPECT_TRUE(plan.ok()) << format_diagnostics(plan.diagnostics());
    return validate_plan(t.domain, t.problem, *plan);
}

}  // namespace

TEST(Derived, AxiomsAreReadWithTheirStrata) {
    const Task t = lights();
    ASSERT_EQ(t.domain.axioms.size(), 4u);
    EXPECT_TRUE(t.domain.requirements.has(Requirement::derived_predicates));
    EXPECT_TRUE(t.domain.is_derived(*t.domain.find_predicate("lit")));
    EXPECT_FALSE(t.domain.is_derived(*t.domain.find_predicate("on")));
    // lit (twice, a positive recursion) in stratum 0; dark and all-lit use it negatively.
    EXPECT_EQ(axiom_strata(t.domain), (std::vector<std::size_t>{0, 0, 1, 1}));
    EXPECT_EQ(t.domain.axioms[3].actions_before, 1u);  // declared after the action
}

TEST(Derived, TheWriterKeepsTheAxiomsWhereTheyWere) {
    const Task t = lights();
    const std::string text = write_domain(t.domain);
    auto again = read_domain(text, "written.pddl");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics()) << text;
    EXPECT_TRUE(same(t.domain, *again)) << text;
    EXPECT_EQ(write_domain(*again), text);
}

TEST(Derived, TheValidatorEvaluatesThemInEveryState) {
    const Task t = lights();
    const ValidationReport good = validate_text(t, slurp(fixture("good/plan_ok_derived.plan")));
    EXPECT_TRUE(good.valid) << good.reason;
    // After (switch a), b is lit through the door: (dark b) is false.
    const ValidationReport bad = validate_text(t, "(switch a)\n(switch b)\n");
    EXPECT_FALSE(bad.valid);
    ASSERT_TRUE(bad.failed_step);
    EXPECT_EQ(*bad.failed_step, 1u);
    EXPECT_EQ(bad.reason, "(dark b)");
    // c and d stay dark: the goal (all-lit) is not reached.
    const ValidationReport short_plan = validate_text(t, "(switch a)\n");
    EXPECT_FALSE(short_plan.valid);
    EXPECT_EQ(short_plan.reason, "(all-lit)");
}

TEST(Derived, ADerivedPredicateInInitIsAnError) {
    const Task t = lights();
    auto p = read_problem(
        "(define (problem x) (:domain lights) (:objects a - room) (:init (lit a)) (:goal (and)))", t.domain,
        "p.pddl");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.diagnostics().items().front().code, "pddl.derived-in-init");
    EXPECT_EQ(p.diagnostics().items().front().span.column, 66u);
}

TEST(Derived, DomainAxiomsIsTheOldNameOfTheRequirement) {
    auto d = read_domain(
        "(define (domain x) (:requirements :strips :domain-axioms) (:predicates (p) (q))"
        " (:derived (p) (q)) (:action a :parameters () :precondition () :effect (q)))",
        "d.pddl");
    ASSERT_TRUE(d.ok()) << format_diagnostics(d.diagnostics());
    EXPECT_TRUE(d->requirements.has(Requirement::derived_predicates));
    EXPECT_NE(write_domain(*d).find("(:requirements :strips :derived-predicates)"), std::string::npos);
}

// Found by the pddl_reader fuzzer: an axiom whose condition names an undeclared
// predicate crashed the stratification (fuzz/regressions/pddl_reader/crash-e6e1b46e...).
TEST(Derived, AnUndeclaredPredicateInAnAxiomIsReportedNotACrash) {
    auto d = read_domain(
        "(define (domain lights) (:requirements :derived-predicates)\n"
        "  (:predicates (on ?r) (lit ?r))\n"
        "  (:derived (lit ?r) (exists (?s) (and (door ?s ?r) (lit ?s)))))\n",
        "lights.pddl");
    ASSERT_FALSE(d.ok());
    bool named = false;
    for (const auto& diagnostic : d.diagnostics()) {
        named = named || diagnostic.message.find("door") != std::string::npos;
        EXPECT_NE(diagnostic.code, "pddl.unstratified-axioms") << format_diagnostic(diagnostic);
    }
    EXPECT_TRUE(named) << format_diagnostics(d.diagnostics());
}
