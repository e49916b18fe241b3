// The programs a deployment runs, as real processes: `optio robot sim` serving
// the simulated robot over MQTT, `optio robots` listing the fleet, and the
// example Python MQTT bridge; the last will marks a killed robot offline.
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "link_checks.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

const std::string PY_BRIDGE = std::string(OPTIO_SOURCE_DIR) + "/examples/bridges/python_bridge.py";

// optio is a build dependency of this test (its CMakeLists.txt): absent means
// a broken build, so the test fails rather than skips.
::testing::AssertionResult optio_built() {
    if (fs::exists(OPTIO)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure()
           << "optio not built at " << OPTIO << " (a build dependency of this test)";
}

struct Deployment : ::testing::Test {
    Broker broker{false};
    fs::path dir = make_temp_dir("optio-cli");
    EventLog events;
    std::unique_ptr<mqtt::MqttLink> link;

    void TearDown() override {
        if (link) link->disconnect();
        fs::remove_all(dir);
    }
    void connect(const std::string& robot) {
        auto settings = mqtt::parse_mqtt_url(broker.url(robot)).value();
        link = std::make_unique<mqtt::MqttLink>(settings);
        link->set_event_handler(events.handler());
        link->connect();
    }
    bool robot_state_is(RobotState state, const std::string& detail = "") {
        return wait_until([&] {
            const auto statuses = events.all<RobotStatus>();
            return !statuses.empty() && statuses.back().state == state &&
                   (detail.empty() || statuses.back().detail == detail);
        });
    }
    std::string describe_statuses() {
        std::string out;
        for (const auto& status : events.all<RobotStatus>())
            out += std::to_string(static_cast<int>(status.state)) + " " + status.detail + "\n";
        return out;
    }
    std::string run(std::vector<std::string> args, int& code) {
        Child child(std::move(args), dir / "run.out");
        code = child.wait();
        return child.output();
    }
};

TEST_F(Deployment, RobotSimWithAnUnreachableBrokerExitsNonZeroWithAClearError) {
    ASSERT_TRUE(optio_built());
    const int closed = free_port();
    int code = 0;
    const std::string out = run({OPTIO, "robot", "sim", "--mqtt",
                                 "mqtt://127.0.0.1:" + std::to_string(closed), "--robot-profile", CLARC},
                                code);
    EXPECT_EQ(code, 31) << out;
    EXPECT_NE(out.find("optio: error: cannot reach MQTT broker 127.0.0.1:" + std::to_string(closed) +
                       ": Connection refused"),
              std::string::npos)
        << out;
}

TEST_F(Deployment, RobotSimServesTheSimulatorOverMqttAndTheFleetListShowsIt) {
    ASSERT_TRUE(optio_built());
    const fs::path log = dir / "executed.jsonl";
    Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc1"), "--robot-profile", CLARC, "--log",
               log.string(), "--heartbeat-ms", "200"},
              dir / "sim.out");
    connect("clarc1");
    ASSERT_TRUE(robot_state_is(RobotState::online)) << sim.output();
    link->send(LowCommand{"c1", "move", {"hall01"}});
    link->send(LowCommand{"c2", "print", {"MOVE TO hall01"}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 2; })) << sim.output();
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::done);
    EXPECT_EQ(events.finals()[1].outcome, CommandOutcome::done);

    int code = 0;
    const std::string listed =
        run({OPTIO, "robots", "--mqtt", "mqtt://127.0.0.1:" + std::to_string(broker.port()), "--json",
             "--wait-ms", "2000"},
            code);
    EXPECT_EQ(code, 0) << listed;
    EXPECT_NE(listed.find("\"robot\": \"clarc1\""), std::string::npos) << listed;
    EXPECT_NE(listed.find("\"state\": \"online\""), std::string::npos) << listed;

    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(), 0) << sim.output();
    EXPECT_TRUE(robot_state_is(RobotState::offline, "stopped")) << describe_statuses() << sim.output();
    std::ifstream in(log);
    std::string first, second, third;
    std::getline(in, first);
    std::getline(in, second);
    EXPECT_NE(first.find("\"id\":\"c1\""), std::string::npos);
    EXPECT_NE(second.find("\"id\":\"c2\""), std::string::npos);
    EXPECT_FALSE(std::getline(in, third));
}

TEST_F(Deployment, AKilledRobotIsMarkedOfflineByItsLastWill) {
    ASSERT_TRUE(optio_built());
    Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc2"), "--robot-profile", CLARC, "--quiet"},
              dir / "sim.out");
    connect("clarc2");
    ASSERT_TRUE(robot_state_is(RobotState::online)) << sim.output();
    sim.signal(SIGKILL);
    sim.wait();
    EXPECT_TRUE(robot_state_is(RobotState::offline, "connection lost"));
    int code = 0;
    const std::string listed =
        run({OPTIO, "robots", "--mqtt", "mqtt://127.0.0.1:" + std::to_string(broker.port())}, code);
    EXPECT_EQ(code, 0);
    EXPECT_NE(listed.find("0 of 1 robots online"), std::string::npos) << listed;
    EXPECT_NE(listed.find("clarc2"), std::string::npos) << listed;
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

