// Loading a mission from a bundle folder: a folder that is no bundle is a
// located input error naming the manifest, never a crash or an empty mission.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "executor/mission_loader.h"

using namespace optio;
using namespace optio::executor;
namespace fs = std::filesystem;

namespace {

fs::path fresh_folder(const std::string& name) {
    const fs::path folder = fs::temp_directory_path() / ("optio-mission-loader-" + name);
    fs::remove_all(folder);
    fs::create_directories(folder);
    return folder;
}

}  // namespace

TEST(MissionLoader, FolderWithoutManifestIsAnIncompleteBundle) {
    const auto folder = fresh_folder("empty");
    const auto loaded = load_mission(folder.string());
    ASSERT_FALSE(loaded.ok());
    const auto& first = loaded.diagnostics().items().front();
    EXPECT_EQ(first.code, "executor.bundle-incomplete");
    EXPECT_EQ(first.span.file, (folder / "manifest.json").string());
    EXPECT_NE(first.message.find("manifest.json"), std::string::npos) << first.message;
    fs::remove_all(folder);
}

TEST(MissionLoader, ManifestThatIsAFolderIsAnIncompleteBundle) {
    // An ifstream opens a directory and reads it as empty; the reader must say what it is.
    const auto folder = fresh_folder("manifest-dir");
    fs::create_directories(folder / "manifest.json");
    const auto loaded = load_mission(folder.string());
    ASSERT_FALSE(loaded.ok());
    const auto& first = loaded.diagnostics().items().front();
    EXPECT_EQ(first.code, "executor.bundle-incomplete");
    EXPECT_EQ(first.element, "directory");
    fs::remove_all(folder);
}

TEST(MissionLoader, MalformedManifestIsReportedWithItsFile) {
    const auto folder = fresh_folder("malformed");
    std::ofstream(folder / "manifest.json") << "{ \"problems\": [";
    const auto loaded = load_mission(folder.string());
    ASSERT_FALSE(loaded.ok());
    const auto& first = loaded.diagnostics().items().front();
    EXPECT_EQ(first.code, "executor.bundle-manifest");
    EXPECT_EQ(first.span.file, (folder / "manifest.json").string());
    fs::remove_all(folder);
}
