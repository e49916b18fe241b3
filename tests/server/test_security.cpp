// Loopback by default; a token when bound elsewhere; foreign Host headers refused.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

class LoopbackStudio : public StudioServerTest {};

TEST_F(LoopbackStudio, RefusesAForeignHostHeader) {
    auto result = client().Get("/api/usecases", {{"Host", "attacker.example:80"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 403);
    EXPECT_EQ(body_of(result)["error"]["code"], "studio.bad-host");
    auto local = client().Get("/api/usecases", {{"Host", "localhost:1234"}});
    ASSERT_TRUE(local);
    EXPECT_EQ(local->status, 200);
}

TEST(StudioServerOptions, NonLoopbackHostGetsAGeneratedToken) {
    ServerOptions options;
    options.host = "0.0.0.0";
    StudioServer server(options);
    EXPECT_EQ(server.token().size(), 32u);
    ServerOptions loopback;
    StudioServer local(loopback);
    EXPECT_TRUE(local.token().empty());
    EXPECT_TRUE(is_loopback_host("127.0.0.1"));
    EXPECT_TRUE(is_loopback_host("::1"));
    EXPECT_FALSE(is_loopback_host("0.0.0.0"));
    EXPECT_FALSE(is_loopback_host("192.0.2.1"));
}

class TokenStudio : public StudioServerTest {
protected:
    ServerOptions options() override {
        auto o = StudioServerTest::options();
        o.token = "s3cret-token";
        return o;
    }
};

TEST_F(TokenStudio, ApiNeedsTheToken) {
    auto none = client().Get("/api/usecases");
    ASSERT_TRUE(none);
    EXPECT_EQ(none->status, 401);
    auto wrong = client().Get("/api/usecases", {{"Authorization", "Bearer nope"}});
    ASSERT_TRUE(wrong);
    EXPECT_EQ(wrong->status, 401);
    auto bearer = client().Get("/api/usecases", {{"Authorization", "Bearer s3cret-token"}});
    ASSERT_TRUE(bearer);
    EXPECT_EQ(bearer->status, 200);
    auto query = client().Get("/api/usecases?token=s3cret-token");
    ASSERT_TRUE(query);
    EXPECT_EQ(query->status, 200);
}

TEST_F(TokenStudio, WritesWithoutTheTokenChangeNothing) {
    auto result =
        put_json("/api/usecases/announcer",
                 {{"revision", revision_of("name: announcer\nrobot: clarc\n")}, {"text", "pwned: 1\n"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 401);
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), "name: announcer\nrobot: clarc\n");
}

TEST_F(TokenStudio, TheWebAppItselfLoadsWithoutTheToken) {
    auto page = client().Get("/");
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("Optio Studio"), std::string::npos);
}

TEST(StudioServerBind, APortOutOfRangeIsReported) {
    auto root = make_temp_dir("optio-studio-port");
    ServerOptions options;
    options.project_dir = root;
    options.port = 99999;
    StudioServer server(options);
    auto bound = server.bind();
    EXPECT_FALSE(bound.ok());
    ASSERT_FALSE(bound.diagnostics().empty());
    EXPECT_EQ(bound.diagnostics().items()[0].code, "studio.bad-port");
    std::filesystem::remove_all(root);
}

TEST(StudioServerBind, APortInUseIsReportedNotThrown) {
    auto root = make_temp_dir("optio-studio-bind");
    ServerOptions first_options;
    first_options.project_dir = root;
    first_options.port = 0;
    StudioServer first(first_options);
    auto port = first.bind();
    ASSERT_TRUE(port.ok());
    first.start();  // listening: SO_REUSEADDR no longer lets another socket bind
    ServerOptions second_options = first_options;
    second_options.port = *port;
    StudioServer second(second_options);
    auto clash = second.bind();
    EXPECT_FALSE(clash.ok());
    ASSERT_FALSE(clash.diagnostics().empty());
    EXPECT_EQ(clash.diagnostics().items()[0].code, "studio.cannot-bind");
    std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace optio::server::testing
