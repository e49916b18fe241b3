// A bundle's manifest.json that is truncated, holds a number out of double
// range, or has the wrong shape is refused with executor.bundle-manifest at
// manifest.json:line:col (issue 17: the error used to be nlohmann's text, and
// a wrong shape threw out of the loader).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "executor/mission_loader.h"

namespace fs = std::filesystem;
using namespace optio;
using namespace optio::executor;

namespace {

const std::string FIXTURES = std::string(OPTIO_SOURCE_DIR) + "/tests/executor/fixtures/";
const std::string GOOD_MANIFEST =
    R"J({"use_case": "announcer", "problems": [{"name": "lunch", "file": "problem-lunch.pddl"}],
  "actions": [], "predicates": [], "fallback": ["(robot_at charging_base)"]})J";

class Bundle {
public:
    explicit Bundle(const std::string& manifest) {
        root_ = fs::temp_directory_path() /
                ("optio-manifest-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
        fs::remove_all(root_);
        fs::create_directories(root_ / "robot");
        fs::copy_file(FIXTURES + "announcer_domain.pddl", root_ / "domain.pddl");
        fs::copy_file(FIXTURES + "announcer_problem.pddl", root_ / "problem-lunch.pddl");
        fs::copy_file(FIXTURES + "announcer.rules", root_ / "high_to_low.rules");
        std::ofstream(root_ / "low_to_high.rules") << "";
        for (const auto& entry :
             fs::directory_iterator(std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc"))
            fs::copy_file(entry.path(), root_ / "robot" / entry.path().filename());
        std::ofstream(root_ / "manifest.json") << manifest;
    }
    ~Bundle() { fs::remove_all(root_); }
    [[nodiscard]] std::string path() const { return root_.string(); }
    [[nodiscard]] std::string manifest() const { return (root_ / "manifest.json").string(); }

private:
    fs::path root_;
    static inline int counter_ = 0;
};

Diagnostic load_error(const Bundle& bundle) {
    const auto loaded = load_mission(bundle.path(), "", "");
    EXPECT_FALSE(loaded.ok());
    if (loaded.ok()) return {};
    return loaded.diagnostics().items().front();
}

}  // namespace

TEST(ManifestErrors, TheGoodManifestLoads) {
    Bundle bundle(GOOD_MANIFEST);
    const auto loaded = load_mission(bundle.path(), "", "");
    EXPECT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics());
}

TEST(ManifestErrors, ATruncatedManifestIsLocated) {
    Bundle bundle(GOOD_MANIFEST.substr(0, GOOD_MANIFEST.find("\"fallback\"")));
    const auto d = load_error(bundle);
    EXPECT_EQ(d.code, "executor.bundle-manifest");
    EXPECT_EQ(d.span.to_string(), bundle.manifest() + ":2:36");
    EXPECT_EQ(d.message.find("[json.exception"), std::string::npos) << d.message;
    EXPECT_NE(d.message.find("not valid JSON"), std::string::npos) << d.message;
}

TEST(ManifestErrors, ANumberOutOfRangeIsLocatedAtTheNumber) {
    Bundle bundle("{\"use_case\": \"announcer\",\n \"manifest_version\": 1e999}");
    const auto d = load_error(bundle);
    EXPECT_EQ(d.code, "executor.bundle-manifest");
    EXPECT_EQ(d.span.to_string(), bundle.manifest() + ":2:22");
    EXPECT_NE(d.message.find("1e999 is out of range"), std::string::npos) << d.message;
}

TEST(ManifestErrors, AWrongShapeIsAnErrorNotAnException) {
    for (const std::string& manifest :
         {std::string("[1, 2]"), std::string(R"({"problems": [{"name": 7, "file": "p.pddl"}]})"),
          std::string(R"({"problems": "lunch"})"), std::string(R"({"problems": [], "fallback": [1]})"),
          std::string(R"({"use_case": 1})")}) {
        SCOPED_TRACE(manifest);
        Bundle bundle(manifest);
        Diagnostic d;
        ASSERT_NO_THROW(d = load_error(bundle));
        EXPECT_EQ(d.code, "executor.bundle-manifest");
        EXPECT_EQ(d.span.file, bundle.manifest());
        EXPECT_NE(d.message.find("malformed manifest"), std::string::npos) << d.message;
    }
}
