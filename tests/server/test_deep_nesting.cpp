// Values nested past MAX_NESTING are refused by both conversions instead of
// overflowing the stack; over HTTP that is a 400 naming where, not a crash.
#include <string>

#include "server/json_yaml.h"
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

// {"a":{"a":...{"a":1}}} with `levels` objects, written as text so that
// building it needs no recursion either.
std::string nested_objects(int levels) {
    std::string text;
    for (int i = 0; i < levels; ++i) text += "{\"a\":";
    text += "1";
    text += std::string(static_cast<std::size_t>(levels), '}');
    return text;
}

TEST(DeepNesting, JsonAtTheLimitConverts) {
    const json value = json::parse(nested_objects(MAX_NESTING));
    EXPECT_EQ(yaml_to_json(json_to_yaml(value)), value);
}

TEST(DeepNesting, JsonPastTheLimitNamesItsPointer) {
    const json value = json::parse("{\"x\":[" + nested_objects(MAX_NESTING) + "]}");
    try {
        (void)json_to_yaml(value);
        FAIL() << "expected NestingTooDeep";
    } catch (const NestingTooDeep& error) {
        std::string expected = "/x/0";
        for (int i = 0; i < MAX_NESTING - 1; ++i) expected += "/a";
        EXPECT_EQ(error.pointer, expected);
    }
}

TEST(DeepNesting, YamlPastTheLimitIsASyntaxErrorWithItsPlace) {
    std::string text;
    for (int i = 0; i <= MAX_NESTING; ++i) text += "[";
    text += "1";
    for (int i = 0; i <= MAX_NESTING; ++i) text += "]";
    try {
        (void)yaml_to_json("key: " + text + "\n");
        FAIL() << "expected YamlSyntaxError";
    } catch (const YamlSyntaxError& error) {
        EXPECT_EQ(error.line, 1);
        EXPECT_GT(error.column, MAX_NESTING);
        EXPECT_NE(error.message.find("nested deeper than"), std::string::npos) << error.message;
    }
}

class DeepNestingOverHttp : public StudioServerTest {};

TEST_F(DeepNestingOverHttp, TwentyThousandLevelsAreRefusedAndTheStudioLives) {
    // Refused while the body is read, at the place where it gets too deep.
    const std::string body = "{\"model\":" + nested_objects(20000) + "}";
    auto result = client().Post("/api/check", body, "application/json");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    EXPECT_EQ(body_of(result)["error"]["code"], "studio.bad-json");
    EXPECT_NE(body_of(result)["error"]["message"].get<std::string>().find("nested deeper than"),
              std::string::npos);
    auto info = client().Get("/api/info");
    ASSERT_TRUE(info);
    EXPECT_EQ(info->status, 200);
}

TEST_F(DeepNestingOverHttp, AModelDeeperThanAUseCaseCanBeIsRefusedByItsPointer) {
    const std::string body = "{\"model\":" + nested_objects(MAX_NESTING + 5) + "}";
    auto result = client().Post("/api/check", body, "application/json");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    EXPECT_EQ(body_of(result)["error"]["code"], "studio.too-deep");
    EXPECT_EQ(body_of(result)["error"]["pointer"].get<std::string>().rfind("/a/a/a", 0), 0u);
}

}  // namespace
}  // namespace optio::server::testing
