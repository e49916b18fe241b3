// Check, compile, plan, refresh and bundle download on the paper's examples.
#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;

class CompileEndpoints : public StudioServerTest {
protected:
    void SetUp() override {
        StudioServerTest::SetUp();
        // Own copies of the paper's two use cases (the examples may evolve independently).
        const std::filesystem::path fixtures =
            std::filesystem::path(OPTIO_SOURCE_DIR) / "tests" / "server" / "fixtures";
        const std::filesystem::path examples = std::filesystem::path(OPTIO_SOURCE_DIR) / "examples";
        std::filesystem::copy_file(fixtures / "usecase_ok_announcer.yaml",
                                   project_ / "usecases" / "announcer.yaml",
                                   std::filesystem::copy_options::overwrite_existing);
        std::filesystem::copy_file(fixtures / "usecase_ok_videocall.yaml",
                                   project_ / "usecases" / "videocall.yaml");
        std::filesystem::remove_all(project_ / "robots" / "clarc");
        std::filesystem::copy(examples / "robots" / "clarc", project_ / "robots" / "clarc");
    }

    static std::vector<std::string> step_texts(const json& plan) {
        std::vector<std::string> texts;
        for (const auto& step : plan["steps"]) {
            texts.push_back(std::to_string(step["index"].get<int>()) + ": " +
                            step["text"].get<std::string>());
        }
        return texts;
    }
};

TEST_F(CompileEndpoints, PlanOfTheSavedAnnouncerIsFigure10WithEachStepOnItsEdge) {
    auto result = post_json("/api/plan", {{"id", "announcer"}});
    ASSERT_TRUE(result);
    ASSERT_EQ(result->status, 200);
    const json body = body_of(result);
    EXPECT_TRUE(body["ok"]) << result->body;
    const json plan = body["plan"];
    EXPECT_EQ(plan["status"], "solved");
    EXPECT_EQ(step_texts(plan), (std::vector<std::string>{
                                    "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)", "1: (PLAY_SOUND HALL_ANNOUNCE)",
                                    "2: (SAY_MENU HALL_ANNOUNCE)", "3: (MOVE HALL_ANNOUNCE CHARGING_BASE)"}));
    std::vector<std::string> edges;
    for (const auto& step : plan["steps"]) edges.push_back(step["edge"]);
    EXPECT_EQ(edges, (std::vector<std::string>{"go_to_hall", "notify_arrival", "announce_menu", "go_back"}));
    EXPECT_EQ(plan["steps"][0]["source"], "at_base");
    EXPECT_EQ(plan["steps"][0]["target"], "in_hall");
}

TEST_F(CompileEndpoints, PlanOfTheVideocallIsFigure12) {
    const json body = body_of(post_json("/api/plan", {{"id", "videocall"}}));
    EXPECT_EQ(step_texts(body["plan"]),
              (std::vector<std::string>{
                  "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)", "1: (CALL_PATIENT HALL_ANNOUNCE PATIENT01)",
                  "2: (MOVE HALL_ANNOUNCE HALL_CALL)", "3: (DETECT_PATIENT PATIENT01 HALL_CALL)",
                  "4: (IDENTIFY_PATIENT PATIENT01)", "5: (START_VIDEOCALL PATIENT01)",
                  "6: (FINISH_VIDEOCALL PATIENT01)", "7: (SAY_BYE PATIENT01)",
                  "8: (MOVE HALL_CALL CHARGING_BASE)"}))
        << body.dump(2);
    for (const auto& step : body["plan"]["steps"]) EXPECT_TRUE(step["edge"].is_string()) << step.dump();
}

