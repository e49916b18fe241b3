// Cross-site writes: a page of another origin may not change the project,
// with or without a token; configured origins (--allow-origin) may, with CORS.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/studio_api.h"
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class CrossOrigin : public HandlerTest {
protected:
    StudioApi& api(std::string token = "", std::vector<std::string> allowed = {}) {
        ApiOptions options;
        options.token = std::move(token);
        options.allowed_origins = std::move(allowed);
        return make_api(options);
    }

    // A rename of a.yaml to b, as a browser page at `origin` would send it.
    static HttpRequest rename_from(const std::string& origin, const std::string& site) {
        HttpRequest r = request("POST", "/api/usecases/a/rename", R"({"to": "b"})");
        if (!origin.empty()) r.headers["origin"] = origin;
        if (!site.empty()) r.headers["sec-fetch-site"] = site;
        return r;
    }
    bool unchanged() const {
        return std::filesystem::exists(root_ / "usecases" / "a.yaml") &&
               !std::filesystem::exists(root_ / "usecases" / "b.yaml");
    }
};

TEST_F(CrossOrigin, AnotherLocalPortMayNotWrite) {
    auto& studio = api();
    for (const auto& [origin, site] : std::vector<std::pair<std::string, std::string>>{
             {"http://127.0.0.1:9999", "same-site"},
             {"http://127.0.0.1:9999", ""},
             {"http://localhost:8080", "cross-site"},  // same port, another host name: another origin
             {"https://127.0.0.1:8080", ""},
             {"null", "cross-site"},
             {"", "cross-site"},
             {"", "same-site"},
             {"http://evil.example", ""}}) {
        auto response = studio.handle(rename_from(origin, site));
        EXPECT_EQ(response.status, 403) << origin << " / " << site << ": " << response.body;
        EXPECT_EQ(json::parse(response.body)["error"]["code"], "studio.cross-origin");
    }
    EXPECT_TRUE(unchanged());
}

TEST_F(CrossOrigin, TheStudiosOwnPagesAndToolsMayWrite) {
    auto& studio = api();
    auto same = studio.handle(rename_from("http://127.0.0.1:8080", "same-origin"));
    EXPECT_EQ(same.status, 200) << same.body;
    auto back = rename_from("", "");  // curl: neither header
    back.path = "/api/usecases/b/rename";
    back.body = R"({"to": "a"})";  // as long as the first
    EXPECT_EQ(studio.handle(back).status, 200);
    auto typed = rename_from("", "none");  // the user's own navigation
    EXPECT_EQ(studio.handle(typed).status, 200);
}

TEST_F(CrossOrigin, ReadsAreNotCheckedTheBrowserKeepsTheirAnswers) {
    auto& studio = api();
    HttpRequest read;
    read.path = "/api/usecases";
    read.headers["host"] = "127.0.0.1:8080";
    read.headers["origin"] = "http://127.0.0.1:9999";
    read.headers["sec-fetch-site"] = "same-site";
    auto response = studio.handle(read);
    EXPECT_EQ(response.status, 200);
    EXPECT_EQ(header(response, "Access-Control-Allow-Origin"), "");  // so the page cannot read it
}

TEST_F(CrossOrigin, TokenModeRefusesForeignPagesEvenWithTheToken) {
    auto& studio = api("t0ken");
    auto with_token = rename_from("http://127.0.0.1:9999", "same-site");
    with_token.headers["authorization"] = "Bearer t0ken";
    EXPECT_EQ(studio.handle(with_token).status, 403);
    // The token in the address is for reads (EventSource) only: a write needs the header.
    auto in_query = rename_from("http://127.0.0.1:8080", "same-origin");
    in_query.query["token"] = "t0ken";
    auto refused = studio.handle(in_query);
    EXPECT_EQ(refused.status, 401);
    EXPECT_NE(json::parse(refused.body)["error"]["message"].get<std::string>().find("Authorization"),
              std::string::npos);
    EXPECT_TRUE(unchanged());
    auto own = rename_from("http://127.0.0.1:8080", "same-origin");
    own.headers["authorization"] = "Bearer t0ken";
    EXPECT_EQ(studio.handle(own).status, 200);
}

TEST_F(CrossOrigin, AConfiguredOriginGetsCorsAndMayWrite) {
    auto& studio = api("", {"http://localhost:5173"});
    HttpRequest preflight;
    preflight.method = "OPTIONS";
    preflight.path = "/api/usecases/a/rename";
    preflight.headers["host"] = "127.0.0.1:8080";
    preflight.headers["origin"] = "http://localhost:5173";
    preflight.headers["access-control-request-method"] = "POST";
    auto answer = studio.handle(preflight);
    EXPECT_EQ(answer.status, 204);
    EXPECT_EQ(header(answer, "Access-Control-Allow-Origin"), "http://localhost:5173");
    EXPECT_EQ(header(answer, "Access-Control-Allow-Methods"), "POST, OPTIONS");
    EXPECT_NE(header(answer, "Access-Control-Allow-Headers").find("Content-Type"), std::string::npos);
    preflight.headers["origin"] = "http://localhost:5174";
    auto other = studio.handle(preflight);
    EXPECT_EQ(other.status, 204);
    EXPECT_EQ(header(other, "Access-Control-Allow-Origin"), "");

    auto write = studio.handle(rename_from("http://localhost:5173", "same-site"));
    EXPECT_EQ(write.status, 200) << write.body;
    EXPECT_EQ(header(write, "Access-Control-Allow-Origin"), "http://localhost:5173");
    EXPECT_EQ(studio.handle(rename_from("http://localhost:5174", "same-site")).status, 403);
}

TEST(Origins, AreNormalisedOrRefused) {
    EXPECT_EQ(normalise_origin("HTTP://LocalHost:5173/"), "http://localhost:5173");
    EXPECT_EQ(normalise_origin("http://127.0.0.1:80"), "http://127.0.0.1");
    EXPECT_EQ(normalise_origin("https://[::1]:8443"), "https://[::1]:8443");
    EXPECT_EQ(normalise_origin("https://example.org:443"), "https://example.org");
    for (const std::string bad : {"null", "localhost:5173", "ftp://x", "http://", "http://x/path",
                                  "http://x:0", "http://x:99999", "http://u@x", "http://x:1a"}) {
        EXPECT_FALSE(normalise_origin(bad)) << bad;
    }
}

TEST(Origins, AnAllowedOriginThatIsNoOriginIsReportedAtBind) {
    auto root = make_temp_dir("optio-studio-origin-bind");
    ServerOptions options;
    options.project_dir = root;
    options.port = 0;
    options.allowed_origins = {"http://localhost:5173", "localhost:5173"};
    StudioServer server(options);
    auto bound = server.bind();
    EXPECT_FALSE(bound.ok());
    ASSERT_FALSE(bound.diagnostics().empty());
    EXPECT_EQ(bound.diagnostics().items()[0].code, "studio.bad-origin");
    std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace optio::server::testing
