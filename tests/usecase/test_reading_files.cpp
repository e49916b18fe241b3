// Regressions of file reading in the use-case layer: a directory where a file is expected is a
// clear, located error (on Linux an ifstream on a directory opens and reads as empty).
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "usecase/csv.h"
#include "usecase/reader.h"
#include "usecase/robot_profile.h"

namespace optio::usecase {
namespace {

namespace fs = std::filesystem;

// A scratch folder, removed afterwards.
class Scratch {
public:
    Scratch() {
        std::random_device seed;
        path_ = fs::temp_directory_path() / ("optio_usecase_files_" + std::to_string(seed()));
        fs::create_directories(path_);
    }
    ~Scratch() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    [[nodiscard]] const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

TEST(ReadingFiles, DirectoryGivenAsUseCaseFileIsAClearError) {
    const Scratch scratch;
    const fs::path folder = scratch.path() / "announcer.yaml";  // a folder named like a use case
    fs::create_directories(folder);
    const auto result = read_use_case_file(folder.string());
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.diagnostics().size(), 1u);
    const Diagnostic& d = result.diagnostics().items()[0];
    EXPECT_EQ(d.code, "usecase.missing-file");
    EXPECT_EQ(d.severity, Severity::error);
    EXPECT_EQ(d.span.file, folder.string());
    EXPECT_EQ(d.message,
              "cannot read the use case file '" + folder.string() + "': it is a directory, not a file");
}

TEST(ReadingFiles, MissingUseCaseFileSaysSo) {
    const Scratch scratch;
    const fs::path path = scratch.path() / "absent.yaml";
    const auto result = read_use_case_file(path.string());
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items()[0].code, "usecase.missing-file");
    EXPECT_EQ(result.diagnostics().items()[0].message,
              "cannot read the use case file '" + path.string() + "': no such file");
}

TEST(ReadingFiles, DirectoryGivenAsCsvFileNamesTheReason) {
    const Scratch scratch;
    const auto result = read_csv_file(scratch.path().string());
    ASSERT_FALSE(result.ok());
    EXPECT_EQ(result.diagnostics().items()[0].code, "csv.missing-file");
    EXPECT_NE(result.diagnostics().items()[0].message.find("it is a directory, not a file"),
              std::string::npos);
}

TEST(ReadingFiles, DirectoryInPlaceOfAProfileCatalogueIsAnError) {
    const Scratch scratch;
    const std::string minimal =
        std::string(OPTIO_SOURCE_DIR) + "/tests/usecase/robot_profiles/profile_ok_minimal";
    fs::copy(minimal, scratch.path(), fs::copy_options::recursive);
    ASSERT_TRUE(read_robot_profile(scratch.path().string()).ok());  // the copy itself reads clean
    const fs::path catalogue = scratch.path() / "LowActions.csv";
    fs::remove(catalogue);
    fs::create_directories(catalogue);
    const auto result = read_robot_profile(scratch.path().string());
    ASSERT_FALSE(result.ok());
    ASSERT_EQ(result.diagnostics().size(), 1u);
    const Diagnostic& d = result.diagnostics().items()[0];
    EXPECT_EQ(d.code, "profile.missing-file");
    EXPECT_EQ(d.span.file, catalogue.string());
    EXPECT_NE(d.message.find("it is a directory, not a file"), std::string::npos) << d.message;
}

}  // namespace
}  // namespace optio::usecase
