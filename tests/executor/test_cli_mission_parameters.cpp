// `optio run --object/--init/--goal` as a real child process: the extended
// problem is planned and run to the new goal, and a bad argument is a located
// error with exit code 2, before anything is sent to the robot.
#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
const std::string VIDEOCALL = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml";

struct Outcome {
    int exit_code = -1;
    std::string output;
};

// Runs optio with ARGS (already shell-quoted), output and errors together.
Outcome run_optio(const std::string& args) {
    Outcome outcome;
    const std::string command = "'" + OPTIO + "' " + args + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) return outcome;
    std::array<char, 4096> buffer{};
    std::size_t n = 0;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        outcome.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    outcome.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return outcome;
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
