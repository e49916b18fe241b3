// `optio run --param NAME=VALUE` as a real child process: the problem's
// declared parameters are bound (videocall's patient and hall), the mission
// runs for the given patient in the given hall, and a wrong type or an
// unknown parameter is a located error with exit code 2, before anything is
// sent to the robot.
#include <string>

#include <gtest/gtest.h>

#include "run_command.h"

namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
const std::string VIDEOCALL = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml";

optio::testing::CommandOutcome run_optio(const std::string& args) {
    return optio::testing::run_command(optio::testing::shell_quote(OPTIO) + " run '" + VIDEOCALL +
                                       "' --virtual-time --no-history " + args + " 2>&1");
}

}  // namespace

TEST(CliProblemParameters, ACallForAnaInTheTvHallRunsToItsGoals) {
    const auto run = run_optio("--param patient=ana --param hall=hall_tv");
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("CALL_PATIENT ana IN hall_tv"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("patient01"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("goals reached"), std::string::npos) << run.output;
}

TEST(CliProblemParameters, AnObjectOfTheWrongTypeIsLocatedAtItsValue) {
    const auto run = run_optio("--param hall=hall_tv --param patient=charging_base");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("--param:2:9"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("usecase.wrong-parameter-type"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("robot:"), std::string::npos) << "nothing is sent: " << run.output;
}

TEST(CliProblemParameters, AnUnknownParameterIsRefused) {
    const auto run = run_optio("--param room=hall_tv");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find("usecase.unknown-parameter"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("parameters: patient, hall"), std::string::npos) << run.output;
}
