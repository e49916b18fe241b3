// The built web app is served as is: never compressed per request, app routes get index.html.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

class StaticFiles : public StudioServerTest {};

TEST_F(StaticFiles, IndexIsServedAsHtml) {
    auto result = client().Get("/");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 200);
    EXPECT_EQ(result->get_header_value("Content-Type"), "text/html; charset=utf-8");
    EXPECT_EQ(result->get_header_value("Cache-Control"), "no-cache");
    EXPECT_NE(result->body.find("<div id=root>"), std::string::npos);
}

TEST_F(StaticFiles, AssetsAreNotCompressedEvenWhenTheBrowserAcceptsIt) {
    auto result = client().Get("/assets/app-1234.js", {{"Accept-Encoding", "br, gzip, deflate"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 200);
    EXPECT_EQ(result->get_header_value("Content-Encoding"), "");
    EXPECT_EQ(result->body.size(), 20000u);
    EXPECT_EQ(result->get_header_value("Content-Type"), "application/javascript; charset=utf-8");
    EXPECT_EQ(result->get_header_value("Cache-Control"), "public, max-age=31536000, immutable");
}

TEST_F(StaticFiles, ApiAnswersAreNotCompressedEither) {
    auto result = client().Get("/api/usecases", {{"Accept-Encoding", "br, gzip"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->get_header_value("Content-Encoding"), "");
}

TEST_F(StaticFiles, AppRoutesGetTheAppAndMissingAssetsA404) {
    auto route = client().Get("/usecase/announcer");
    ASSERT_TRUE(route);
    EXPECT_EQ(route->status, 200);
    EXPECT_NE(route->body.find("<div id=root>"), std::string::npos);
    auto missing = client().Get("/assets/missing.js");
    ASSERT_TRUE(missing);
    EXPECT_EQ(missing->status, 404);
}

class UnbuiltWebApp : public StudioServerTest {
protected:
    ServerOptions options() override {
        auto o = StudioServerTest::options();
        o.web_dir = root_ / "no-such-dist";
        return o;
    }
};

TEST_F(UnbuiltWebApp, ExplainsHowToBuildIt) {
    auto result = client().Get("/");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 200);
    EXPECT_NE(result->body.find("npm ci"), std::string::npos);
    EXPECT_EQ(body_of(client().Get("/api/info"))["web_app_built"], false);
}

}  // namespace
}  // namespace optio::server::testing
