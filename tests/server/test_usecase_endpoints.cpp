// Use case files through the HTTP API: list, read, create, save with revision, rename, delete.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class UseCaseEndpoints : public StudioServerTest {};

TEST_F(UseCaseEndpoints, ListNamesEveryUseCaseWithItsRevision) {
    auto result = client().Get("/api/usecases");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 200);
    const json body = body_of(result);
    ASSERT_EQ(body["usecases"].size(), 1u);
    EXPECT_EQ(body["usecases"][0]["id"], "announcer");
    EXPECT_EQ(body["usecases"][0]["file"], "usecases/announcer.yaml");
    EXPECT_EQ(body["usecases"][0]["revision"].get<std::string>().size(), 16u);
}

TEST_F(UseCaseEndpoints, ReadGivesTextModelAndRevision) {
    auto result = client().Get("/api/usecases/announcer");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 200);
    const json body = body_of(result);
    EXPECT_EQ(body["text"], "name: announcer\nrobot: clarc\n");
    EXPECT_EQ(body["model"], json({{"name", "announcer"}, {"robot", "clarc"}}));
    EXPECT_EQ(body["revision"], revision_of("name: announcer\nrobot: clarc\n"));
}

TEST_F(UseCaseEndpoints, ReadingAMissingUseCaseIs404) {
    auto result = client().Get("/api/usecases/nothing");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 404);
    EXPECT_EQ(body_of(result)["error"]["code"], "studio.not-found");
}

TEST_F(UseCaseEndpoints, CreateWritesTheFileAndRefusesADuplicate) {
    auto created = post_json("/api/usecases", {{"id", "videocall"}, {"model", {{"name", "Videocall"}}}});
    ASSERT_TRUE(created);
    EXPECT_EQ(created->status, 201);
    EXPECT_EQ(read_text(project_ / "usecases" / "videocall.yaml"), "name: Videocall\n");
    EXPECT_EQ(body_of(created)["revision"], revision_of("name: Videocall\n"));

    auto again = post_json("/api/usecases", {{"id", "videocall"}, {"model", json::object()}});
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 409);
    EXPECT_EQ(body_of(again)["error"]["code"], "studio.exists");
    EXPECT_EQ(read_text(project_ / "usecases" / "videocall.yaml"), "name: Videocall\n");
}

TEST_F(UseCaseEndpoints, SaveOnTheCurrentRevisionReplacesTheFileAtomically) {
    const std::string revision = body_of(client().Get("/api/usecases/announcer"))["revision"];
    auto saved = put_json("/api/usecases/announcer",
                          {{"revision", revision}, {"model", {{"name", "announcer"}, {"robot", "pepper"}}}});
    ASSERT_TRUE(saved);
    EXPECT_EQ(saved->status, 200);
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), "name: announcer\nrobot: pepper\n");
    EXPECT_EQ(body_of(saved)["revision"], revision_of("name: announcer\nrobot: pepper\n"));
    // No temporary file is left behind.
    int files = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(project_ / "usecases"))
        ++files;
    EXPECT_EQ(files, 1);
}

TEST_F(UseCaseEndpoints, SaveOnAStaleRevisionIsAConflictNamingBothRevisions) {
    const std::string base = body_of(client().Get("/api/usecases/announcer"))["revision"];
    // Tab 1 saves first.
    auto first = put_json("/api/usecases/announcer", {{"revision", base}, {"text", "name: tab one\n"}});
    ASSERT_TRUE(first);
    ASSERT_EQ(first->status, 200);
    const std::string after_first = body_of(first)["revision"];
    // Tab 2 saves on the same base revision: refused, file untouched.
    auto second = put_json("/api/usecases/announcer", {{"revision", base}, {"text", "name: tab two\n"}});
    ASSERT_TRUE(second);
    EXPECT_EQ(second->status, 409);
    const json error = body_of(second)["error"];
    EXPECT_EQ(error["code"], "studio.conflict");
    EXPECT_EQ(error["your_revision"], base);
    EXPECT_EQ(error["current_revision"], after_first);
    EXPECT_EQ(read_text(project_ / "usecases" / "announcer.yaml"), "name: tab one\n");
}

TEST_F(UseCaseEndpoints, SavingAUseCaseThatDoesNotExistIs404) {
    auto result = put_json("/api/usecases/ghost", {{"revision", "0000000000000000"}, {"text", "a: 1\n"}});
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 404);
    EXPECT_FALSE(std::filesystem::exists(project_ / "usecases" / "ghost.yaml"));
}

TEST_F(UseCaseEndpoints, RenameMovesTheFileAndRefusesToOverwrite) {
    auto renamed = post_json("/api/usecases/announcer/rename", {{"to", "menu"}});
    ASSERT_TRUE(renamed);
    EXPECT_EQ(renamed->status, 200);
    EXPECT_FALSE(std::filesystem::exists(project_ / "usecases" / "announcer.yaml"));
    EXPECT_TRUE(std::filesystem::exists(project_ / "usecases" / "menu.yaml"));

    write_text(project_ / "usecases" / "other.yaml", "a: 1\n");
    auto clash = post_json("/api/usecases/menu/rename", {{"to", "other"}});
    ASSERT_TRUE(clash);
    EXPECT_EQ(clash->status, 409);
    EXPECT_EQ(read_text(project_ / "usecases" / "other.yaml"), "a: 1\n");
}

TEST_F(UseCaseEndpoints, DeleteChecksTheRevisionWhenGiven) {
    auto stale = client().Delete("/api/usecases/announcer?revision=0123456789abcdef");
    ASSERT_TRUE(stale);
    EXPECT_EQ(stale->status, 409);
    EXPECT_TRUE(std::filesystem::exists(project_ / "usecases" / "announcer.yaml"));

    const std::string revision = body_of(client().Get("/api/usecases/announcer"))["revision"];
    auto deleted = client().Delete("/api/usecases/announcer?revision=" + revision);
    ASSERT_TRUE(deleted);
    EXPECT_EQ(deleted->status, 200);
    EXPECT_FALSE(std::filesystem::exists(project_ / "usecases" / "announcer.yaml"));
    EXPECT_EQ(client().Get("/api/usecases/announcer")->status, 404);
}

TEST_F(UseCaseEndpoints, AFileWithBrokenYamlStillOpensWithItsLocatedError) {
    write_text(project_ / "usecases" / "broken.yaml", "name: [unclosed\n");
    auto result = client().Get("/api/usecases/broken");
    ASSERT_TRUE(result);
    EXPECT_EQ(result->status, 200);
    const json body = body_of(result);
    EXPECT_TRUE(body["model"].is_null());
    EXPECT_GE(body["parse_error"]["line"].get<int>(), 1);
    EXPECT_EQ(body["text"], "name: [unclosed\n");
}

TEST_F(UseCaseEndpoints, ConcurrentSavesOnOneRevisionLetExactlyOneWin) {
    const std::string base = body_of(client().Get("/api/usecases/announcer"))["revision"];
    std::vector<std::thread> threads;
    std::atomic<int> ok{0};
    std::atomic<int> conflicts{0};
    for (int i = 0; i < 6; ++i) {
        threads.emplace_back([&, i] {
            auto r = put_json("/api/usecases/announcer",
                              {{"revision", base}, {"text", "name: writer " + std::to_string(i) + "\n"}});
            if (r && r->status == 200) ++ok;
            if (r && r->status == 409) ++conflicts;
        });
    }
    for (auto& t : threads) t.join();
    EXPECT_EQ(ok.load(), 1);
    EXPECT_EQ(conflicts.load(), 5);
}

}  // namespace
}  // namespace optio::server::testing
