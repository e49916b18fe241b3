// Robot profiles (folders of CSV catalogues) through the HTTP API.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class RobotEndpoints : public StudioServerTest {};

TEST_F(RobotEndpoints, ListAndReadGiveTheCatalogues) {
    const json list = body_of(client().Get("/api/robots"));
    ASSERT_EQ(list["robots"].size(), 1u);
    EXPECT_EQ(list["robots"][0]["name"], "clarc");
    EXPECT_EQ(list["robots"][0]["files"][0]["name"], "low_actions.csv");

    const json robot = body_of(client().Get("/api/robots/clarc"));
    EXPECT_EQ(robot["files"][0]["text"], "name,parameters\nmove,point\n");
    EXPECT_EQ(client().Get("/api/robots/nobody")->status, 404);
}

TEST_F(RobotEndpoints, CreateWritesEveryFileAndRefusesADuplicate) {
    auto created =
        post_json("/api/robots", {{"name", "pepper"}, {"files", {{"speech.csv", "id,type,text\n"}}}});
    ASSERT_TRUE(created);
    EXPECT_EQ(created->status, 201);
    EXPECT_EQ(read_text(project_ / "robots" / "pepper" / "speech.csv"), "id,type,text\n");
    auto again = post_json("/api/robots", {{"name", "pepper"}});
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 409);
    auto bad = post_json("/api/robots", {{"name", "x"}, {"files", {{"a.csv", 3}}}});
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->status, 400);
    EXPECT_EQ(body_of(bad)["error"]["field"], "files.a.csv");
}

TEST_F(RobotEndpoints, WritingACatalogueChecksItsRevision) {
    const std::string revision = revision_of("name,parameters\nmove,point\n");
    auto saved = put_json("/api/robots/clarc/files/low_actions.csv",
                          {{"text", "name,parameters\nmove,point\nsay,speech\n"}, {"revision", revision}});
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->status, 200);
    auto stale =
        put_json("/api/robots/clarc/files/low_actions.csv", {{"text", "x\n"}, {"revision", revision}});
    ASSERT_TRUE(stale);
    EXPECT_EQ(stale->status, 409);
    EXPECT_EQ(body_of(stale)["error"]["your_revision"], revision);
    EXPECT_EQ(read_text(project_ / "robots" / "clarc" / "low_actions.csv"),
              "name,parameters\nmove,point\nsay,speech\n");
    auto added = put_json("/api/robots/clarc/files/animations.csv", {{"text", "name\nwave\n"}});
    ASSERT_TRUE(added);
    EXPECT_EQ(added->status, 200);
    auto removed = client().Delete("/api/robots/clarc/files/animations.csv");
    ASSERT_TRUE(removed);
    EXPECT_EQ(removed->status, 200);
    EXPECT_FALSE(std::filesystem::exists(project_ / "robots" / "clarc" / "animations.csv"));
}

TEST_F(RobotEndpoints, RenameAndDelete) {
    auto renamed = post_json("/api/robots/clarc/rename", {{"to", "clarc2"}});
    ASSERT_TRUE(renamed);
    EXPECT_EQ(renamed->status, 200);
    EXPECT_TRUE(std::filesystem::exists(project_ / "robots" / "clarc2" / "low_actions.csv"));
    auto deleted = client().Delete("/api/robots/clarc2");
    ASSERT_TRUE(deleted);
    EXPECT_EQ(deleted->status, 200);
    EXPECT_FALSE(std::filesystem::exists(project_ / "robots" / "clarc2"));
    EXPECT_EQ(client().Delete("/api/robots/clarc2")->status, 404);
}

}  // namespace
}  // namespace optio::server::testing
