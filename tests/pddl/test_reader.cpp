// Semantics of the reader on the feature fixtures (tests/pddl/good/).
#include <gtest/gtest.h>

#include "pddl/reader.h"
#include "pddl/writer.h"
#include "support.h"

using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

Domain adl_domain() {
    auto domain = read_domain_file(fixture("good/domain_ok_adl.pddl"));
    EXPECT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
    EXPECT_TRUE(domain.diagnostics().empty()) << format_diagnostics(domain.diagnostics());
    return std::move(domain).value();
}

}  // namespace

TEST(Reader, ObjectIsTheRootTypeAndNamesAreCaseFolded) {
    const Domain d = adl_domain();
    EXPECT_EQ(d.name, "social-robot");
    ASSERT_GE(d.types.size(), 2u);
    EXPECT_EQ(d.types[0].name, "object");
    EXPECT_TRUE(d.types[0].parents.empty());
    const auto hall = d.find_type("hall");
    const auto point = d.find_type("point");
    ASSERT_TRUE(hall && point);
    EXPECT_TRUE(d.is_subtype(*hall, *point));
    EXPECT_TRUE(d.is_subtype(*hall, TypeId(0)));
    EXPECT_FALSE(d.is_subtype(*point, *hall));
    EXPECT_TRUE(d.find_action("move").has_value());  // declared as MOVE
    ASSERT_EQ(d.constants.size(), 1u);
    EXPECT_EQ(d.constants[0].name, "charging_base");
}

TEST(Reader, EitherTypesAndRequirementUmbrellas) {
    const Domain d = adl_domain();
    const Predicate& in_hall = d.predicate(*d.find_predicate("in-hall"));
    ASSERT_EQ(in_hall.parameters[0].types.size(), 2u);
    EXPECT_EQ(d.type(in_hall.parameters[0].types[1]).name, "person");
    EXPECT_TRUE(d.requirements.allows(Requirement::conditional_effects));      // via :adl
    EXPECT_TRUE(d.requirements.allows(Requirement::universal_preconditions));  // via :adl
    EXPECT_TRUE(d.requirements.allows(Requirement::numeric_fluents));          // via :fluents
}

TEST(Reader, EqualityOfTermsAndNumericComparisonAreDistinguished) {
    const Domain d = adl_domain();
    const Action& move = d.action(*d.find_action("move"));
    const ConditionNode& pre = d.formulas.at(move.precondition);
    ASSERT_EQ(pre.kind, ConditionKind::conjunction);
    ASSERT_EQ(pre.children.size(), 4u);
    const ConditionNode& not_equal = d.formulas.at(pre.children[1]);
    ASSERT_EQ(not_equal.kind, ConditionKind::negation);
    EXPECT_EQ(d.formulas.at(not_equal.children[0]).kind, ConditionKind::equality);
    const ConditionNode& compare = d.formulas.at(pre.children[3]);
    EXPECT_EQ(compare.kind, ConditionKind::compare);
    EXPECT_EQ(compare.comparator, Comparator::greater_equal);
    EXPECT_EQ(d.formulas.at(compare.rhs).kind, ExpressionKind::multiply);
}

TEST(Reader, TotalCostIsAnOrdinaryFunctionAndIncreaseTakesAnExpression) {
    const Domain d = adl_domain();
    const auto cost = d.find_function("total-cost");
    ASSERT_TRUE(cost.has_value());
    EXPECT_TRUE(d.function(*cost).parameters.empty());
    const Action& move = d.action(*d.find_action("move"));
    const EffectNode& effect = d.formulas.at(move.effect);
    const EffectNode& increase = d.formulas.at(effect.children.back());
    EXPECT_EQ(increase.kind, EffectKind::increase);
    EXPECT_EQ(increase.function, *cost);
    const ExpressionNode& value = d.formulas.at(increase.value);
    EXPECT_EQ(value.kind, ExpressionKind::fluent);
    EXPECT_EQ(d.function(value.function).name, "distance");
}

