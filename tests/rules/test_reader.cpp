// The rule reader on the paper's figures, the documented superset and
// located syntax errors.
#include <gtest/gtest.h>

#include "fixtures.h"
#include "rules/reader.h"
#include "rules/writer.h"

namespace optio::rules {
namespace {

using testing::fixture;
using testing::slurp;

RuleSet read_ok(const std::string& name) {
    auto result = read_rules_file(fixture(name));
    EXPECT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    return result.ok() ? result.value() : RuleSet{};
}

TEST(RulesReader, Figure11AsPrintedInThePaper) {
    RuleSet rules = read_ok("figure11_paper.rules");
    ASSERT_EQ(rules.high_to_low.size(), 4u);
    EXPECT_TRUE(rules.low_to_high.empty());

    const HighToLowRule& plain = rules.high_to_low[0];
    EXPECT_EQ(plain.action, "move");
    EXPECT_EQ(plain.parameters, (std::vector<std::string>{"point1", "point2"}));
    EXPECT_TRUE(plain.conditions.empty());
    ASSERT_EQ(plain.lows.size(), 2u);
    EXPECT_EQ(plain.lows[0].name, "print");
    ASSERT_EQ(plain.lows[0].args.size(), 1u);
    const Expression& built = plain.lows[0].args[0];
    ASSERT_EQ(built.terms.size(), 2u);
    EXPECT_EQ(built.terms[0].kind, Term::Kind::literal);
    EXPECT_EQ(built.terms[0].literal.text, "MOVE TO ");
    EXPECT_TRUE(built.terms[0].literal.quoted);
    EXPECT_EQ(built.terms[1].kind, Term::Kind::parameter);
    EXPECT_EQ(built.terms[1].parameter.name, "point2");
    EXPECT_EQ(built.terms[1].parameter.sigil, '$');
    EXPECT_EQ(plain.lows[1].name, "move");

    const HighToLowRule& base = rules.high_to_low[1];
    ASSERT_EQ(base.conditions.size(), 1u);
    EXPECT_EQ(base.conditions[0].parameter.name, "point2");
    EXPECT_FALSE(base.conditions[0].negated);
    EXPECT_EQ(base.conditions[0].value.text, "charging_base");
    ASSERT_EQ(base.lows.size(), 3u);
    EXPECT_EQ(base.lows[1].name, "say");
    EXPECT_EQ(base.lows[1].args[0].terms[0].literal.text, "rest");

    EXPECT_EQ(rules.high_to_low[2].action, "say_menu");
    EXPECT_EQ(rules.high_to_low[3].action, "play_sound");
    ASSERT_EQ(rules.high_to_low[3].lows.size(), 2u);
    EXPECT_EQ(rules.high_to_low[3].lows[1].name, "playSound");
    EXPECT_TRUE(rules.high_to_low[3].lows[1].args.empty());
}

TEST(RulesReader, SpansPointAtTheSource) {
    RuleSet rules = read_ok("figure11_paper.rules");
    EXPECT_EQ(rules.high_to_low[1].span.to_string(), fixture("figure11_paper.rules") + ":4:1");
    EXPECT_EQ(rules.high_to_low[1].conditions[0].span.line, 4u);
    EXPECT_EQ(rules.high_to_low[1].conditions[0].span.column, 29u);
    EXPECT_EQ(rules.high_to_low[1].lows[1].span.line, 6u);
    EXPECT_EQ(rules.high_to_low[1].lows[1].span.column, 9u);
}

TEST(RulesReader, Figure7QuestionMarkParameters) {
    RuleSet rules = read_ok("figure7_paper.rules");
    ASSERT_EQ(rules.high_to_low.size(), 1u);
    const HighToLowRule& say = rules.high_to_low[0];
    EXPECT_EQ(say.action, "SAY");
    EXPECT_EQ(say.parameters, (std::vector<std::string>{"speech"}));
    ASSERT_EQ(say.lows.size(), 3u);
    EXPECT_EQ(say.lows[0].name, "play_sound");
    EXPECT_EQ(say.lows[1].args[0].terms[0].parameter.sigil, '?');
    EXPECT_EQ(say.lows[1].args[0].terms[0].parameter.name, "speech");
    EXPECT_EQ(
        write_rules(rules),
        "High: SAY(speech)\nLows: play_sound()\n        show_subtitles(?speech)\n        say(?speech)\n");
}

TEST(RulesReader, Figure8LowToHigh) {
    RuleSet rules = read_ok("figure8_paper.rules");
    ASSERT_EQ(rules.low_to_high.size(), 1u);
    const LowToHighRule& rule = rules.low_to_high[0];
    ASSERT_EQ(rule.conditions.size(), 1u);
    EXPECT_EQ(rule.conditions[0].variable.name, "call_cancelled");
    EXPECT_EQ(rule.conditions[0].comparison, Comparison::is);
    EXPECT_EQ(rule.conditions[0].value.text, "true");
    ASSERT_EQ(rule.effects.size(), 1u);
    const Effect& add = rule.effects[0];
    EXPECT_EQ(add.kind, EffectKind::add);
    EXPECT_EQ(add.name, "call_cancelled");
    ASSERT_EQ(add.args.size(), 1u);
    EXPECT_EQ(add.args[0].kind, Argument::Kind::parameter);
    EXPECT_EQ(add.args[0].parameter.name, "patient");
    ASSERT_TRUE(add.target.has_value());
    EXPECT_EQ(*add.target, Target::state);
    EXPECT_EQ(write_rules(rules),
              "If: $call_cancelled is true\n        add(call_cancelled $patient, state_pddl)\n");
}

TEST(RulesReader, DocumentedSuperset) {
    RuleSet rules = read_ok("rules_ok_superset.rules");
    ASSERT_EQ(rules.high_to_low.size(), 3u);
    ASSERT_EQ(rules.low_to_high.size(), 5u);
    const HighToLowRule& greet = rules.high_to_low[0];
    ASSERT_EQ(greet.conditions.size(), 1u);
    EXPECT_TRUE(greet.conditions[0].negated);
    EXPECT_EQ(greet.lows[0].args[0].terms[0].literal.text, "wave");
    EXPECT_FALSE(greet.lows[0].args[0].terms[0].literal.quoted);
    EXPECT_EQ(greet.lows[2].args[0].terms.size(), 3u);
    EXPECT_TRUE(rules.high_to_low[1].lows.empty());
    EXPECT_EQ(rules.high_to_low[2].conditions.size(), 2u);
    EXPECT_EQ(rules.high_to_low[2].lows.size(), 3u);  // layout is free

    EXPECT_EQ(rules.low_to_high[0].conditions[0].comparison, Comparison::less);
    const Effect& set = rules.low_to_high[0].effects[1];
    EXPECT_EQ(set.kind, EffectKind::set);
    ASSERT_TRUE(set.value.has_value());
    EXPECT_EQ(set.value->parameter.name, "battery_level");
    EXPECT_EQ(rules.low_to_high[1].conditions[0].comparison, Comparison::greater_equal);
    EXPECT_EQ(rules.low_to_high[2].conditions.size(), 2u);
    EXPECT_EQ(rules.low_to_high[3].effects[0].kind, EffectKind::decrease);
    EXPECT_EQ(rules.low_to_high[3].effects[2].target, Target::goal);
    EXPECT_EQ(rules.low_to_high[4].conditions[0].comparison, Comparison::not_equal);
    EXPECT_EQ(rules.low_to_high[4].effects[0].kind, EffectKind::del);  // `delete` is an alias
}

TEST(RulesReader, CrlfLineEndsAndByteOrderMark) {
    std::string text = "\xEF\xBB\xBF" + slurp(fixture("figure11_golden.rules"));
    std::string crlf;
    for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    auto result = read_rules(crlf, "crlf.rules");
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_EQ(write_rules(result.value()), slurp(fixture("figure11_golden.rules")));
    EXPECT_EQ(result->high_to_low[1].span.line, 4u);
    EXPECT_EQ(result->high_to_low[1].span.column, 1u);
}

TEST(RulesReader, EmptyAndCommentOnlyInputsAreEmptyRuleSets) {
    auto empty = read_rules("", "empty.rules");
    ASSERT_TRUE(empty.ok());
    EXPECT_TRUE(empty->high_to_low.empty());
    auto comments = read_rules("# nothing yet\n   # really\n", "c.rules");
    ASSERT_TRUE(comments.ok());
    EXPECT_TRUE(comments->low_to_high.empty());
}

TEST(RulesReader, StringEscapes) {
    auto result = read_rules(R"(High: a()
Lows: print("say \"hi\"\\\n\t"))",
                             "e.rules");
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    EXPECT_EQ(result->high_to_low[0].lows[0].args[0].terms[0].literal.text, "say \"hi\"\\\n\t");
    auto bad = read_rules("High: a()\nLows: print(\"\\q\")\n", "e.rules");
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.diagnostics().items()[0].code, "rules.bad-escape");
    EXPECT_EQ(bad.diagnostics().items()[0].span.to_string(), "e.rules:2:14");
}

