// StudioApi::handle without a socket: the same function the server and the fuzzer call.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/studio_api.h"
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class Handler : public HandlerTest {
protected:
    HttpResponse call(std::string method, std::string path, std::string body = "") {
        auto r = request(std::move(method), std::move(path), std::move(body));
        r.headers.erase("content-length");  // a body as the fuzzer gives it: length from the body itself
        return api_->handle(r);
    }
};

TEST_F(Handler, InfoNamesTheProduct) {
    auto response = call("GET", "/api/info");
    EXPECT_EQ(response.status, 200);
    EXPECT_EQ(json::parse(response.body)["name"], "Optio Studio");
}

TEST_F(Handler, EventsRouteAsksTheAdapterToStream) {
    auto response = call("GET", "/api/events");
    EXPECT_TRUE(response.event_stream);
}

TEST_F(Handler, CheckAnswersWithDiagnosticsForAModel) {
    auto response = call("POST", "/api/check", R"({"model": {"name": "x"}})");
    EXPECT_EQ(response.status, 200);
    const json body = json::parse(response.body);
    EXPECT_TRUE(body["diagnostics"].is_array());
    EXPECT_TRUE(body["ok"].is_boolean());
}

TEST_F(Handler, GarbageNeverCrashesAndAlwaysGetsJson) {
    const std::vector<std::string> bodies = {"",
                                             "{",
                                             "}",
                                             "null",
                                             "[]",
                                             "\"x\"",
                                             "{\"model\":1}",
                                             "{\"id\":{}}",
                                             std::string("{\"\0\":1}", 8),
                                             "\xff\xfe"};
    const std::vector<std::string> paths = {
        "/api/usecases", "/api/usecases/a", "/api/usecases/a/rename",   "/api/check",
        "/api/plan",     "/api/robots",     "/api/robots/r/files/f.csv"};
    for (const auto& path : paths) {
        for (const auto& method : {"GET", "POST", "PUT"}) {
            for (const auto& body : bodies) {
                auto response = call(method, path, body);
                EXPECT_GE(response.status, 200);
                EXPECT_LT(response.status, 500)
                    << method << " " << path << " " << body << " -> " << response.body;
                EXPECT_FALSE(json::parse(response.body, nullptr, false).is_discarded()) << response.body;
            }
        }
    }
    EXPECT_EQ(read_text(root_ / "usecases" / "a.yaml"), "x: 1\n");
    for (const auto& body : bodies) {
        auto response = call("DELETE", "/api/robots/r/files/f.csv", body);
        EXPECT_EQ(response.status, 404);
    }
}

}  // namespace
}  // namespace optio::server::testing
