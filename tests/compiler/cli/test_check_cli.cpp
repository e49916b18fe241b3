// `optio check USECASE --json` as the studio and scripts run it: a real
// process, the shared JSON diagnostic shape, the documented exit bands.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "run_command.h"

namespace {

struct Outcome {
    int exit_code = -1;
    std::string out;
};

Outcome optio_check(const std::string& use_case, const std::string& robot_dir) {
    const std::string command = "'" + std::string(OPTIO_BINARY_DIR) + "/src/cli/optio' check '" + use_case +
                                "' --robot-dir '" + robot_dir + "' --json 2>/dev/null";
    const auto child = optio::testing::run_command(command);
    return Outcome{child.exit_code, child.output};
}

const std::string CLARC = std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";

TEST(CheckCli, CleanExampleExitsZeroWithNoErrors) {
    const Outcome run =
        optio_check(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml", CLARC);
    EXPECT_EQ(run.exit_code, 0);
    const auto json = nlohmann::json::parse(run.out);
    EXPECT_TRUE(json.at("ok").get<bool>());
    for (const auto& d : json.at("diagnostics")) EXPECT_NE(d.at("severity"), "error") << d.dump();
}

TEST(CheckCli, BadUseCaseExitsTwoWithTheLocatedDiagnostic) {
    const std::string file =
        std::string(OPTIO_SOURCE_DIR) + "/tests/compiler/usecases/usecase_error_unknown_low_action.yaml";
    const Outcome run = optio_check(file, CLARC);
    EXPECT_EQ(run.exit_code, 2);
    const auto json = nlohmann::json::parse(run.out);
    EXPECT_FALSE(json.at("ok").get<bool>());
    bool found = false;
    for (const auto& d : json.at("diagnostics")) {
        if (d.at("code") != "rules.unknown-low-action") continue;
        found = true;
        EXPECT_EQ(d.at("line"), 61);
        EXPECT_EQ(d.at("column"), 11);
        // The same shape as `optio pddl check --json` (one converter for every command).
        for (const char* key : {"severity", "file", "end_line", "end_column", "message", "element", "notes"})
            EXPECT_TRUE(d.contains(key)) << key;
    }
    EXPECT_TRUE(found) << run.out;
}

}  // namespace

// Regression: a name that is not valid UTF-8 made `--json` throw in nlohmann's
// dump (internal error, exit 3); now the bad byte is written as U+FFFD.
TEST(CheckCli, InvalidUtf8InTheUseCaseStillGivesJsonAndExitTwo) {
    const auto file =
        std::filesystem::temp_directory_path() / ("optio-bad-utf8-" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << "name: x\xff\nrobot: clarc\n";
    const Outcome run = optio_check(file.string(), CLARC);
    std::filesystem::remove(file);
    EXPECT_EQ(run.exit_code, 2) << run.out;
    const auto json = nlohmann::json::parse(run.out);
    EXPECT_FALSE(json.at("ok").get<bool>());
    EXPECT_NE(run.out.find("x\xef\xbf\xbd"), std::string::npos) << run.out;
}
