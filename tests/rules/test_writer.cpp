// The rule writer: Figure 11 prints exactly as the golden text, and every
// rule set round-trips (read(write(x)) == x, writing twice is identical).
#include <gtest/gtest.h>

#include "fixtures.h"
#include "rules/reader.h"
#include "rules/writer.h"

namespace optio::rules {
namespace {

using testing::fixture;
using testing::slurp;

RuleSet read_ok(std::string_view text, const std::string& file) {
    auto result = read_rules(text, file);
    EXPECT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    return result.ok() ? result.value() : RuleSet{};
}

TEST(RulesWriter, Figure11PrintsAsTheGoldenText) {
    std::string golden = slurp(fixture("figure11_golden.rules"));
    // The paper's text (one continuation line lost its indentation in print)...
    RuleSet paper = read_ok(slurp(fixture("figure11_paper.rules")), "figure11_paper.rules");
    EXPECT_EQ(write_rules(paper), golden);
    // ...and the golden text itself reads and prints byte for byte.
    RuleSet canonical = read_ok(golden, "figure11_golden.rules");
    EXPECT_EQ(write_rules(canonical), golden);
    EXPECT_EQ(paper, canonical);
}

class RulesRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(RulesRoundTrip, ReadWriteReadIsIdentity) {
    std::string text = slurp(fixture(GetParam()));
    RuleSet first = read_ok(text, GetParam());
    std::string printed = write_rules(first);
    RuleSet second = read_ok(printed, "printed");
    EXPECT_EQ(first, second);
    EXPECT_EQ(write_rules(second), printed);
}

INSTANTIATE_TEST_SUITE_P(Fixtures, RulesRoundTrip,
                         ::testing::Values("figure11_paper.rules", "figure11_golden.rules",
                                           "figure7_paper.rules", "figure8_paper.rules",
                                           "rules_ok_superset.rules"));

TEST(RulesWriter, SupersetCanonicalForm) {
    RuleSet rules = read_ok(slurp(fixture("rules_ok_superset.rules")), "s.rules");
    EXPECT_EQ(write_rules(rules),
              "High: greet(patient1), $patient1 is not nobody\n"
              "Lows: play_animation(wave)\n"
              "        say(\"greeting\")\n"
              "        show_subtitles(\"Hello \" + $patient1 + \"!\")\n"
              "        set_eyes(blue)\n"
              "High: stop_all()\n"
              "Lows:\n"
              "High: move(point1, point2), $point1 is hall01, $point2 is charging_base\n"
              "Lows: say(\"rest\")\n"
              "        say(rest_2)\n"
              "        move($point2)\n"
              "\n"
              "If: $battery_level < 20\n"
              "        add(low_battery)\n"
              "        set(battery, $battery_level)\n"
              "If: $battery_level >= 20\n"
              "        del(low_battery, state_pddl)\n"
              "If: $person_detected is true and $robot_state is idle\n"
              "        add(person_detected $patient)\n"
              "        increase(detections, 1)\n"
              "If: $call_finished is true\n"
              "        decrease(pending_calls, 1, state_pddl)\n"
              "        del(calling $patient)\n"
              "        add(call_done $patient, goal_pddl)\n"
              "If: $robot_state != \"charging\"\n"
              "        del(charging)\n");
}

TEST(RulesWriter, LiteralsThatAreNotBareWordsAreQuoted) {
    EXPECT_EQ(write_literal({"charging_base", false, {}}), "charging_base");
    EXPECT_EQ(write_literal({"-3.5", false, {}}), "-3.5");
    EXPECT_EQ(write_literal({"two words", false, {}}), "\"two words\"");
    EXPECT_EQ(write_literal({"not", false, {}}), "\"not\"");
    EXPECT_EQ(write_literal({"a\"b\\c\n", true, {}}), "\"a\\\"b\\\\c\\n\"");
}

TEST(RulesWriter, EqualityIgnoresSpansButNotContent) {
    RuleSet a = read_ok("High: a(x)\nLows: b($x)\n", "a.rules");
    RuleSet b = read_ok("\n\n   High: a(x) Lows:   b($x)", "b.rules");
    EXPECT_EQ(a, b);
    RuleSet c = read_ok("High: a(x)\nLows: b(?x)\n", "c.rules");
    EXPECT_NE(a, c);  // the sigil is part of the value
    RuleSet d = read_ok("High: a(x)\nLows: b(\"x\")\n", "d.rules");
    EXPECT_NE(a, d);
}

}  // namespace
}  // namespace optio::rules
