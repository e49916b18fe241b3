// A save through the studio keeps the bytes of a use case's rules blocks:
// comments, blank lines and continuation indentation survive the server's
// canonical rewrite (docs/studio.md, "Translation rules"), and an edit of one
// rule through /api/rules/write keeps the comments of the others.
#include "rules_texts.h"
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

using optio::testing::COMMENTED_HIGH_TO_LOW;
using optio::testing::indented;
using optio::testing::use_case_with_rules;

class RulesTextSaved : public StudioServerTest {
protected:
    // PUT the use case (as `text` or `model`); the text the server wrote to the file.
    std::string save(const json& content) {
        const std::string revision = body_of(client().Get("/api/usecases/announcer"))["revision"];
        json body = content;
        body["revision"] = revision;
        auto saved = put_json("/api/usecases/announcer", body);
        EXPECT_TRUE(saved && saved->status == 200) << (saved ? saved->body : "no answer");
        return read_text(project_ / "usecases" / "announcer.yaml");
    }
};

TEST_F(RulesTextSaved, SavedTextKeepsTheRulesBlockBytes) {
    const std::string file = save({{"text", use_case_with_rules(COMMENTED_HIGH_TO_LOW)}});
    EXPECT_NE(file.find("  high_to_low: |\n" + indented(COMMENTED_HIGH_TO_LOW, 4)), std::string::npos)
        << file;
}

TEST_F(RulesTextSaved, SavedModelKeepsTheRulesBlockBytes) {
    const json model = {
        {"name", "announcer"}, {"robot", "clarc"}, {"rules", {{"high_to_low", COMMENTED_HIGH_TO_LOW}}}};
    const std::string file = save({{"model", model}});
    EXPECT_NE(file.find("  high_to_low: |\n" + indented(COMMENTED_HIGH_TO_LOW, 4)), std::string::npos)
        << file;
    // What the studio reads back is the text it sent.
    const json read = body_of(client().Get("/api/usecases/announcer"));
    EXPECT_EQ(read["model"]["rules"]["high_to_low"], COMMENTED_HIGH_TO_LOW) << read.dump(2);
}

TEST_F(RulesTextSaved, EditOfOneRuleKeepsTheOtherRulesComments) {
    // The studio's rule editor: read the block, change rule 2, write it, splice it in.
    const json read = body_of(post_json("/api/rules/read", {{"text", COMMENTED_HIGH_TO_LOW}}));
    ASSERT_TRUE(read["ok"]) << read.dump(2);
    json rules = read["rules"];
    json& second = rules["high_to_low"][1];
    second["lows"][1]["args"][0][0]["text"] = "sleep";
    const json written = body_of(post_json("/api/rules/write", rules));
    ASSERT_TRUE(written.contains("high_to_low")) << written.dump(2);
    const std::string text = COMMENTED_HIGH_TO_LOW;
    const auto start = second["start"].get<std::size_t>();
    const auto end = second["end"].get<std::size_t>();
    const std::string edited =
        text.substr(0, start) + written["high_to_low"][1].get<std::string>() + text.substr(end);

    const std::string file = save({{"text", use_case_with_rules(edited)}});
    EXPECT_NE(file.find("  high_to_low: |\n" + indented(edited, 4)), std::string::npos) << file;
    EXPECT_NE(file.find("    # Figure 11, with comments the writers must keep\n"), std::string::npos) << file;
    EXPECT_NE(file.find("    Lows: print(\"MOVE TO \" + $point2)   # the trace line\n       move($point2)\n"),
              std::string::npos)
        << file;
    EXPECT_NE(file.find("    Lows: print(\"SAY_MENU \" + $point)  # the menu\n"), std::string::npos) << file;
    EXPECT_NE(file.find("\n\n    # the menu\n    High: say_menu(point)\n"), std::string::npos) << file;
    EXPECT_NE(file.find("say(\"sleep\")"), std::string::npos) << file;
}

// The blank and comment lines before a rule are in no rule's range: the
// range of rule 2 ends with its last command's line.
TEST_F(RulesTextSaved, RangeOfARuleStopsBeforeTheCommentsOfTheNext) {
    const json read = body_of(post_json("/api/rules/read", {{"text", COMMENTED_HIGH_TO_LOW}}));
    ASSERT_TRUE(read["ok"]) << read.dump(2);
    const json& rules = read["rules"]["high_to_low"];
    ASSERT_EQ(rules.size(), 3u);
    EXPECT_EQ(rules[0]["text"],
              "High: move(point1, point2)\nLows: print(\"MOVE TO \" + $point2)   # the trace line\n"
              "   move($point2)\n");
    EXPECT_EQ(rules[1]["text"],
              "High: move(point1, point2), $point2 is charging_base\n"
              "Lows: print(\"MOVE TO \" + $point2)\n          say(\"rest\")\n  move($point2)\n");
    const std::string text = COMMENTED_HIGH_TO_LOW;
    EXPECT_EQ(text.substr(rules[1]["end"].get<std::size_t>(), 12), "\n# the menu\n");
    EXPECT_EQ(rules[2]["end"], text.size());
}

}  // namespace
}  // namespace optio::server::testing