// The bad-input corpus of the reader: every case names its expected code and location.
using testing::BadCase;

class RulesReaderBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(RulesReaderBadInput, GivesLocatedDiagnostic) {
    const BadCase& c = GetParam();
    auto result = read_rules_file(fixture(c.file));
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.diagnostics().size(), 1u);
    const Diagnostic& d = result.diagnostics().items()[0];
    testing::expect_located(d, c);
    EXPECT_FALSE(d.source_line.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Corpus, RulesReaderBadInput,
    ::testing::Values(
        BadCase{"rules_error_unterminated_string.rules", "rules.unterminated-string", 2, 13,
                "missing closing"},
        BadCase{"rules_error_unknown_parameter.rules", "rules.unknown-parameter", 2, 26,
                "'$poin2' is not a parameter of 'move'"},
        BadCase{"rules_error_missing_lows.rules", "rules.syntax", 2, 7, "'Lows:'"},
        BadCase{"rules_error_unknown_effect.rules", "rules.unknown-effect", 2, 9, "unknown effect 'ad'"},
        BadCase{"rules_error_bad_target.rules", "rules.bad-target", 2, 29,
                "expected 'state_pddl' or 'goal_pddl'"},
        BadCase{"rules_error_duplicate_parameter.rules", "rules.duplicate-parameter", 1, 20, "appears twice"},
        BadCase{"rules_error_bad_comparison.rules", "rules.bad-comparison", 1, 20, "expected 'is'"},
        BadCase{"rules_error_condition_without_is.rules", "rules.bad-comparison", 1, 37,
                "expected 'is' or 'is not'"},
        // Found by the fuzzer: a bare `not` read as a value, printed quoted, read back different.
        BadCase{"rules_error_keyword_value.rules", "rules.keyword-value", 1, 22, "the keyword 'not'"}),
    [](const auto& case_info) { return testing::case_name(case_info.param); });

