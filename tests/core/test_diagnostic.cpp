#include <gtest/gtest.h>

#include "core/diagnostic.h"
#include "core/result.h"

namespace optio {
namespace {

TEST(Diagnostic, FormatsLocationCodeCaretAndNotes) {
    Diagnostic d;
    d.code = "pddl.undeclared-predicate";
    d.span = {"domain.pddl", 3, 7, 3, 8};
    d.message = "undeclared predicate 'at'";
    d.source_line = "     (at ?x)";
    d.notes.push_back("did you mean 'robot-at'?");
    EXPECT_EQ(format_diagnostic(d),
              "domain.pddl:3:7: error: undeclared predicate 'at' [pddl.undeclared-predicate]\n"
              "         (at ?x)\n"
              "          ^^\n"
              "  note: did you mean 'robot-at'?\n");
}

TEST(Diagnostic, ElementStandsInForUnknownPosition) {
    Diagnostic d;
    d.code = "usecase.unknown-object";
    d.element = "state:s1";
    d.message = "unknown object 'hall9'";
    EXPECT_EQ(format_diagnostic(d), "state:s1: error: unknown object 'hall9' [usecase.unknown-object]\n");
}

TEST(Diagnostic, ListCountsSeverities) {
    DiagnosticList list;
    list.warning("w", {}, "w");
    EXPECT_FALSE(list.has_errors());
    EXPECT_TRUE(list.has_warnings());
    list.error("e", {}, "e");
    EXPECT_TRUE(list.has_errors());
    EXPECT_EQ(list.error_count(), 1u);
}

TEST(Diagnostic, LineOfFindsLinesAndStripsCarriageReturn) {
    EXPECT_EQ(line_of("a\r\nbb\nccc", 2), "bb");
    EXPECT_EQ(line_of("a\r\nbb\nccc", 1), "a");
    EXPECT_EQ(line_of("a\nbb\nccc", 3), "ccc");
    EXPECT_EQ(line_of("a", 5), "");
}

TEST(Result, ValueOrDiagnostics) {
    Result<int> good = 4;
    EXPECT_TRUE(good.ok());
    EXPECT_EQ(*good, 4);
    DiagnosticList errors;
    errors.error("x", {}, "broken");
    Result<int> bad = errors;
    EXPECT_FALSE(bad.ok());
    EXPECT_THROW((void)bad.value(), std::logic_error);
    EXPECT_EQ(bad.diagnostics().items().front().message, "broken");
}

}  // namespace
}  // namespace optio

namespace optio {
namespace {

// Regression: an error far along a long (cut) line printed a caret line as long as the column.
TEST(Diagnostic, CaretStaysWithinTheShownSourceLine) {
    Diagnostic d;
    d.code = "x";
    d.span = {"f", 1, 5000, 1, 5000};
    d.message = "m";
    d.source_line = std::string(200, 'a');
    const std::string text = format_diagnostic(d);
    const auto caret_line = text.substr(text.rfind("    ", text.find('^')));
    EXPECT_LE(caret_line.size(), 4u + 201u + 1u);
}

}  // namespace
}  // namespace optio
