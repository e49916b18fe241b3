// Bad request bodies get a 4xx with a located message, and change nothing.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class BadBodies : public StudioServerTest {
protected:
    std::string revision() { return body_of(client().Get("/api/usecases/announcer"))["revision"]; }
    const std::string original_ = "name: announcer\nrobot: clarc\n";
};

TEST_F(BadBodies, MalformedJsonNamesLineAndColumn) {
    auto result = client().Put("/api/usecases/announcer", "{\n  \"revision\": tru\n}", "application/json");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    const json error = body_of(result)["error"];
    EXPECT_EQ(error["code"], "studio.bad-json");
    EXPECT_EQ(error["line"], 2);
    EXPECT_GE(error["column"].get<int>(), 15);
    EXPECT_NE(error["message"].get<std::string>().find("request body, line 2, column"), std::string::npos);
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), original_);
}

TEST_F(BadBodies, EmptyBodyAndNonObjectsAreRefused) {
    auto empty = client().Put("/api/usecases/announcer", "", "application/json");
    ASSERT_TRUE(empty);
    EXPECT_EQ(empty->status, 400);
    EXPECT_EQ(body_of(empty)["error"]["code"], "studio.empty-body");

    auto array = client().Put("/api/usecases/announcer", "[1,2]", "application/json");
    ASSERT_TRUE(array);
    EXPECT_EQ(array->status, 400);
    EXPECT_EQ(body_of(array)["error"]["message"], "request body: expected a JSON object, got array");
}

TEST_F(BadBodies, MissingOrMistypedFieldsAreNamed) {
    auto missing = put_json("/api/usecases/announcer", {{"model", json::object()}});
    ASSERT_TRUE(missing);
    EXPECT_EQ(missing->status, 400);
    EXPECT_EQ(body_of(missing)["error"]["field"], "revision");

    auto mistyped = put_json("/api/usecases/announcer", {{"revision", 12}, {"model", json::object()}});
    ASSERT_TRUE(mistyped);
    EXPECT_EQ(mistyped->status, 400);
    EXPECT_EQ(body_of(mistyped)["error"]["message"],
              "request body: field 'revision' must be a string, got number");

    auto neither = put_json("/api/usecases/announcer", {{"revision", revision()}});
    ASSERT_TRUE(neither);
    EXPECT_EQ(neither->status, 400);
    EXPECT_EQ(body_of(neither)["error"]["field"], "model");

    auto bad_model = put_json("/api/usecases/announcer", {{"revision", revision()}, {"model", "a string"}});
    ASSERT_TRUE(bad_model);
    EXPECT_EQ(bad_model->status, 400);
    EXPECT_EQ(body_of(bad_model)["error"]["code"], "studio.bad-field");
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), original_);
}

TEST_F(BadBodies, MalformedYamlTextNamesLineAndColumn) {
    auto result =
        put_json("/api/usecases/announcer", {{"revision", revision()}, {"text", "a: 1\nb: [2, 3\n"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    const json error = body_of(result)["error"];
    EXPECT_EQ(error["code"], "studio.bad-yaml");
    EXPECT_GE(error["line"].get<int>(), 2);
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), original_);
}

TEST_F(BadBodies, BodiesMustBeDeclaredAsJson) {
    auto result = client().Put("/api/usecases/announcer", "revision=x", "application/x-www-form-urlencoded");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 415);
}

TEST_F(BadBodies, OversizedBodiesAreRefused) {
    const std::string huge(9 * 1024 * 1024, ' ');
    auto result = client().Put("/api/usecases/announcer", huge, "application/json");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 413);
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), original_);
}

TEST_F(BadBodies, UnknownRoutesAndMethodsAreNamed) {
    auto route = client().Get("/api/nothing-here");
    ASSERT_TRUE(route);
    EXPECT_EQ(route->status, 404);
    EXPECT_EQ(body_of(route)["error"]["code"], "studio.no-route");
    auto method = client().Delete("/api/usecases");
    ASSERT_TRUE(method);
    EXPECT_EQ(method->status, 405);
}

TEST_F(BadBodies, CheckCompileAndPlanValidateTheirBodies) {
    for (const std::string path : {"/api/check", "/api/compile", "/api/plan"}) {
        auto result = client().Post(path, "{\"model\": ", "application/json");
        ASSERT_TRUE(result) << path;
        EXPECT_EQ(result->status, 400) << path;
        EXPECT_EQ(body_of(result)["error"]["code"], "studio.bad-json") << path;
        auto missing = post_json(path, {{"id", "ghost"}});
        ASSERT_TRUE(missing);
        EXPECT_EQ(missing->status, 404) << path;
    }
}

}  // namespace
}  // namespace optio::server::testing