TEST_F(CompileEndpoints, CompileGivesTheBundlesFiles) {
    const json body = body_of(post_json("/api/compile", {{"id", "announcer"}}));
    ASSERT_TRUE(body["ok"]) << body.dump(2);
    std::map<std::string, std::string> files;
    for (const auto& file : body["files"]) files[file["name"]] = file["text"];
    ASSERT_TRUE(files.count("domain.pddl"));
    EXPECT_NE(files["domain.pddl"].find("(:action say_menu"), std::string::npos);
    ASSERT_TRUE(files.count("problem-lunch.pddl"));
    EXPECT_NE(files["problem-lunch.pddl"].find("charging_base"), std::string::npos);
    EXPECT_NE(files["high_to_low.rules"].find("say_menu"), std::string::npos);
    EXPECT_EQ(body["manifest"]["use_case"], "announcer");
}

TEST_F(CompileEndpoints, AnErrorInAnUnsavedModelNamesItsBox) {
    json model = body_of(client().Get("/api/usecases/announcer"))["model"];
    // Remove the predicate sound_played: the state using it is now wrong.
    json predicates = json::array();
    for (const auto& p : model["predicates"]) {
        if (p["name"] != "sound_played") predicates.push_back(p);
    }
    model["predicates"] = predicates;
    const json body = body_of(post_json("/api/check", {{"id", "announcer"}, {"model", model}}));
    EXPECT_FALSE(body["ok"]);
    bool found = false;
    for (const auto& d : body["diagnostics"]) {
        if (d["severity"] == "error" && d["element"] == "arrival_announced") found = true;
    }
    EXPECT_TRUE(found) << body.dump(2);
    // The saved file is untouched by a check.
    EXPECT_NE(read_text(project_ / "usecases" / "announcer.yaml").find("sound_played"), std::string::npos);
}

TEST_F(CompileEndpoints, RefreshGivesDiagnosticsFilesAndPlanTogether) {
    const json model = body_of(client().Get("/api/usecases/announcer"))["model"];
    const json body = body_of(post_json("/api/refresh", {{"model", model}, {"problem", "lunch"}}));
    EXPECT_TRUE(body["diagnostics"].is_array());
    EXPECT_FALSE(body["files"].empty());
    EXPECT_EQ(body["plan"]["steps"].size(), 4u);
    EXPECT_EQ(body["plan"]["problem"], "lunch");
    const json unknown = body_of(post_json("/api/plan", {{"model", model}, {"problem", "dinner"}}));
    EXPECT_EQ(unknown["plan"]["status"], "no-problem");
}

TEST_F(CompileEndpoints, SavingAModelStoresTheCanonicalLayout) {
    const json doc = body_of(client().Get("/api/usecases/announcer"));
    auto saved =
        put_json("/api/usecases/announcer", {{"revision", doc["revision"]}, {"model", doc["model"]}});
    ASSERT_TRUE(saved);
    ASSERT_EQ(saved->status, 200);
    const std::string text = read_text(project_ / "usecases" / "announcer.yaml");
    // The use case writer's key order (name first), and the model survives the trip.
    EXPECT_EQ(text.rfind("name: announcer\nrobot: clarc\n", 0), 0u) << text;
    EXPECT_EQ(body_of(client().Get("/api/usecases/announcer"))["model"], doc["model"]);
}

TEST_F(CompileEndpoints, BundleDownloadIsAZipOfTheCompiledFiles) {
    auto result = client().Get("/api/usecases/announcer/bundle");
    ASSERT_TRUE(result);
    ASSERT_EQ(result->status, 200);
    EXPECT_EQ(result->get_header_value("Content-Type"), "application/zip");
    EXPECT_EQ(result->body.rfind("PK\x03\x04", 0), 0u);
    EXPECT_NE(result->body.find("announcer/domain.pddl"), std::string::npos);
    EXPECT_NE(result->body.find("announcer/manifest.json"), std::string::npos);

    write_text(project_ / "usecases" / "broken.yaml", "name: broken\nrobot: clarc\nstates: 3\n");
    auto broken = client().Get("/api/usecases/broken/bundle");
    ASSERT_TRUE(broken);
    EXPECT_EQ(broken->status, 422);
    EXPECT_FALSE(body_of(broken)["error"]["diagnostics"].empty());
}

}  // namespace
}  // namespace optio::server::testing
