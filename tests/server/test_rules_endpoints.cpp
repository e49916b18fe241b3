// The rule editors' reader and writer (POST /api/rules/read, /api/rules/write):
// the rules library behind the API, so the studio never parses rule text itself.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

constexpr const char* kFigure11 = R"(# Figure 11, with a comment the editor must keep
High: move(point1, point2)
Lows: print("MOVE TO " + $point2)
        move($point2)
High: move(point1, point2), $point2 is charging_base
Lows: print("MOVE TO " + $point2)
        say("rest")
        move($point2)
High: say_menu(point)
Lows: print("SAY_MENU " + $point)
        say("menu")
)";

class RulesEndpoints : public StudioServerTest {};

TEST_F(RulesEndpoints, ReadGivesEachRuleWithTheExactTextItCameFrom) {
    const json body = body_of(post_json("/api/rules/read", {{"text", kFigure11}}));
    ASSERT_TRUE(body["ok"]) << body.dump(2);
    const json& rules = body["rules"]["high_to_low"];
    ASSERT_EQ(rules.size(), 3u);
    EXPECT_EQ(rules[1]["action"], "move");
    EXPECT_EQ(rules[1]["parameters"], json::array({"point1", "point2"}));
    EXPECT_EQ(rules[1]["conditions"][0]["parameter"]["name"], "point2");
    EXPECT_EQ(rules[1]["conditions"][0]["value"]["text"], "charging_base");
    EXPECT_EQ(rules[1]["lows"][1]["name"], "say");
    EXPECT_EQ(rules[1]["lows"][1]["args"][0][0]["text"], "rest");
    EXPECT_EQ(rules[1]["lows"][1]["args"][0][0]["quoted"], true);
    // The ranges cover the text from each rule's keyword to the next one, byte for byte.
    const std::string text = kFigure11;
    std::string joined = text.substr(0, rules[0]["start"].get<std::size_t>());
    EXPECT_EQ(joined, "# Figure 11, with a comment the editor must keep\n");
    for (const auto& r : rules) joined += r["text"].get<std::string>();
    EXPECT_EQ(joined, text);
    EXPECT_EQ(rules[2]["end"], text.size());
}

TEST_F(RulesEndpoints, WriteGivesTheCanonicalTextAndReadsBack) {
    const json read = body_of(post_json("/api/rules/read", {{"text", kFigure11}}));
    const json written = body_of(post_json("/api/rules/write", read["rules"]));
    ASSERT_TRUE(written.contains("text")) << written.dump(2);
    EXPECT_EQ(written["high_to_low"][1],
              "High: move(point1, point2), $point2 is charging_base\n"
              "Lows: print(\"MOVE TO \" + $point2)\n        say(\"rest\")\n        move($point2)\n");
    const json again = body_of(post_json("/api/rules/read", {{"text", written["text"]}}));
    json a = again["rules"]["high_to_low"], b = read["rules"]["high_to_low"];
    for (auto* list : {&a, &b})
        for (auto& r : *list) r.erase("start"), r.erase("end"), r.erase("text");
    EXPECT_EQ(a, b);
}

TEST_F(RulesEndpoints, LowToHighRulesRoundTrip) {
    const std::string text =
        "If: $call_cancelled is true\n        add(call_cancelled $patient, state_pddl)\n"
        "If: $battery_level < 20\n        set(battery, $battery_level)\n";
    const json read = body_of(post_json("/api/rules/read", {{"text", text}}));
    ASSERT_TRUE(read["ok"]) << read.dump(2);
    const json& rules = read["rules"]["low_to_high"];
    ASSERT_EQ(rules.size(), 2u);
    EXPECT_EQ(rules[0]["conditions"][0]["comparison"], "is");
    EXPECT_EQ(rules[0]["effects"][0]["kind"], "add");
    EXPECT_EQ(rules[0]["effects"][0]["args"][0]["kind"], "parameter");
    EXPECT_EQ(rules[0]["effects"][0]["target"], "state_pddl");
    EXPECT_EQ(rules[1]["effects"][0]["value"]["name"], "battery_level");
    const json written = body_of(post_json("/api/rules/write", read["rules"]));
    EXPECT_EQ(written["text"], text);
}

TEST_F(RulesEndpoints, TextThatDoesNotReadIsReportedAtItsLine) {
    const json body =
        body_of(post_json("/api/rules/read", {{"text", "High: move(point1\nLows: move($point1)\n"}}));
    EXPECT_FALSE(body["ok"]);
    ASSERT_FALSE(body["diagnostics"].empty());
    EXPECT_EQ(body["diagnostics"][0]["code"], "rules.syntax");
    EXPECT_EQ(body["rules"]["high_to_low"].size(), 0u);
}

TEST_F(RulesEndpoints, ARuleThatCannotBeWrittenIsRefused) {
    const json rule = {{"action", "move here"}, {"parameters", json::array()}, {"lows", json::array()}};
    auto result = post_json("/api/rules/write", {{"high_to_low", json::array({rule})}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    EXPECT_EQ(body_of(result)["error"]["code"], "studio.bad-rule") << result->body;
}

TEST_F(RulesEndpoints, AMalformedRuleIsABadField) {
    auto result = post_json("/api/rules/write", {{"high_to_low", json::array({{{"action", 3}}})}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    EXPECT_EQ(body_of(result)["error"]["code"], "studio.bad-field");
}

}  // namespace
}  // namespace optio::server::testing
