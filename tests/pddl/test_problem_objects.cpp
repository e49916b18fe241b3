// The :objects section, read straight into Problem::objects: typing groups, case folding,
// duplicates (with the first declaration's place), spans without a per-object file copy.
#include <gtest/gtest.h>

#include "pddl/reader.h"
#include "support.h"

using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

Domain base_domain() {
    auto domain = read_domain_file(fixture("good/domain_ok_base.pddl"));
    EXPECT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
    return std::move(domain).value();
}

const char* const GOOD = R"((define (problem objects-1)
  (:domain base)
  (:objects Hall KITCHEN - room
            R1 - robot
            spare)
  (:init (at r1 hall) (connected hall kitchen) (= (battery r1) 2) (= (total-cost) 0))
  (:goal (at r1 kitchen)))
)";

}  // namespace

TEST(ProblemObjects, TypedGroupsFoldedNamesAndUntypedTail) {
    const Domain d = base_domain();
    auto p = read_problem(GOOD, d, "objects.pddl");
    ASSERT_TRUE(p.ok()) << format_diagnostics(p.diagnostics());
    ASSERT_EQ(p->objects.size(), 5u);  // the constant 'base', then the four objects
    EXPECT_EQ(p->constant_count, 1u);
    const auto room = d.find_type("room"), robot = d.find_type("robot");
    ASSERT_TRUE(room && robot);
    EXPECT_EQ(p->objects[1].name, "hall");
    EXPECT_EQ(p->objects[2].name, "kitchen");
    EXPECT_EQ(p->objects[1].types, std::vector<TypeId>{*room});
    EXPECT_EQ(p->objects[2].types, std::vector<TypeId>{*room});
    EXPECT_EQ(p->objects[3].name, "r1");
    EXPECT_EQ(p->objects[3].types, std::vector<TypeId>{*robot});
    EXPECT_EQ(p->objects[4].name, "spare");
    EXPECT_EQ(p->objects[4].types, std::vector<TypeId>{TypeId(0)});  // untyped: object
    EXPECT_EQ(p->find_object("kitchen"), ObjectId(2));
    // Spans: line and columns of the name; the file is Problem::file (one copy, not one per object).
    EXPECT_EQ(p->file, "objects.pddl");
    EXPECT_EQ(p->objects[2].span.line, 3u);
    EXPECT_EQ(p->objects[2].span.column, 18u);
    EXPECT_EQ(p->objects[2].span.end_column, 24u);
    EXPECT_TRUE(p->objects[2].span.file.empty());
}

TEST(ProblemObjects, DuplicateNamesTheFirstDeclarationWithItsFile) {
    const Domain d = base_domain();
    const std::string path = fixture("bad/problem_warning_duplicate_object.pddl");
    auto p = read_problem_file(path, d);
    ASSERT_TRUE(p.ok()) << format_diagnostics(p.diagnostics());  // a warning: one object 'hall'
    ASSERT_EQ(p.diagnostics().size(), 1u) << format_diagnostics(p.diagnostics());
    const Diagnostic& dup = p.diagnostics().items()[0];
    EXPECT_EQ(dup.code, "pddl.duplicate-object");
    EXPECT_EQ(dup.severity, Severity::warning);
    EXPECT_EQ(dup.span.file, path);
    EXPECT_EQ(dup.span.line, 3u);
    EXPECT_EQ(dup.span.column, 26u);
    EXPECT_EQ(dup.message, "object 'hall' is declared twice: it has every type it is given");
    ASSERT_EQ(dup.notes.size(), 1u);
    EXPECT_EQ(dup.notes[0], "first declared at " + path + ":3:13");
}

TEST(ProblemObjects, ObjectNamingAConstantAndDashWithoutName) {
    const Domain d = base_domain();
    auto constant =
        read_problem("(define (problem p) (:domain base) (:objects BASE - room) (:goal (and)))", d, "c.pddl");
    ASSERT_TRUE(constant.ok()) << format_diagnostics(constant.diagnostics());
    EXPECT_EQ(constant->objects.size(), 1u);  // the constant itself
    EXPECT_EQ(constant.diagnostics().items()[0].code, "pddl.duplicate-object");
    EXPECT_EQ(constant.diagnostics().items()[0].message,
              "object 'base' repeats a constant of the domain: it is that constant");
    auto dash = read_problem("(define (problem p) (:domain base) (:objects a - room - robot) (:goal (and)))",
                             d, "d.pddl");
    ASSERT_FALSE(dash.ok());
    EXPECT_EQ(dash.diagnostics().items().back().code, "pddl.syntax");
    EXPECT_EQ(dash.diagnostics().items().back().message, "expected an object name before '-', found '-'");
    auto type =
        read_problem("(define (problem p) (:domain base) (:objects a - rooom) (:goal (and)))", d, "t.pddl");
    ASSERT_FALSE(type.ok());
    EXPECT_EQ(type.diagnostics().items()[0].code, "pddl.undeclared-type");
    ASSERT_FALSE(type.diagnostics().items()[0].notes.empty());
    EXPECT_EQ(type.diagnostics().items()[0].notes[0], "did you mean 'room'?");
}