TEST_F(Deployment, TheAnnouncerRunsEndToEndOverMqttExactlyAsOnTheInProcessSimulator) {
    ASSERT_TRUE(optio_built());
    const std::string announcer = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml";
    int code = 0;
    const std::string local =
        run({OPTIO, "run", announcer, "--robot", "sim", "--no-history", "--virtual-time"}, code);
    ASSERT_EQ(code, 0) << local;

    const fs::path log = dir / "executed.jsonl";
    Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc"), "--robot-profile", CLARC, "--log",
               log.string()},
              dir / "sim.out");
    connect("clarc");
    ASSERT_TRUE(robot_state_is(RobotState::online)) << sim.output();
    const std::string remote =
        run({OPTIO, "run", announcer, "--robot", broker.url("clarc"), "--no-history"}, code);
    EXPECT_EQ(code, 0) << remote;
    EXPECT_NE(remote.find("goals reached"), std::string::npos) << remote;
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(), 0);

    // The robot behind the broker did exactly what the in-process simulator did.
    const auto expected = robot_lines(local);
    ASSERT_FALSE(expected.empty()) << local;
    EXPECT_EQ(robot_lines(sim.output()), expected) << sim.output();
    // And its own log shows each command once.
    std::ifstream in(log);
    std::set<std::string> ids;
    std::size_t lines = 0;
    for (std::string line; std::getline(in, line); ++lines) {
        const auto at = line.find("\"id\":\"");
        ids.insert(line.substr(at, line.find('"', at + 6) - at));
    }
    EXPECT_EQ(lines, expected.size());
    EXPECT_EQ(ids.size(), lines);
}

TEST_F(Deployment, TheCancelledVideocallReplansOverMqttAndTheRobotReturnsToItsBase) {
    ASSERT_TRUE(optio_built());
    const std::string videocall = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml";
    const std::string scenario =
        std::string(OPTIO_SOURCE_DIR) + "/examples/scenarios/videocall-call-cancelled.yaml";
    int code = 0;
    const std::string local = run(
        {OPTIO, "run", videocall, "--robot", "sim", "--scenario", scenario, "--no-history", "--virtual-time"},
        code);
    ASSERT_EQ(code, 0) << local;

    Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc"), "--robot-profile", CLARC, "--scenario",
               scenario},
              dir / "sim.out");
    connect("clarc");
    ASSERT_TRUE(robot_state_is(RobotState::online)) << sim.output();
    const std::string remote =
        run({OPTIO, "run", videocall, "--robot", broker.url("clarc"), "--no-history"}, code);
    EXPECT_EQ(code, 0) << remote;
    EXPECT_NE(remote.find("replan"), std::string::npos) << remote;
    EXPECT_NE(remote.find("goals reached"), std::string::npos) << remote;
    sim.signal(SIGTERM);
    EXPECT_EQ(sim.wait(), 0);
    const auto robot = robot_lines(sim.output());
    EXPECT_EQ(robot, robot_lines(local)) << sim.output();
    ASSERT_FALSE(robot.empty());
    EXPECT_EQ(robot.back(), "robot: move(\"charging_base\")");
}

TEST_F(Deployment, TheAnnouncerRunsEndToEndThroughTheExampleProcessBridge) {
    ASSERT_TRUE(optio_built());
    const std::string announcer = std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/announcer.yaml";
    const std::string bridge = "process:/usr/bin/python3 " + std::string(OPTIO_SOURCE_DIR) +
                               "/examples/bridges/jsonl_bridge.py clarc";
    int code = 0;
    const std::string out = run({OPTIO, "run", announcer, "--robot", bridge, "--no-history"}, code);
    EXPECT_EQ(code, 0) << out;
    EXPECT_NE(out.find("goals reached"), std::string::npos) << out;
    EXPECT_NE(out.find("[bridge] [jsonl_bridge] driving from hall_announce to charging_base"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("[bridge] [jsonl_bridge] stdin closed, bye"), std::string::npos) << out;
}

TEST_F(Deployment, ThePythonExampleBridgeSpeaksTheProtocol) {
    Child bridge(
        {"/usr/bin/python3", PY_BRIDGE, "--port", std::to_string(broker.port()), "--robot", "pyrobot"},
        dir / "bridge.out");
    connect("pyrobot");
    ASSERT_TRUE(robot_state_is(RobotState::online)) << bridge.output();
    link->send(LowCommand{"p1", "move", {"hall02"}});
    link->send(LowCommand{"p2", "say", {"hello", "Maria"}});
    link->send(LowCommand{"p3", "juggle", {}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 3; })) << bridge.output();
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::done);
    EXPECT_EQ(events.finals()[2].outcome, CommandOutcome::failed);
    EXPECT_EQ(events.finals()[2].reason, "this robot has no low-level action juggle/0");
    ASSERT_TRUE(wait_until([&] {
        const auto updates = events.all<VariableUpdate>();
        return !updates.empty() && updates.back().name == "battery_level" && updates.back().value == "99";
    }));
    bridge.signal(SIGKILL);
    bridge.wait();
    EXPECT_TRUE(robot_state_is(RobotState::offline, "connection lost"));
    EXPECT_NE(bridge.output().find("[robot] saying: hello Maria"), std::string::npos) << bridge.output();
}

}  // namespace
}  // namespace optio::robot::testing
