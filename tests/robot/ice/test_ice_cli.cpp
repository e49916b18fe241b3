// The programs of an Ice deployment as real processes: `optio robot sim --ice`
// serving the simulated robot as a RoboComp-style agent, `optio run --robot
// ice:...` planning and executing the paper's use cases through it.
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "broker.h"
#include "robot/ice/ice_link.h"

namespace optio::robot::testing {
namespace {

const std::string OPTIO = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio";
const std::string CLARC = std::string(OPTIO_SOURCE_DIR) + "/examples/robots/clarc";
const std::string USECASES = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/";

// optio is a build dependency of this test (its CMakeLists.txt): absent means
// a broken build, so the test fails rather than skips.
::testing::AssertionResult optio_built() {
    if (fs::exists(OPTIO)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "optio not built at " << OPTIO << " (a build dependency of this test)";
}

// The robot's lines ("robot: move(...)") without their timestamps.
std::vector<std::string> robot_lines(const std::string& output) {
    std::vector<std::string> lines;
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);)
        if (const auto at = line.find("] robot: "); at != std::string::npos)
            lines.push_back(line.substr(at + 2));
    return lines;
}

struct IceDeployment : ::testing::Test {
    fs::path dir = make_temp_dir("optio-ice");
    int port = free_port();

    void TearDown() override { fs::remove_all(dir); }
    std::string run(std::vector<std::string> args, int& code, const std::string& name = "run.out") {
        Child child(std::move(args), dir / name);
        code = child.wait();
        return child.output();
    }
    std::string spec() const { return "ice:127.0.0.1:" + std::to_string(port); }
    std::unique_ptr<Child> serve(std::vector<std::string> extra = {}) {
        std::vector<std::string> args{
            OPTIO, "robot", "sim", "--ice", "127.0.0.1:" + std::to_string(port), "--robot-profile", CLARC};
        args.insert(args.end(), extra.begin(), extra.end());
        auto child = std::make_unique<Child>(args, dir / "sim.out");
        // Ready when its log says so (the port may accept a moment before the servant is added).
        EXPECT_TRUE(wait_until([&] { return child->output().find("over Ice at") != std::string::npos; }))
            << child->output();
        return child;
    }
    // The same use case on the in-process simulator in virtual time: the expected robot lines.
    std::vector<std::string> local_lines(const std::string& use_case, const std::string& scenario = "") {
        std::vector<std::string> args{OPTIO, "run",          USECASES + use_case, "--robot",
                                      "sim", "--no-history", "--virtual-time"};
        if (!scenario.empty()) args.insert(args.end(), {"--scenario", scenario});
        int code = 0;
        const std::string out = run(args, code, "local.out");
        EXPECT_EQ(code, 0) << out;
        return robot_lines(out);
    }
};

TEST_F(IceDeployment, TheAnnouncerRunsEndToEndOverIceExactlyAsOnTheInProcessSimulator) {
    ASSERT_TRUE(optio_built());
    const auto expected = local_lines("announcer.yaml");
    ASSERT_FALSE(expected.empty());
    const fs::path log = dir / "executed.jsonl";
    auto sim = serve({"--log", log.string()});
    int code = 0;
    const std::string remote =
        run({OPTIO, "run", USECASES + "announcer.yaml", "--robot", spec(), "--no-history"}, code);
    EXPECT_EQ(code, 0) << remote;
    EXPECT_NE(remote.find("goals reached"), std::string::npos) << remote;
    sim->signal(SIGTERM);
    EXPECT_EQ(sim->wait(), 0) << sim->output();
    // The robot behind the Ice agent did exactly what the in-process simulator did...
    EXPECT_EQ(robot_lines(sim->output()), expected) << sim->output();
    // ...and its own log shows each command once.
    std::ifstream in(log);
    std::set<std::string> ids;
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line); ++lines) {
        const auto at = line.find("\"id\":\"");
        ASSERT_NE(at, std::string::npos) << line;
        ids.insert(line.substr(at, line.find('"', at + 6) - at));
    }
    EXPECT_EQ(lines, expected.size());
    EXPECT_EQ(ids.size(), lines);
    EXPECT_NE(sim->output().find("stopped after " + std::to_string(lines) + " commands"), std::string::npos);
}

TEST_F(IceDeployment, TheCancelledVideocallReplansOverIceAndTheRobotReturnsToItsBase) {
    ASSERT_TRUE(optio_built());
    const std::string scenario =
        std::string(OPTIO_SOURCE_DIR) + "/examples/scenarios/videocall-call-cancelled.yaml";
    const auto expected = local_lines("videocall.yaml", scenario);
    auto sim = serve({"--scenario", scenario});
    int code = 0;
    const std::string remote =
        run({OPTIO, "run", USECASES + "videocall.yaml", "--robot", spec(), "--no-history"}, code);
    EXPECT_EQ(code, 0) << remote;
    EXPECT_NE(remote.find("replan"), std::string::npos) << remote;
    EXPECT_NE(remote.find("goals reached"), std::string::npos) << remote;
    sim->signal(SIGTERM);
    EXPECT_EQ(sim->wait(), 0);
    const auto robot = robot_lines(sim->output());
    EXPECT_EQ(robot, expected) << sim->output();
    ASSERT_FALSE(robot.empty());
    EXPECT_EQ(robot.back(), "robot: move(\"charging_base\")");
}