TEST(Reader, QuantifiedVariablesAreNumberedAfterTheParameters) {
    const Domain d = adl_domain();
    const Action& announce = d.action(*d.find_action("announce"));
    EXPECT_EQ(announce.parameter_count, 1u);
    ASSERT_EQ(announce.variables.size(), 2u);
    EXPECT_EQ(announce.variables[1].name, "?x");
    const EffectNode& forall = d.formulas.at(d.formulas.at(announce.effect).children[1]);
    ASSERT_EQ(forall.kind, EffectKind::forall);
    EXPECT_EQ(forall.bound, std::vector<VariableId>{VariableId(1)});
    EXPECT_EQ(d.formulas.at(forall.children[0]).kind, EffectKind::when);
}

TEST(Reader, ProblemObjectsStartWithTheDomainConstants) {
    const Domain d = adl_domain();
    auto p = read_problem_file(fixture("good/problem_ok_adl.pddl"), d);
    ASSERT_TRUE(p.ok()) << format_diagnostics(p.diagnostics());
    EXPECT_TRUE(p.diagnostics().empty()) << format_diagnostics(p.diagnostics());
    EXPECT_EQ(p->constant_count, 1u);
    EXPECT_EQ(p->objects[0].name, "charging_base");
    EXPECT_EQ(p->find_object("charging_base"), ObjectId(0));
    EXPECT_EQ(p->objects.size(), 5u);
    EXPECT_EQ(p->init.size(), 3u);
    EXPECT_EQ(p->init_fluents.size(), 10u);
    double bob = 0;
    for (const auto& f : p->init_fluents)
        if (d.function(f.function).name == "calls" && p->object(f.args[0]).name == "bob") bob = f.value;
    EXPECT_EQ(bob, -2.5);  // negative numbers
    ASSERT_TRUE(p->metric.has_value());
    EXPECT_TRUE(p->metric->minimize);
    EXPECT_EQ(p->goal_variables.size(), 1u);
    EXPECT_EQ(p->init[0].span.line, 5u);  // initial facts keep their line (file is Problem::file)
}

TEST(Reader, FeatureFixturesRoundTrip) {
    const Domain d = adl_domain();
    auto p = read_problem_file(fixture("good/problem_ok_adl.pddl"), d);
    ASSERT_TRUE(p.ok());
    const std::string dt = write_domain(d);
    auto d2 = read_domain(dt, "written-domain");
    ASSERT_TRUE(d2.ok()) << format_diagnostics(d2.diagnostics()) << dt;
    EXPECT_TRUE(same(d, *d2));
    EXPECT_EQ(dt, write_domain(*d2));
    const std::string pt = write_problem(*p, d);
    auto p2 = read_problem(pt, *d2, "written-problem");
    ASSERT_TRUE(p2.ok()) << format_diagnostics(p2.diagnostics()) << pt;
    EXPECT_TRUE(same(*p, *p2));
    EXPECT_EQ(pt, write_problem(*p2, *d2));
}

TEST(Reader, SeveralErrorsAreReportedInOneRun) {
    const std::string text =
        "(define (domain d) (:predicates (p ?x)) (:action a :parameters (?x) :precondition (and (q ?x) (p "
        "?y))"
        " :effect (p ?x ?x)))";
    auto d = read_domain(text, "many.pddl");
    ASSERT_FALSE(d.ok());
    std::vector<std::string> codes;
    for (const auto& diagnostic : d.diagnostics()) codes.push_back(diagnostic.code);
    EXPECT_EQ(codes, (std::vector<std::string>{"pddl.undeclared-predicate", "pddl.free-variable",
                                               "pddl.wrong-arity"}));
}

TEST(Reader, RequirementUsedButNotDeclaredIsAWarningNotAnError) {
    auto d = read_domain(
        "(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (not (p)) :effect "
        "(p)))",
        "warn.pddl");
    ASSERT_TRUE(d.ok());
    ASSERT_EQ(d.diagnostics().size(), 1u);
    EXPECT_EQ(d.diagnostics().items()[0].severity, Severity::warning);
    EXPECT_EQ(d.diagnostics().items()[0].code, "pddl.requirement-not-declared");
    EXPECT_NE(d.diagnostics().items()[0].message.find(":negative-preconditions"), std::string::npos);
}
