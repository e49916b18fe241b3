// Routes a program mounts beside the studio's (`optio serve` mounts the
// robot service's API) pass the same checks as the studio's own before their
// handler runs, and get their body parsed as the studio parses its own.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/studio_api.h"
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class MountedRoutes : public HandlerTest {
protected:
    void SetUp() override {
        HandlerTest::SetUp();
        ApiOptions options;
        options.token = "secret";
        options.mounted.push_back(
            {"POST",
             {"api", "extra", "{}"},
             1024,
             [this](const HttpRequest&, const std::vector<std::string>& params, const json& body) {
                 ++calls_;
                 HttpResponse response;
                 response.body = json{{"param", params[0]}, {"body", body}}.dump();
                 return response;
             }});
        make_api(options);
    }
    static HttpRequest with_token(HttpRequest request) {
        request.headers["authorization"] = "Bearer secret";
        return request;
    }
    int calls_ = 0;
};

TEST_F(MountedRoutes, AMountedRouteGetsItsParametersAndParsedBody) {
    const auto response = api_->handle(with_token(request("POST", "/api/extra/7", R"({"a": 1})")));
    ASSERT_EQ(response.status, 200) << response.body;
    EXPECT_EQ(json::parse(response.body), json::parse(R"({"param": "7", "body": {"a": 1}})"));
}

TEST_F(MountedRoutes, TheStudioChecksRunBeforeAMountedHandler) {
    EXPECT_EQ(api_->handle(request("POST", "/api/extra/7", R"({"a": 1})")).status, 401);  // no token
    EXPECT_EQ(api_->handle(with_token(request("POST", "/api/extra/7", R"({"a": 1})", "text/plain"))).status,
              415);
    EXPECT_EQ(api_->handle(with_token(request("POST", "/api/extra/7", std::string(2000, ' ')))).status, 413);
    const auto bad = api_->handle(with_token(request("POST", "/api/extra/7", R"({"a": )")));
    EXPECT_EQ(bad.status, 400);
    EXPECT_EQ(json::parse(bad.body)["error"]["code"], "studio.bad-json");
    EXPECT_EQ(api_->handle(with_token(request("GET", "/api/extra/7"))).status, 405);
    EXPECT_EQ(calls_, 0);
}

}  // namespace
}  // namespace optio::server::testing
