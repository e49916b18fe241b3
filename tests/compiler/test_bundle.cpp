// The bundle: every example compiles, its written domain and problems pass the
// PDDL reader's checks, the rule files round-trip, and the manifest maps PDDL
// back to the drawing. Also the lifting rule, events, requirements and fixed objects.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compiled.h"
#include "compiler/bundle.h"
#include "core/text.h"
#include "rules/reader.h"
#include "rules/writer.h"
#include "usecase/reader.h"

namespace optio::compiler {
namespace {

std::string slurp(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

const char* const EXAMPLES[] = {"announcer.yaml", "videocall.yaml", "videocall-hospital.yaml",
                                "videocall-checkpoint.yaml"};

TEST(Bundle, EveryExampleWritesFilesThatReadBack) {
    for (const char* name : EXAMPLES) {
        SCOPED_TRACE(name);
        auto result = compile_file(testing::example(name), testing::clarc());
        ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
        const auto dir = std::filesystem::path(OPTIO_BINARY_DIR) / "tests/compiler/bundles" / name;
        std::filesystem::remove_all(dir);
        auto written = write_bundle(result.value(), dir.string());
        ASSERT_TRUE(written.ok()) << format_diagnostics(written.diagnostics());
        auto domain = pddl::read_domain(slurp(dir / "domain.pddl"), "domain.pddl");
        ASSERT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
        EXPECT_FALSE(domain.diagnostics().has_errors());
        for (const auto& p : result->problems) {
            auto problem = pddl::read_problem(slurp(dir / p.file), domain.value(), p.file);
            EXPECT_TRUE(problem.ok()) << p.file << "\n" << format_diagnostics(problem.diagnostics());
        }
        for (const char* rules_file : {"high_to_low.rules", "low_to_high.rules"}) {
            const std::string text = slurp(dir / rules_file);
            auto rules = rules::read_rules(text, rules_file);
            ASSERT_TRUE(rules.ok()) << format_diagnostics(rules.diagnostics());
            EXPECT_EQ(rules::write_rules(rules.value()), text);
        }
        EXPECT_TRUE(std::filesystem::exists(dir / "robot/LowActions.csv"));
        EXPECT_TRUE(std::filesystem::exists(dir / "robot/robot.yaml"));
        const auto manifest = nlohmann::json::parse(slurp(dir / "manifest.json"));
        EXPECT_EQ(manifest["actions"].size(), result->domain.actions.size());
        EXPECT_EQ(manifest["sources"][0]["role"], "use case");
        EXPECT_EQ(manifest["manifest_version"], MANIFEST_VERSION);
        EXPECT_EQ(manifest["sources"][0]["sha256"].get<std::string>(),
                  content_hash(slurp(testing::example(name))).substr(7));
        EXPECT_FALSE(manifest["sources"][0].contains("hash"));
        // Plain PDDL: lower-case names only.
        const std::string text = slurp(dir / "domain.pddl");
        EXPECT_EQ(text, to_lower(text));
    }
}

TEST(Bundle, SourceHashesAreSha256) {
    // FIPS 180-2 test vectors.
    EXPECT_EQ(content_hash(""), "sha256:e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(content_hash("abc"), "sha256:ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(content_hash("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "sha256:248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    // Binary content (a NUL byte) is hashed in full.
    EXPECT_NE(content_hash(std::string_view("a\0b", 3)), content_hash("a"));
}

TEST(Bundle, ManifestSourcesReadBackWithTheirAlgorithm) {
    auto result = compile_file(testing::example("announcer.yaml"), testing::clarc());
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    auto sources = read_manifest_sources(manifest_json(result->manifest), "manifest.json");
    ASSERT_TRUE(sources.ok()) << format_diagnostics(sources.diagnostics());
    ASSERT_EQ(sources->size(), result->manifest.sources.size());
    for (std::size_t i = 0; i < sources->size(); ++i) {
        EXPECT_EQ((*sources)[i].hash, result->manifest.sources[i].hash);
        EXPECT_EQ((*sources)[i].hash.rfind("sha256:", 0), 0u);
    }
}

TEST(Bundle, VersionOneManifestsStayReadable) {
    const std::string old_manifest =
        R"({"optio_version":"0.1.0","use_case":"announcer","robot":"clarc",
            "sources":[{"role":"use case","path":"announcer.yaml","hash":"fnv1a64:0123456789abcdef"}]})";
    auto sources = read_manifest_sources(old_manifest, "old/manifest.json");
    ASSERT_TRUE(sources.ok()) << format_diagnostics(sources.diagnostics());
    ASSERT_EQ(sources->size(), 1u);
    EXPECT_EQ((*sources)[0].hash, "fnv1a64:0123456789abcdef");
}

TEST(Bundle, UnreadableManifestSourcesGetALocatedError) {
    struct Case {
        const char* text;
        const char* element;
        const char* says;
    };
    const Case cases[] = {
        {R"({"manifest_version":3,"sources":[]})", "manifest_version", "not supported"},
        {R"({"manifest_version":2,"sources":[{"role":"use case","path":"a.yaml","hash":"fnv1a64:0123456789abcdef"}]})",
         "sources[0]", "needs \"sha256\""},
        {R"({"sources":[{"role":"use case","path":"a.yaml","hash":"md5:00"}]})", "sources[0]",
         "unknown source hash"},
        {R"({"manifest_version":2,"sources":[{"role":"use case","path":"a.yaml","sha256":"abc"}]})",
         "sources[0]", "64 hex digits"},
        {"[1, 2", "", "not a JSON object"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.text);
        auto sources = read_manifest_sources(c.text, "b/manifest.json");
        ASSERT_FALSE(sources.ok());
        const Diagnostic& d = sources.diagnostics().items().front();
        EXPECT_EQ(d.code, "compiler.bundle-manifest");
        EXPECT_EQ(d.span.file, "b/manifest.json");
        EXPECT_EQ(d.element, c.element);
        EXPECT_NE(d.message.find(c.says), std::string::npos) << d.message;
    }
}

TEST(Bundle, ParametersFollowTheOrderOfAppearance) {
    auto result = compile_file(testing::example("videocall.yaml"), testing::clarc());
    ASSERT_TRUE(result.ok());
    const Manifest& m = result->manifest;
    const ActionOrigin* call = m.find_action("call_patient");
    ASSERT_NE(call, nullptr);
    ASSERT_EQ(call->parameters.size(), 2u);
    EXPECT_EQ(call->parameters[0], (std::pair<std::string, std::string>{"?point1", "point"}));
    EXPECT_EQ(call->parameters[1], (std::pair<std::string, std::string>{"?patient1", "patient"}));
    const ActionOrigin* detect = m.find_action("detect_patient");
    ASSERT_NE(detect, nullptr);
    EXPECT_EQ(detect->parameters[0].first, "?patient1");
    EXPECT_EQ(detect->parameters[1].first, "?point1");
}

TEST(Bundle, OneActionPerNameWithEachEdgeBinding) {
    auto result = compile_file(testing::example("videocall.yaml"), testing::clarc());
    ASSERT_TRUE(result.ok());
    const ActionOrigin* move = result->manifest.find_action("move");
    ASSERT_NE(move, nullptr);
    ASSERT_EQ(move->edges.size(), 3u);
    EXPECT_EQ(move->edges[1].edge.str(), "go_to_call_room");
    EXPECT_EQ(move->edges[1].arguments, (std::vector<std::string>{"hall_announce", "hall_call"}));
    const EdgeBinding* step = result->manifest.edge_for("MOVE", {"HALL_CALL", "CHARGING_BASE"});
    ASSERT_NE(step, nullptr);
    EXPECT_EQ(step->edge.str(), "go_back");
    EXPECT_EQ(std::count_if(result->domain.actions.begin(), result->domain.actions.end(),
                            [](const pddl::Action& a) { return a.name == "move"; }),
              1);
}

TEST(Bundle, EventsBlockNominalActionsOnly) {
    auto result = compile_file(testing::example("videocall.yaml"), testing::clarc());
    ASSERT_TRUE(result.ok());
    const std::string domain = pddl::write_domain(result->domain);
    const std::string blocker = "(forall (?ev";
    for (const auto& origin : result->manifest.actions) {
        const bool blocked =
            std::any_of(origin.preconditions.begin(), origin.preconditions.end(),
                        [](const ElementOrigin& e) { return e.origin == "event:call_cancelled"; });
        EXPECT_EQ(blocked, origin.kind == ActionKind::nominal) << origin.action;
    }
    EXPECT_EQ(result->manifest.find_action("cancel_call")->kind, ActionKind::handler);
    EXPECT_NE(domain.find(blocker), std::string::npos);
}

TEST(Bundle, RequirementsFollowUse) {
    auto announcer = compile_file(testing::example("announcer.yaml"), testing::clarc());
    ASSERT_TRUE(announcer.ok());
    EXPECT_NE(pddl::write_domain(announcer->domain).find("(:requirements :strips :typing)"),
              std::string::npos);
    auto checkpoint = compile_file(testing::example("videocall-checkpoint.yaml"), testing::clarc());
    ASSERT_TRUE(checkpoint.ok());
    const auto& r = checkpoint->domain.requirements;
    EXPECT_TRUE(r.has(pddl::Requirement::negative_preconditions));
    EXPECT_TRUE(r.has(pddl::Requirement::universal_preconditions));
    EXPECT_TRUE(r.has(pddl::Requirement::conditional_effects));  // forall deletes of the recovery
    EXPECT_FALSE(r.has(pddl::Requirement::fluents));
}

TEST(Bundle, FixedObjectsStayConstants) {
    auto read = usecase::read_use_case_file(testing::example("announcer.yaml"));
    ASSERT_TRUE(read.ok());
    usecase::UseCase u = read.value();
    for (auto& o : u.objects) {
        if (o.name == "hall_announce") o.fixed = true;
    }
    u.rules = {};
    // The two move edges would lift differently (the hall is a constant in both,
    // on different sides): move lifts the fixed hall instead, and stays one
    // action of two parameters, while the other actions keep the constant.
    auto unified = compile(u, nullptr);
    ASSERT_TRUE(unified.ok()) << format_diagnostics(unified.diagnostics());
    EXPECT_EQ(unified->domain.action(*unified->domain.find_action("move")).parameter_count, 2u);
    EXPECT_EQ(testing::plan_lines(testing::reread(unified.value(), "lunch")),
              (std::vector<std::string>{"0: (MOVE CHARGING_BASE HALL_ANNOUNCE)", "1: (PLAY_SOUND)",
                                        "2: (SAY_MENU)", "3: (MOVE HALL_ANNOUNCE CHARGING_BASE)"}));
    // With distinct names, the hall stays a constant and the actions lose that parameter.
    for (auto& e : u.edges) {
        if (e.id.str() == "go_back") e.action = "go_home";
    }
    auto result = compile(u, nullptr);
    ASSERT_TRUE(result.ok()) << format_diagnostics(result.diagnostics());
    ASSERT_EQ(result->domain.constants.size(), 1u);
    EXPECT_EQ(result->domain.constants[0].name, "hall_announce");
    const pddl::Action& say = result->domain.action(*result->domain.find_action("say_menu"));
    EXPECT_EQ(say.parameter_count, 0u);  // (say_menu) on the constant hall
    auto reread = testing::reread(result.value(), "lunch");
    EXPECT_EQ(reread.domain.constants.size(), 1u);
    EXPECT_EQ(testing::plan_lines(reread),
              (std::vector<std::string>{"0: (MOVE CHARGING_BASE)", "1: (PLAY_SOUND)", "2: (SAY_MENU)",
                                        "3: (GO_HOME CHARGING_BASE)"}));
}

}  // namespace
}  // namespace optio::compiler
