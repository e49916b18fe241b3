// `optio run --object/--init/--goal` as a real child process: the extended
// problem is planned and run to the new goal, and a bad argument is a located
// error with exit code 2, before anything is sent to the robot.
#include <string>

#include <gtest/gtest.h>

#include "run_command.h"

namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
const std::string VIDEOCALL = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml";

// Runs optio with ARGS (already shell-quoted), output and errors together.
optio::testing::CommandOutcome run_optio(const std::string& args) {
    return optio::testing::run_command(optio::testing::shell_quote(OPTIO) + " " + args + " 2>&1");
}

const std::string ANA = "--object ana:patient --init '(in_hall ana hall_tv)' --init '(current_patient ana)' ";

}  // namespace

TEST(CliMissionParameters, AnExtendedProblemIsRunToItsNewGoal) {
    const auto run =
        run_optio("run '" + VIDEOCALL + "' --virtual-time --no-history " + ANA + "--goal '(attended ana)'");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("CALL_PATIENT ana IN hall_tv"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("goals reached"), std::string::npos) << run.output;
}

TEST(CliMissionParameters, AnUnknownPredicateInInitIsLocatedAtItsArgument) {
    const auto run = run_optio("run '" + VIDEOCALL + "' --virtual-time --no-history " + ANA +
                               "--init '(in_hal ana hall_tv)' --goal '(attended ana)'");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("--init:3:"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("robot:"), std::string::npos) << "nothing is sent: " << run.output;
}

TEST(CliMissionParameters, AnUnreachableGoalIsLocatedAtItsArgument) {
    const auto run = run_optio("run '" + VIDEOCALL +
                               "' --virtual-time --no-history --object ana:patient "
                               "--init '(in_hall ana hall_tv)' --goal '(attended ana)'");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("--goal:1:"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("compiler.unreachable-goal"), std::string::npos) << run.output;
}