TEST(RulesReader, NotesSuggestTheIntendedName) {
    auto result = read_rules_file(fixture("rules_error_unknown_parameter.rules"));
    ASSERT_FALSE(result.ok());
    const auto& notes = result.diagnostics().items()[0].notes;
    ASSERT_FALSE(notes.empty());
    EXPECT_EQ(notes[0], "did you mean '$point2'?");
    auto effect = read_rules_file(fixture("rules_error_unknown_effect.rules"));
    ASSERT_FALSE(effect.ok());
    EXPECT_EQ(effect.diagnostics().items()[0].notes.at(0), "did you mean 'add'?");
}

TEST(RulesReader, FormattedDiagnosticHasCaret) {
    auto result = read_rules("High: move(point1, point2)\nLows: move($pont2)\n", "m.rules");
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(format_diagnostic(result.diagnostics().items()[0]),
              "m.rules:2:12: error: '$pont2' is not a parameter of 'move' [rules.unknown-parameter]\n"
              "    Lows: move($pont2)\n"
              "               ^^^^^^\n"
              "  note: did you mean '$point2'?\n"
              "  note: the parameters of 'move' are: point1, point2\n");
}

TEST(RulesReader, MissingFileIsADiagnostic) {
    auto result = read_rules_file(fixture("no_such.rules"));
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items()[0].code, "rules.missing-file");
    // Regression: a directory opened as a stream read as an empty, valid rule file.
    auto folder = read_rules_file(fixture(""));
    ASSERT_FALSE(folder.ok());
    EXPECT_EQ(folder.diagnostics().items()[0].code, "rules.missing-file");
}

TEST(RulesReader, GarbageNeverThrows) {
    for (const char* text : {"High:", "High: (", "If:", "If: $", "Lows: a()", "High: a(", "High: a(b,",
                             "If: $a is", "If: $a is b", "If: $a is b add(", "If: $a is b set(f)", "\x01",
                             "High: a() Lows: b(\"", "High: a(), $a is b Lows:", "foo: bar"}) {
        auto result = read_rules(text, "g.rules");
        if (!result.ok()) {
            EXPECT_TRUE(result.diagnostics().has_errors()) << text;
            EXPECT_TRUE(result.diagnostics().items()[0].span.known()) << text;
        }
    }
}

}  // namespace
}  // namespace optio::rules
