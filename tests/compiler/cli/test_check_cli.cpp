// `optio check USECASE --json` as the studio and scripts run it: a real
// process, the shared JSON diagnostic shape, the documented exit bands.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
