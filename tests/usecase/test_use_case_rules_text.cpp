// A use case's rules keep their text through read and write: the writer
// prints each rules block as it was read (comments, blank lines, continuation
// indentation) while its rule set is unchanged, and prints the set afresh once
// code has changed it. The block is re-indented to the writer's two spaces per
// level and stays a block scalar that reads back to the same text.
#include <string>

#include <gtest/gtest.h>

#include "rules/writer.h"
#include "rules_texts.h"
#include "usecase/reader.h"
#include "usecase/writer.h"

namespace optio::usecase {
namespace {

using optio::testing::COMMENTED_HIGH_TO_LOW;
using optio::testing::COMMENTED_LOW_TO_HIGH;
using optio::testing::indented;

// Indented by six in the file (the writer indents by four).
const std::string kCommentedRules =
    optio::testing::use_case_with_rules(COMMENTED_HIGH_TO_LOW, COMMENTED_LOW_TO_HIGH);

UseCase read_ok(const std::string& text) {
    auto read = read_use_case(text, "rules.yaml");
    EXPECT_TRUE(read.ok() && !read.diagnostics().has_errors()) << format_diagnostics(read.diagnostics());
    return read.ok() ? read.value() : UseCase{};
}

TEST(UseCaseRulesText, UnchangedRulesKeepTheBytesOfTheirBlock) {
    const UseCase read = read_ok(kCommentedRules);
    EXPECT_EQ(read.rules.high_to_low.high_to_low.size(), 3u);
    EXPECT_EQ(read.rules.high_to_low_text.source, COMMENTED_HIGH_TO_LOW);
    const std::string written = write_use_case(read);
    EXPECT_NE(written.find("rules:\n  high_to_low: |\n" + indented(COMMENTED_HIGH_TO_LOW, 4) +
                           "  low_to_high: |\n" + indented(COMMENTED_LOW_TO_HIGH, 4)),
              std::string::npos)
        << written;
    // It reads back to the same text and the same rules, and writes the same bytes again.
    const UseCase again = read_ok(written);
    EXPECT_EQ(again.rules.high_to_low_text.source, COMMENTED_HIGH_TO_LOW);
    EXPECT_EQ(again.rules.low_to_high_text.source, COMMENTED_LOW_TO_HIGH);
    EXPECT_EQ(again.rules.high_to_low, read.rules.high_to_low);
    EXPECT_EQ(again.rules.low_to_high, read.rules.low_to_high);
    EXPECT_EQ(write_use_case(again), written);
}

TEST(UseCaseRulesText, ChangedRuleSetIsWrittenAfresh) {
    UseCase use_case = read_ok(kCommentedRules);
    use_case.rules.high_to_low.high_to_low[1].lows.pop_back();  // the studio dropped move($point2)
    const std::string written = write_use_case(use_case);
    EXPECT_EQ(written.find("# Figure 11"), std::string::npos) << written;
    EXPECT_NE(written.find(indented(rules::write_rules(use_case.rules.high_to_low), 4)), std::string::npos)
        << written;
    // The unchanged block keeps its text.
    EXPECT_NE(written.find(indented(COMMENTED_LOW_TO_HIGH, 4)), std::string::npos) << written;
    const UseCase again = read_ok(written);
    EXPECT_EQ(again.rules.high_to_low, use_case.rules.high_to_low);
}

TEST(UseCaseRulesText, RulesBuiltInMemoryAreWrittenCanonically) {
    UseCase use_case = read_ok(kCommentedRules);
    use_case.rules.high_to_low_text = {};
    const std::string written = write_use_case(use_case);
    EXPECT_NE(
        written.find("  high_to_low: |\n" + indented(rules::write_rules(use_case.rules.high_to_low), 4)),
        std::string::npos)
        << written;
}

TEST(UseCaseRulesText, EmptiedRuleSetDropsItsBlock) {
    UseCase use_case = read_ok(kCommentedRules);
    use_case.rules.low_to_high.low_to_high.clear();
    const std::string written = write_use_case(use_case);
    EXPECT_EQ(written.find("low_to_high"), std::string::npos) << written;
    EXPECT_EQ(written.find("# Figure 8"), std::string::npos) << written;
}

TEST(UseCaseRulesText, BlockOfCommentsOnlyIsKept) {
    const UseCase read = read_ok("name: a\nrobot: clarc\nrules:\n  low_to_high: |\n    # none yet\n");
    const std::string written = write_use_case(read);
    EXPECT_NE(written.find("rules:\n  low_to_high: |\n    # none yet\n"), std::string::npos) << written;
}

// A first line more indented than the rest, or a first line of spaces only,
// would set YAML's indentation: the block names it ("|2") and reads back.
TEST(UseCaseRulesText, IndentedFirstLineReadsBack) {
    for (const std::string& source :
         {std::string("  # indented comment\nHigh: say_menu(point)\nLows: say(\"menu\")\n"),
          std::string("   \nHigh: say_menu(point)\nLows: say(\"menu\")\n")}) {
        UseCase use_case = read_ok(
            "name: a\nrobot: clarc\nrules:\n  high_to_low: |\n    High: say_menu(point)\n"
            "    Lows: say(\"menu\")\n");
        use_case.rules.high_to_low_text.source = source;  // as if read from a file that held it
        const std::string written = write_use_case(use_case);
        EXPECT_NE(written.find("  high_to_low: |2\n"), std::string::npos) << written;
        const UseCase again = read_ok(written);
        EXPECT_EQ(again.rules.high_to_low_text.source, source) << written;
    }
}

TEST(UseCaseRulesText, TrailingEmptyLinesAreKept) {
    const std::string text =
        "name: a\nrobot: clarc\nrules:\n  high_to_low: |+\n    High: say_menu(point)\n"
        "    Lows: say(\"menu\")\n\n\n";
    const UseCase read = read_ok(text);
    EXPECT_EQ(read.rules.high_to_low_text.source, "High: say_menu(point)\nLows: say(\"menu\")\n\n\n");
    const std::string written = write_use_case(read);
    EXPECT_NE(written.find("  high_to_low: |+\n"), std::string::npos) << written;
    EXPECT_EQ(read_ok(written).rules.high_to_low_text.source, read.rules.high_to_low_text.source) << written;
}

}  // namespace
}  // namespace optio::usecase
