// Inputs built at run time that must not crash or overflow the stack: 100,000
// nested (and (not ...)) levels, a 100 MB truncated problem, random bytes,
// and the deepest formula the reader accepts, which the writer and the
// validator must handle too.
#include <random>
#include <string>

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

const char* DOMAIN_HEAD =
    "(define (domain deep)\n"
    "  (:requirements :strips :negative-preconditions)\n"
    "  (:predicates (p) (q))\n"
    "  (:action a\n"
    "    :parameters ()\n"
    "    :precondition ";

std::string nested_and_not(std::size_t levels) {
    std::string text;
    text.reserve(levels * 12 + 16);
    for (std::size_t i = 0; i < levels; ++i) text += i % 2 == 0 ? "(and " : "(not ";
    text += "(p)";
    text.append(levels, ')');
    return text;
}

std::string domain_with_precondition(const std::string& precondition) {
    return std::string(DOMAIN_HEAD) + precondition + "\n    :effect (q)))\n";
}

}  // namespace

TEST(Robustness, HundredThousandNestedAndNotLevelsGiveALocatedDiagnostic) {
    const std::string text = domain_with_precondition(nested_and_not(100000));
    auto domain = read_domain(text, "deep.pddl");
    ASSERT_FALSE(domain.ok());
    const Diagnostic& d = domain.diagnostics().items().back();
    EXPECT_EQ(d.code, "pddl.nesting-too-deep");
    EXPECT_EQ(d.span.file, "deep.pddl");
    EXPECT_EQ(d.span.line, 6u);
    EXPECT_GT(d.span.column, 2000u);  // where the limit was crossed, not at the start
}

TEST(Robustness, HundredThousandNestedParenthesesAnywhereAreRejected) {
    const std::string opens(100000, '(');
    for (const std::string& text : {opens, "(define (domain d) " + opens, std::string(DOMAIN_HEAD) + opens}) {
        auto domain = read_domain(text, "parens.pddl");
        ASSERT_FALSE(domain.ok());
        EXPECT_TRUE(domain.diagnostics().has_errors());
        EXPECT_GT(domain.diagnostics().items().back().span.line, 0u);
    }
    // The same in a goal.
    auto base = read_domain_file(fixture("good/domain_ok_base.pddl"));
    ASSERT_TRUE(base.ok());
    const std::string problem = "(define (problem p) (:domain base) (:goal " + nested_and_not(100000) + "))";
    auto result = read_problem(problem, *base, "goal.pddl");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items().back().code, "pddl.nesting-too-deep");
}

TEST(Robustness, DeepestAcceptedFormulaSurvivesWriterAndValidator) {
    // 500 levels: below the reader's limit, so writer and validator recursion must cope.
    const std::string text = domain_with_precondition(nested_and_not(500));
    auto domain = read_domain(text, "deep.pddl");
    ASSERT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
    const std::string written = write_domain(*domain);
    auto again = read_domain(written, "written.pddl");
    ASSERT_TRUE(again.ok()) << format_diagnostics(again.diagnostics());
    EXPECT_TRUE(same(*domain, *again));
    EXPECT_EQ(written, write_domain(*again));
    auto problem = read_problem("(define (problem p) (:domain deep) (:init (p)) (:goal (q)))", *domain);
    ASSERT_TRUE(problem.ok()) << format_diagnostics(problem.diagnostics());
    auto plan = read_plan("(a)\n", *domain, *problem);
    ASSERT_TRUE(plan.ok());
    // 500 levels alternate and/not: 250 negations of (p) cancel out, so (p) must hold.
    EXPECT_TRUE(validate_plan(*domain, *problem, *plan).valid);
}

TEST(Robustness, HundredMegabyteTruncatedProblemGivesTheLastLine) {
    auto domain = read_domain_file(fixture("good/domain_ok_base.pddl"));
    ASSERT_TRUE(domain.ok());
    std::string text = "(define (problem big) (:domain base)\n(:objects\n";
    const int rooms = 2000;
    for (int i = 0; i < rooms; ++i) text += " room" + std::to_string(i);
    text += " - room)\n(:init\n";
    std::uint32_t lines = 4;
    while (text.size() < 100u * 1000u * 1000u) {
        for (int i = 0; i < rooms && text.size() < 100u * 1000u * 1000u; ++i) {
            text += "(connected room" + std::to_string(i) + " room" + std::to_string((i * 7 + 1) % rooms) +
                    ") (clean room" + std::to_string(i) + ")\n";
            ++lines;
        }
    }
    // Truncated: no closing of :init, no goal.
    auto problem = read_problem(text, *domain, "big.pddl");
    ASSERT_FALSE(problem.ok());
    const Diagnostic& d = problem.diagnostics().items().back();
    EXPECT_EQ(d.code, "pddl.unexpected-end");
    EXPECT_EQ(d.span.line, lines + 1);  // the end of file, after the last newline
    ASSERT_FALSE(d.notes.empty());
    EXPECT_NE(d.notes[0].find("line 4"), std::string::npos) << d.notes[0];  // the unclosed (:init
}

TEST(Robustness, RandomBytesNeverCrashAndAreLocated) {
    std::mt19937 random(12345);
    for (int round = 0; round < 200; ++round) {
        std::string text(static_cast<std::size_t>(random() % 4096), '\0');
        for (char& c : text) c = static_cast<char>(random() % 256);
        if (round % 2 == 0) text = "(define (domain x) " + text;  // get past the first token sometimes
        auto domain = read_domain(text, "random.pddl");
        ASSERT_FALSE(domain.ok());
        const Diagnostic& d = domain.diagnostics().items().back();
        EXPECT_GT(d.span.line, 0u) << d.message;
        EXPECT_EQ(d.span.file, "random.pddl");
    }
}

TEST(Robustness, MissingFileIsADiagnosticNotAnException) {
    auto domain = read_domain_file("/nonexistent/domain.pddl");
    ASSERT_FALSE(domain.ok());
    EXPECT_EQ(domain.diagnostics().items()[0].code, "pddl.file-not-readable");
}
