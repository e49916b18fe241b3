// No request reads or writes outside the project folder.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class PathTraversal : public StudioServerTest {
protected:
    void SetUp() override {
        StudioServerTest::SetUp();
        outside_ = root_ / "outside";
        write_text(outside_ / "secret.yaml", "secret: 42\n");
        write_text(outside_ / "secret.csv", "secret\n");
    }
    std::filesystem::path outside_;
};

TEST_F(PathTraversal, DotDotInAUseCaseIdIsRefused) {
    for (const std::string path :
         {"/api/usecases/..%2F..%2Foutside%2Fsecret", "/api/usecases/%2e%2e", "/api/usecases/..",
          "/api/usecases/%2Fetc%2Fpasswd", "/api/usecases/a%00b"}) {
        auto result = client().Get(path);
        ASSERT_TRUE(result) << path;
        EXPECT_GE(result->status, 400) << path;
        EXPECT_LT(result->status, 500) << path;
        EXPECT_EQ(result->body.find("42"), std::string::npos) << path;
    }
}

TEST_F(PathTraversal, CreatingWithATraversingIdWritesNothing) {
    for (const std::string id : {"../outside/evil", "/tmp/evil", "..", "a/b", "evil.yaml", ""}) {
        auto result = post_json("/api/usecases", {{"id", id}, {"text", "x: 1\n"}});
        ASSERT_TRUE(result) << id;
        EXPECT_EQ(result->status, 400) << id;
    }
    EXPECT_FALSE(std::filesystem::exists(outside_ / "evil.yaml"));
    EXPECT_FALSE(std::filesystem::exists("/tmp/evil.yaml"));
}

TEST_F(PathTraversal, RenamingOutOfTheProjectIsRefused) {
    auto result = post_json("/api/usecases/announcer/rename", {{"to", "../outside/moved"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 400);
    EXPECT_TRUE(std::filesystem::exists(project_ / "usecases" / "announcer.yaml"));
}

TEST_F(PathTraversal, ASymlinkPointingOutIsNeitherReadNorWrittenNorListed) {
    std::filesystem::create_symlink(outside_ / "secret.yaml", project_ / "usecases" / "link.yaml");
    auto read = client().Get("/api/usecases/link");
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 403);
    EXPECT_EQ(read->body.find("42"), std::string::npos);

    auto save =
        put_json("/api/usecases/link", {{"revision", revision_of("secret: 42\n")}, {"text", "pwned: 1\n"}});
    ASSERT_TRUE(save);
    EXPECT_EQ(save->status, 403);
    EXPECT_EQ(read_text(outside_ / "secret.yaml"), "secret: 42\n");

    const json list = body_of(client().Get("/api/usecases"));
    for (const auto& entry : list["usecases"]) EXPECT_NE(entry["id"], "link");
}

TEST_F(PathTraversal, ASymlinkedRobotFolderPointingOutIsRefused) {
    std::filesystem::create_directory_symlink(outside_, project_ / "robots" / "escape");
    auto read = client().Get("/api/robots/escape");
    ASSERT_TRUE(read);
    EXPECT_EQ(read->status, 403);
    auto write = put_json("/api/robots/escape/files/secret.csv", {{"text", "pwned\n"}});
    ASSERT_TRUE(write);
    EXPECT_EQ(write->status, 403);
    EXPECT_EQ(read_text(outside_ / "secret.csv"), "secret\n");
}

TEST_F(PathTraversal, RobotCatalogueNamesCannotTraverse) {
    for (const std::string file : {"..%2F..%2Foutside%2Fsecret.csv", "%2e%2e", "secret", "x.sh"}) {
        auto result = put_json("/api/robots/clarc/files/" + file, {{"text", "pwned\n"}});
        ASSERT_TRUE(result) << file;
        EXPECT_GE(result->status, 400) << file;
        EXPECT_LT(result->status, 500) << file;
    }
    EXPECT_EQ(read_text(outside_ / "secret.csv"), "secret\n");
    auto create = post_json("/api/robots", {{"name", "ok"}, {"files", {{"../../outside/x.csv", "a"}}}});
    ASSERT_TRUE(create);
    EXPECT_EQ(create->status, 400);
    EXPECT_FALSE(std::filesystem::exists(project_ / "robots" / "ok"));
}

TEST_F(PathTraversal, StaticFilesCannotLeaveTheWebFolder) {
    write_text(root_ / "outside.txt", "secret");
    for (const std::string path : {"/../outside.txt", "/%2e%2e/outside.txt", "/assets/../../outside.txt"}) {
        auto result = client().Get(path);
        ASSERT_TRUE(result) << path;
        EXPECT_EQ(result->body.find("secret"), std::string::npos) << path;
    }
}

}  // namespace
}  // namespace optio::server::testing
