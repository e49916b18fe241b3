// `optio check` and `optio run` refuse inputs that used to be accepted but
// wrong (issue 17), with a located error and exit code 2: a number out of
// double range in a use case, an mqtt_url whose port is out of range, and an
// empty scenario file.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "run_command.h"

namespace fs = std::filesystem;

namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
const std::string SOURCE = std::string(OPTIO_SOURCE_DIR);

using Outcome = optio::testing::CommandOutcome;

// Runs optio with `args` (no shell quoting needed: the paths have no spaces) and collects its output.
Outcome run_optio(const std::string& args) {
    return optio::testing::run_command(OPTIO + " " + args + " 2>&1");
}

struct TempDir {
    fs::path path = fs::temp_directory_path() / ("optio-check-" + std::to_string(::getpid()));
    TempDir() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

}  // namespace

TEST(CheckLimits, ANumberOutOfDoubleRangeInAUseCaseIsALocatedError) {
    const std::string file = SOURCE + "/tests/usecase/usecases/usecase_error_number_out_of_range.yaml";
    const auto result = run_optio("check " + file + " --robot-dir " + SOURCE + "/examples/robots/clarc");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find(file + ":55:22"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("'1e999' is out of range"), std::string::npos) << result.output;
}

TEST(CheckLimits, AnMqttUrlWithAPortOutOfRangeIsALocatedError) {
    TempDir dir;
    const fs::path robot = dir.path / "clarc";
    fs::copy(SOURCE + "/examples/robots/clarc", robot);
    { std::ofstream(robot / "robot.yaml", std::ios::app) << "  mqtt_url: mqtt://127.0.0.1:99999/clarc\n"; }
    std::ifstream in(robot / "robot.yaml");
    std::string line;
    int number = 0;
    int url_line = 0;
    while (std::getline(in, line)) {
        ++number;
        if (line.find("mqtt_url") != std::string::npos) url_line = number;
    }
    const auto result =
        run_optio("check " + SOURCE + "/examples/usecases/announcer.yaml --robot-dir " + robot.string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find((robot / "robot.yaml").string() + ":" + std::to_string(url_line) + ":13"),
              std::string::npos)
        << result.output;
    EXPECT_NE(result.output.find("port '99999' is not a number between 1 and 65535"), std::string::npos)
        << result.output;
}

TEST(CheckLimits, AnEmptyScenarioFileStopsTheRunWithALocatedError) {
    TempDir dir;
    const fs::path scenario = dir.path / "empty.yaml";
    std::ofstream(scenario) << "# nothing\n";
    const auto result = run_optio("run " + SOURCE +
                                  "/examples/usecases/announcer.yaml --virtual-time --no-history "
                                  "--scenario " +
                                  scenario.string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find(scenario.string() + ":1:1"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("scenario.empty"), std::string::npos) << result.output;
}
