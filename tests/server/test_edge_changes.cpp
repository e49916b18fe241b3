// The studio draws each arrow's changes from the check/compile answer's
// `edges`, so what the arrow shows must be what the compiled PDDL action does
// for that edge: checked over every edge of every example, and on the three
// cases where the studio's own guess used to differ from the compiler.
#include <set>

#include "studio_fixture.h"

namespace optio::server::testing {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

class EdgeChanges : public StudioServerTest {
protected:
    void SetUp() override {
        StudioServerTest::SetUp();
        const fs::path examples = fs::path(OPTIO_SOURCE_DIR) / "examples";
        fs::remove_all(project_ / "robots");
        fs::copy(examples / "robots", project_ / "robots", fs::copy_options::recursive);
    }

    json compile_text(const std::string& text) {
        const json body = body_of(post_json("/api/compile", {{"id", "probe"}, {"text", text}}));
        EXPECT_TRUE(body.is_object());
        return body;
    }

    static const json* edge_named(const json& body, const std::string& id) {
        for (const auto& e : body["edges"])
            if (e["id"] == id) return &e;
        return nullptr;
    }

    // The compiled action's own effects for one edge: the manifest's lifted
    // effects with each parameter replaced by the object the edge binds it to.
    // Generated checkpoint bookkeeping is not part of what the arrow shows.
    static std::multiset<std::string> compiled_effects(const json& manifest, const json& edge) {
        std::multiset<std::string> out;
        for (const auto& action : manifest["actions"]) {
            if (action["action"] != edge["action"]) continue;
            std::vector<std::string> arguments;
            for (const auto& b : action["edges"])
                if (b["edge"] == edge["id"]) arguments = b["arguments"].get<std::vector<std::string>>();
            for (const auto& effect : action["effects"]) {
                if (effect["from"].get<std::string>().rfind("checkpoint:", 0) == 0) continue;
                std::string text = effect["pddl"];
                // Replace whole parameter names, longest first (?point10 before ?point1).
                std::vector<std::pair<std::string, std::string>> params;
                for (std::size_t i = 0; i < action["parameters"].size(); ++i)
                    params.emplace_back(action["parameters"][i]["name"], arguments.at(i));
                std::sort(params.begin(), params.end(),
                          [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
                for (const auto& [name, object] : params) {
                    for (std::size_t at = text.find(name); at != std::string::npos;
                         at = text.find(name, at)) {
                        text.replace(at, name.size(), object);
                        at += object.size();
                    }
                }
                out.insert(text);
            }
        }
        return out;
    }

    static std::multiset<std::string> shown_effects(const json& edge) {
        std::multiset<std::string> out;
        for (const auto& f : edge["add"]) out.insert(f.get<std::string>());
        for (const auto& f : edge["delete"]) out.insert("(not " + f.get<std::string>() + ")");
        for (const auto& n : edge["numeric"]) out.insert(n.get<std::string>());
        return out;
    }
};

TEST_F(EdgeChanges, EveryEdgeOfEveryExampleShowsItsCompiledEffectsAndParameters) {
    const fs::path usecases = fs::path(OPTIO_SOURCE_DIR) / "examples" / "usecases";
    std::size_t checked = 0;
    for (const auto& entry : fs::directory_iterator(usecases)) {
        if (entry.path().extension() != ".yaml") continue;
        SCOPED_TRACE(entry.path().filename().string());
        const json body = compile_text(read_text(entry.path()));
        ASSERT_TRUE(body["ok"]) << body["diagnostics"].dump(2);
        ASSERT_FALSE(body["edges"].empty());
        for (const auto& edge : body["edges"]) {
            SCOPED_TRACE(edge["id"].get<std::string>());
            EXPECT_TRUE(edge["compiled"]);
            EXPECT_EQ(shown_effects(edge), compiled_effects(body["manifest"], edge));
            // The parameters shown are the compiled action's, in its order.
            std::vector<std::string> shown, compiled;
            for (const auto& p : edge["parameters"]) shown.push_back(p["name"]);
            for (const auto& action : body["manifest"]["actions"])
                if (action["action"] == edge["action"])
                    for (const auto& p : action["parameters"]) compiled.push_back(p["name"]);
            EXPECT_EQ(shown, compiled);
            ++checked;
        }
    }
    EXPECT_GT(checked, 40u);
}

constexpr const char* kHandler = R"(name: probe
robot: clarc
types:
  - name: point
  - name: patient
objects:
  - name: base
    type: point
  - name: hall
    type: point
  - name: p1
    type: patient
predicates:
  - name: robot_at
    parameters: [point]
  - name: holding_call
    parameters: [patient]
  - name: call_cancelled
    parameters: [patient]
states:
  - id: calling
    facts:
      - (robot_at hall)
      - (holding_call p1)
  - id: cancelled
    facts:
      - (robot_at hall)
      - (holding_call p1)
      - (call_cancelled p1)
  - id: at_base
    facts:
      - (robot_at base)
actions:
  - id: go_home
    name: move
    source: calling
    target: at_base
  - id: give_up
    name: give_up
    source: cancelled
    target: at_base
events:
  - predicate: call_cancelled
    recovery: handlers
problems:
  - name: main
    initial:
      - (robot_at hall)
      - (holding_call p1)
    goals:
      - (robot_at base)
)";

// A source fact the target lacks is not deleted unless the target restates
// its predicate (the studio used to show "- (holding_call p1)").
TEST_F(EdgeChanges, AFactTheTargetOnlyLacksIsNotShownDeleted) {
    const json body = compile_text(kHandler);
    const json* go_home = edge_named(body, "go_home");
    ASSERT_NE(go_home, nullptr) << body.dump(2);
    EXPECT_EQ((*go_home)["add"], json::array({"(robot_at base)"}));
    EXPECT_EQ((*go_home)["delete"], json::array({"(robot_at hall)"}));
    EXPECT_EQ((*go_home)["given"], false);
    // Parameters in order of first appearance: source facts, then the added fact.
    std::vector<std::string> objects;
    for (const auto& p : (*go_home)["parameters"]) objects.push_back(p["object"]);
    EXPECT_EQ(objects, (std::vector<std::string>{"hall", "p1", "base"}));
}

// A handler arrow without explicit changes deletes no event: shown as such,
// and the never-cleared error agrees with what is shown.
TEST_F(EdgeChanges, AHandlerArrowShowsThatItDoesNotClearTheEvent) {
    const json body = compile_text(kHandler);
    const json* give_up = edge_named(body, "give_up");
    ASSERT_NE(give_up, nullptr);
    EXPECT_EQ((*give_up)["kind"], "handler");
    for (const auto& f : (*give_up)["delete"])
        EXPECT_EQ(f.get<std::string>().find("call_cancelled"), std::string::npos);
    bool never_cleared = false;
    for (const auto& d : body["diagnostics"]) never_cleared |= d["code"] == "usecase.event-never-cleared";
    EXPECT_TRUE(never_cleared);
}

// "changes nothing" is warned exactly when the answer shows no change.
TEST_F(EdgeChanges, NoChangeWarningOnlyForAnArrowShownWithoutChanges) {
    std::string text = kHandler;
    const std::string needle = "    target: at_base\n  - id: give_up";
    text.replace(text.find(needle), needle.size(), "    target: calling\n  - id: give_up");
    const json body = compile_text(text);
    for (const auto& edge : body["edges"]) {
        const bool empty = edge["add"].empty() && edge["delete"].empty() && edge["numeric"].empty();
        bool warned = false;
        for (const auto& d : body["diagnostics"])
            warned |= d["code"] == "usecase.no-change" && d["element"] == edge["id"];
        EXPECT_EQ(empty, warned) << edge.dump();
    }
}

TEST_F(EdgeChanges, AnActionWithoutRuleIsMarked) {
    const json body = compile_text(kHandler);
    for (const auto& edge : body["edges"]) {
        EXPECT_EQ(edge["rules"], 0);
        EXPECT_EQ(edge["needs_rule"], true);
    }
}

}  // namespace
}  // namespace optio::server::testing
