// The checks every request passes before its route runs (StudioApi::screen):
// Host, method (405 with Allow, OPTIONS), declared length (411), media type
// (415), and bodies nlohmann cannot turn into a value (1e999, deep nesting).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/studio_api.h"
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RequestChecks : public HandlerTest {
protected:
    static std::string code_of(const HttpResponse& response) {
        return json::parse(response.body)["error"]["code"];
    }
};

TEST_F(RequestChecks, ANumberThatOverflowsIsMalformedJsonWithItsPlace) {
    auto response = api_->handle(request("POST", "/api/check", "{\n  \"text\": 1e999}"));
    EXPECT_EQ(response.status, 400) << response.body;
    const json error = json::parse(response.body)["error"];
    EXPECT_EQ(error["code"], "studio.bad-json");
    EXPECT_EQ(error["line"], 2);
    EXPECT_NE(error["message"].get<std::string>().find("number overflow parsing '1e999'"), std::string::npos)
        << error["message"];
    auto one_line = api_->handle(request("PUT", "/api/usecases/a", R"({"text":1e999})"));
    EXPECT_EQ(one_line.status, 400);
    EXPECT_EQ(read_text(root_ / "usecases" / "a.yaml"), "x: 1\n");
}

TEST_F(RequestChecks, NestingBeyondTheLimitIsRefusedWhereItStarts) {
    const std::string deep = "{\"model\": " + std::string(300, '[') + std::string(300, ']') + "}";
    auto response = api_->handle(request("POST", "/api/check", deep));
    EXPECT_EQ(response.status, 400);
    const json error = json::parse(response.body)["error"];
    EXPECT_EQ(error["code"], "studio.bad-json");
    EXPECT_EQ(error["column"], 10 + 256);
    // Brackets inside strings are text, not nesting.
    auto text =
        api_->handle(request("POST", "/api/check", "{\"text\": \"a: '" + std::string(300, '[') + "'\"}"));
    EXPECT_EQ(text.status, 200) << text.body;
}

TEST_F(RequestChecks, OnlyTheExactJsonMediaTypeIsAccepted) {
    const std::string body = R"({"id": "b"})";
    for (const std::string type : {"text/plain;charset=application/json", "text/plain; application/json",
                                   "application/jsonp", "application/json; charset=latin1",
                                   "application/json; boundary=x", "application/json, text/plain", ""}) {
        auto response = api_->handle(request("POST", "/api/usecases", body, type));
        EXPECT_EQ(response.status, 415) << "'" << type << "'";
        EXPECT_EQ(code_of(response), "studio.bad-content-type");
    }
    EXPECT_FALSE(std::filesystem::exists(root_ / "usecases" / "b.yaml"));
    for (const std::string type : {"application/json", "Application/JSON", "application/json;charset=utf-8",
                                   "application/json; charset=\"UTF-8\""}) {
        auto response = api_->handle(request("POST", "/api/check", R"({"text": "a: 1\n"})", type));
        EXPECT_EQ(response.status, 200) << "'" << type << "' " << response.body;
    }
}

TEST_F(RequestChecks, MultipartIsUnsupportedMediaTypeWithAMessage) {
    auto response = api_->handle(
        request("POST", "/api/usecases", "--x\r\n\r\nid=b\r\n--x--\r\n", "multipart/form-data; boundary=x"));
    EXPECT_EQ(response.status, 415);
    EXPECT_NE(json::parse(response.body)["error"]["message"].get<std::string>().find("multipart"),
              std::string::npos);
}

TEST_F(RequestChecks, ABodyWithoutLengthIsRefusedAtOnce) {
    auto r = request("PUT", "/api/usecases/a");
    r.headers.erase("content-length");
    auto refused = api_->screen(r);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 411);
    EXPECT_EQ(code_of(*refused), "studio.length-required");
    r.headers["content-length"] = "12x";
    ASSERT_TRUE(api_->screen(r));
    EXPECT_EQ(api_->screen(r)->status, 400);
    r.headers["content-length"] = "0";
    EXPECT_FALSE(api_->screen(r));  // passes to the route, which says the body is empty
    EXPECT_EQ(code_of(api_->handle(r)), "studio.empty-body");
}

TEST_F(RequestChecks, EachRouteHasItsOwnBodyLimit) {
    auto r = request("POST", "/api/usecases/a/rename");
    r.headers["content-length"] = std::to_string(17 * 1024);
    auto refused = api_->screen(r);
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 413);
    r.path = "/api/usecases";
    EXPECT_FALSE(api_->screen(r));
}

TEST_F(RequestChecks, AWrongMethodIs405WithAllow) {
    auto info = api_->handle(request("DELETE", "/api/info", "", ""));
    EXPECT_EQ(info.status, 405);
    EXPECT_EQ(header(info, "Allow"), "GET, HEAD, OPTIONS");
    EXPECT_EQ(code_of(info), "studio.method-not-allowed");
    auto usecase = api_->handle(request("POST", "/api/usecases/a", "{}"));
    EXPECT_EQ(usecase.status, 405);
    EXPECT_EQ(header(usecase, "Allow"), "GET, HEAD, PUT, DELETE, OPTIONS");
    auto app = api_->handle(request("POST", "/index.html", "{}"));
    EXPECT_EQ(app.status, 405);
    EXPECT_EQ(header(app, "Allow"), "GET, HEAD, OPTIONS");
    auto unknown = api_->handle(request("BREW", "/api/info", "", ""));
    EXPECT_EQ(unknown.status, 405);
}

TEST_F(RequestChecks, OptionsAnswers204WithAllowAndNoBody) {
    auto response = api_->handle(request("OPTIONS", "/api/usecases/a", "", ""));
    EXPECT_EQ(response.status, 204);
    EXPECT_EQ(header(response, "Allow"), "GET, HEAD, PUT, DELETE, OPTIONS");
    EXPECT_TRUE(response.body.empty());
    EXPECT_TRUE(response.content_type.empty());
    EXPECT_EQ(header(response, "Access-Control-Allow-Origin"), "");
    auto missing = api_->handle(request("OPTIONS", "/api/nothing", "", ""));
    EXPECT_EQ(missing.status, 404);
}

TEST_F(RequestChecks, ARequestWithoutHostIsRefused) {
    auto r = request("GET", "/api/info", "", "");
    r.headers.erase("host");
    auto response = api_->handle(r);
    EXPECT_EQ(response.status, 400);
    EXPECT_EQ(code_of(response), "studio.missing-host");
    r.headers["host"] = "  ";
    EXPECT_EQ(api_->handle(r).status, 400);
    auto page = request("GET", "/", "", "");
    page.headers.erase("host");
    EXPECT_EQ(api_->handle(page).status, 400);
}

}  // namespace
}  // namespace optio::server::testing