TEST_F(IceDeployment, AnUnreachableAgentFailsTheRunWithAClearErrorAndExitCode31) {
    ASSERT_TRUE(optio_built());
    int code = 0;
    const std::string out =
        run({OPTIO, "run", USECASES + "announcer.yaml", "--robot", spec(), "--no-history"}, code);
    EXPECT_EQ(code, 31) << out;
    EXPECT_NE(out.find("cannot reach the robot: cannot reach Ice agent lowlevelagent:tcp -h 127.0.0.1 -p " +
                       std::to_string(port) + ": connection refused"),
              std::string::npos)
        << out;
}

TEST_F(IceDeployment, BadIceOptionsAreInputErrors) {
    ASSERT_TRUE(optio_built());
    int code = 0;
    std::string out =
        run({OPTIO, "run", USECASES + "announcer.yaml", "--robot", "ice:host:0", "--no-history"}, code);
    EXPECT_EQ(code, 2) << out;
    EXPECT_NE(out.find("robot.ice.bad-spec"), std::string::npos) << out;
    out = run({OPTIO, "robot", "sim", "--ice", "nowhere", "--robot-profile", CLARC}, code);
    EXPECT_EQ(code, 2) << out;
    EXPECT_NE(out.find("bad Ice endpoint 'nowhere'"), std::string::npos) << out;
    out = run({OPTIO, "robot", "sim", "--ice", "127.0.0.1:1", "--mqtt", "mqtt://127.0.0.1:1",
               "--robot-profile", CLARC},
              code);
    EXPECT_EQ(code, 2) << out;
    EXPECT_NE(out.find("give --mqtt or --ice, not both"), std::string::npos) << out;
}

TEST_F(IceDeployment, AnAgentKilledDuringACommandIsReportedAndThePendingCommandFails) {
    ASSERT_TRUE(optio_built());
    auto sim =
        serve({"--scenario", std::string(OPTIO_SOURCE_DIR) + "/tests/robot/ice/never-answer-move.yaml"});
    EventLog events;
    ice::IceLink link(ice::parse_ice_spec(spec()).value());
    link.set_event_handler(events.handler());
    link.connect();
    link.send(LowCommand{"k1", "move", {"hall01"}});
    link.send(LowCommand{"k2", "juggle", {}});  // not in the CLARC profile
    ASSERT_TRUE(wait_until([&] { return !events.finals().empty(); })) << sim->output();
    EXPECT_EQ(events.finals()[0].id, "k2");
    EXPECT_EQ(events.finals()[0].reason, "this robot has no low-level action juggle/0");
    // The robot has started the move (accepted), and never finishes it.
    ASSERT_TRUE(wait_until([&] { return events.all<CommandResult>().size() == 2; })) << sim->output();
    EXPECT_EQ(events.all<CommandResult>()[0].outcome, CommandOutcome::accepted);
    sim->signal(SIGKILL);
    sim->wait();
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 2; }));
    EXPECT_EQ(events.finals()[1].id, "k1");
    EXPECT_EQ(events.finals()[1].outcome, CommandOutcome::failed);
    EXPECT_EQ(events.finals()[1].reason, "connection to the Ice agent lost (connection lost)");
    EXPECT_EQ(events.all<RobotStatus>().back().state, RobotState::offline);
    link.disconnect();
}

TEST_F(IceDeployment, AnAgentRestartedDuringARunIsReachedAgainAndTheRunFinishes) {
    ASSERT_TRUE(optio_built());
    const fs::path first_log = dir / "first.jsonl";
    auto sim = serve({"--scenario", std::string(OPTIO_SOURCE_DIR) + "/tests/robot/ice/never-answer-move.yaml",
                      "--log", first_log.string()});
    Child run({OPTIO, "run", USECASES + "announcer.yaml", "--robot", spec(), "--no-history"},
              dir / "run.out");
    // The first move never finishes on this robot; kill it while the run waits for it.
    ASSERT_TRUE(wait_until([&] {
        std::ifstream in(first_log);
        return std::string(std::istreambuf_iterator<char>(in), {}).find("\"name\":\"move\"") !=
               std::string::npos;
    }));
    sim->signal(SIGKILL);
    sim->wait();
    auto again = serve({"--quiet"});
    EXPECT_EQ(run.wait(), 0) << run.output();
    const std::string out = run.output();
    EXPECT_NE(out.find("robot offline: connection to the Ice agent lost (connection lost)"),
              std::string::npos)
        << out;
    // Online at the start, offline when killed, online again when the new agent is reached.
    const auto first_online = out.find("robot online");
    ASSERT_NE(first_online, std::string::npos) << out;
    EXPECT_GT(out.rfind("robot online"), out.find("robot offline")) << out;
    EXPECT_NE(out.find("goals reached"), std::string::npos) << out;
    again->signal(SIGTERM);
    EXPECT_EQ(again->wait(), 0);
}

TEST_F(IceDeployment, TwoAgentsCannotShareAPort) {
    ASSERT_TRUE(optio_built());
    auto sim = serve({"--quiet"});
    int code = 0;
    const std::string out =
        run({OPTIO, "robot", "sim", "--ice", "127.0.0.1:" + std::to_string(port), "--robot-profile", CLARC},
            code);
    EXPECT_EQ(code, 31) << out;
    EXPECT_NE(out.find("optio: error: cannot serve the Ice agent on 'tcp -h 127.0.0.1 -p " +
                       std::to_string(port) + "'"),
              std::string::npos)
        << out;
}

}  // namespace
}  // namespace optio::robot::testing
