// PDDL as the IPC files write it: looseness that Fast Downward and Metric-FF
// accept is read with a warning, never refused (tests/pddl/good/*_ok_* fixtures;
// each fixture's header says how the reference planners read it).
#include <algorithm>

#include <gtest/gtest.h>

#include "pddl/reader.h"
#include "pddl/writer.h"
#include "support.h"

using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

bool has_warning(const DiagnosticList& list, const std::string& code) {
    return std::any_of(list.begin(), list.end(), [&](const Diagnostic& d) {
        return d.code == code && d.severity == Severity::warning;
    });
}

Domain two_parents() {
    auto d = read_domain_file(fixture("good/domain_ok_type_two_parents.pddl"));
    EXPECT_TRUE(d.ok()) << format_diagnostics(d.diagnostics());
    EXPECT_TRUE(has_warning(d.diagnostics(), "pddl.in-package"));
    EXPECT_TRUE(has_warning(d.diagnostics(), "pddl.multiple-supertypes"));
    EXPECT_TRUE(has_warning(d.diagnostics(), "pddl.duplicate-type"));
    return std::move(d).value();
}

}  // namespace

TEST(WildInputs, ATypeUnderTwoParentsIsASubtypeOfEach) {
    const Domain d = two_parents();
    const auto area = d.find_type("area"), place = d.find_type("place"), zone = d.find_type("zone"),
               robot = d.find_type("robot");
    ASSERT_TRUE(area && place && zone && robot);
    EXPECT_EQ(d.type(*area).parents, (std::vector<TypeId>{*place, *zone}));  // the repeat adds nothing
    EXPECT_TRUE(d.is_subtype(*area, *place));
    EXPECT_TRUE(d.is_subtype(*area, *zone));
    EXPECT_TRUE(d.is_subtype(*area, TypeId(0)));
    EXPECT_FALSE(d.is_subtype(*place, *zone));
    EXPECT_FALSE(d.is_subtype(*area, *robot));
}

TEST(WildInputs, TheWriterKeepsEveryParentAcrossARoundTrip) {
    const Domain d = two_parents();
    const std::string text = write_domain(d);
    auto again = read_domain(text, "written.pddl");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics()) << text;
    EXPECT_TRUE(same(d.types, again->types));
    EXPECT_EQ(write_domain(*again), text);
}

TEST(WildInputs, AnObjectListedUnderSeveralTypesHasAllOfThem) {
    const Domain d = two_parents();
    auto p = read_problem_file(fixture("good/problem_ok_object_several_types.pddl"), d);
    ASSERT_TRUE(p.ok()) << format_diagnostics(p.diagnostics());
    EXPECT_TRUE(has_warning(p.diagnostics(), "pddl.duplicate-object"));
    EXPECT_TRUE(has_warning(p.diagnostics(), "pddl.negative-init"));
    const auto p11 = p->find_object("p11");
    ASSERT_TRUE(p11);
    EXPECT_EQ(p->object(*p11).types, (std::vector<TypeId>{*d.find_type("area"), *d.find_type("zone")}));
    // The repeated constant stays one object, the constant itself.
    EXPECT_EQ(
        std::count_if(p->objects.begin(), p->objects.end(), [](const Object& o) { return o.name == "dock"; }),
        1);
    EXPECT_EQ(*p->find_object("dock"), ObjectId(0));
    const auto r2 = p->find_object("r2");
    EXPECT_EQ(p->object(*r2).types, (std::vector<TypeId>{*d.find_type("robot"), *d.find_type("area")}));
    // Negative literals are dropped: three positive facts remain.
    EXPECT_EQ(p->init.size(), 3u);
}

TEST(WildInputs, NegativeInitLiteralsAreCheckedBeforeTheyAreDropped) {
    const Domain d = two_parents();
    auto p = read_problem(
        "(define (problem x) (:domain two-parents) (:objects r - robot) (:init (not (lit r))) (:goal (and)))",
        d, "p.pddl");
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.diagnostics().items().back().code, "pddl.type-mismatch");
}

TEST(WildInputs, AnAtomBothListedAndNegatedInInitIsAnError) {
    const Domain d = two_parents();
    auto p = read_problem(
        "(define (problem x) (:domain two-parents) (:objects r - robot)\n"
        "  (:init (not (at r dock)) (at r dock)) (:goal (and)))",
        d, "p.pddl");
    ASSERT_FALSE(p.ok());
    const Diagnostic& d2 = p.diagnostics().items().back();
    EXPECT_EQ(d2.code, "pddl.contradictory-init");
    EXPECT_EQ(d2.span.line, 2u);
    EXPECT_EQ(d2.span.column, 16u);  // the negated atom
    EXPECT_EQ(d2.message, "atom (at r dock) is both listed and negated in :init");
    ASSERT_EQ(d2.notes.size(), 1u);
    EXPECT_EQ(d2.notes[0], "listed at p.pddl:2:28");
}

TEST(WildInputs, VarsOfPddl12AreFurtherParameters) {
    auto d = read_domain_file(fixture("good/domain_ok_vars.pddl"));
    ASSERT_TRUE(d.ok()) << format_diagnostics(d.diagnostics());
    EXPECT_TRUE(has_warning(d.diagnostics(), "pddl.vars"));
    const Action& carry = d->action(*d->find_action("carry"));
    EXPECT_EQ(carry.parameter_count, 3u);
    EXPECT_EQ(carry.variables[1].name, "?from");
}

TEST(WildInputs, DerivedPredicateRequirementsAreAcceptedWhenNoAxiomAppears) {
    for (const char* flag : {":derived-predicates", ":domain-axioms"}) {
        auto d =
            read_domain(std::string("(define (domain x) (:requirements :strips ") + flag +
                            ") (:predicates (p)) (:action a :parameters () :precondition () :effect (p)))",
                        "d.pddl");
        EXPECT_TRUE(d.ok()) << flag << format_diagnostics(d.diagnostics());
    }
}
