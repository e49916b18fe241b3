// The editor's JSON and the project's YAML convert both ways without loss.
#include <gtest/gtest.h>

#include "server/json_yaml.h"

namespace optio::server {
namespace {

using nlohmann::json;

TEST(JsonYaml, RoundTripKeepsTypesAndAmbiguousStrings) {
    const json model = {
        {"name", "Announcer"},
        {"numbers", {1, -2, 3.5}},
        {"flags", {true, false, nullptr}},
        {"tricky", {"true", "123", "", "null", "yes", " padded", "a: b", "#hash", "- dash", "ünïcode"}},
        {"states", json::array({{{"id", "s1"}, {"facts", {"(robot_at charging_base)"}}}})},
        {"empty_map", json::object()},
        {"empty_list", json::array()},
    };
    const std::string yaml = json_to_yaml(model);
    EXPECT_EQ(yaml_to_json(yaml), model) << yaml;
    EXPECT_EQ(json_to_yaml(yaml_to_json(yaml)), yaml);
}

TEST(JsonYaml, PlainScalarsReadAsTheirTypes) {
    const json value = yaml_to_json("a: 1\nb: 2.5\nc: true\nd: ~\ne: hello\nf: '7'\n");
    EXPECT_EQ(value["a"], 1);
    EXPECT_EQ(value["b"], 2.5);
    EXPECT_EQ(value["c"], true);
    EXPECT_TRUE(value["d"].is_null());
    EXPECT_EQ(value["e"], "hello");
    EXPECT_EQ(value["f"], "7");
}

TEST(JsonYaml, SyntaxErrorsCarryLineAndColumn) {
    try {
        (void)yaml_to_json("a: 1\nb: [1, 2\n");
        FAIL() << "expected a syntax error";
    } catch (const YamlSyntaxError& error) {
        EXPECT_GE(error.line, 2);
        EXPECT_GE(error.column, 1);
        EXPECT_FALSE(error.message.empty());
    }
}

TEST(JsonYaml, LineColumnOfCountsFromOne) {
    EXPECT_EQ(line_column_of("ab\ncd", 0), std::make_pair(1, 1));
    EXPECT_EQ(line_column_of("ab\ncd", 4), std::make_pair(2, 2));
}

}  // namespace
}  // namespace optio::server
