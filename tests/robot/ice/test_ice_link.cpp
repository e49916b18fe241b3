// The Ice link in one process, over a real Ice connection on loopback: an
// IceAgent serves a stand-in robot (EchoRobot) and an IceLink drives it.
#include <gtest/gtest.h>

#include "broker.h"
#include "robot/ice/ice_agent.h"
#include "robot/ice/ice_link.h"
#include "robot/remote_link.h"
#include "robot/sim/scenario.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"

namespace optio::robot::testing {
namespace {

ice::AgentOptions agent_on(int port) {
    ice::AgentOptions options;
    options.endpoints = "tcp -h 127.0.0.1 -p " + std::to_string(port);
    return options;
}

ice::IceSettings link_to(int port) {
    return ice::parse_ice_spec("ice:127.0.0.1:" + std::to_string(port)).value();
}

// The one final result so far is a failure with this reason.
::testing::AssertionResult failed_once(const EventLog& events, const std::string& reason) {
    const auto finals = events.finals();
    if (finals.size() != 1) return ::testing::AssertionFailure() << finals.size() << " final results, not 1";
    if (finals[0].outcome != CommandOutcome::failed) return ::testing::AssertionFailure() << "not a failure";
    if (finals[0].reason != reason) return ::testing::AssertionFailure() << "reason: " << finals[0].reason;
    return ::testing::AssertionSuccess();
}

struct IceRoundTrip : ::testing::Test {
    int port = free_port();
    EchoRobot robot{std::chrono::milliseconds(5)};
    std::unique_ptr<ice::IceAgent> agent;
    EventLog events;
    std::unique_ptr<ice::IceLink> link;

    void SetUp() override {
        ice::AgentOptions options = agent_on(port);
        options.robot = "clarc";
        options.heartbeat = std::chrono::milliseconds(200);
        options.check = [](const LowCommand& command) -> std::string {
            if (command.name == "juggle") return "this robot has no low-level action juggle/0";
            return "";
        };
        agent = std::make_unique<ice::IceAgent>(options, robot);
        agent->start();
        link = std::make_unique<ice::IceLink>(link_to(port));
        link->set_event_handler(events.handler());
        link->connect();
    }
    void TearDown() override {
        link->disconnect();
        agent->stop();
    }
    bool final_count_is(std::size_t count) {
        return wait_until([&] { return events.finals().size() >= count; });
    }
};

TEST_F(IceRoundTrip, CommandsRunAndTheirResultsComeBackThroughTheCallback) {
    EXPECT_EQ(agent->proxy(), "lowlevelagent:tcp -h 127.0.0.1 -p " + std::to_string(port) + " -t 60000");
    // subscribe answers with the robot's status at once (the protocol's sync).
    ASSERT_TRUE(events.wait_for_count<RobotStatus>(1));
    EXPECT_EQ(events.all<RobotStatus>().front().state, RobotState::online);

    link->send(LowCommand{"c1", "move", {"hall01"}});
    link->send(LowCommand{"c2", "fail", {}});
    ASSERT_TRUE(final_count_is(2));
    const auto finals = events.finals();
    EXPECT_EQ(finals[0].id, "c1");
    EXPECT_EQ(finals[0].outcome, CommandOutcome::done);
    EXPECT_EQ(finals[1].id, "c2");
    EXPECT_EQ(finals[1].outcome, CommandOutcome::failed);
    EXPECT_EQ(finals[1].reason, "asked to fail");
    // accepted came first, once per command.
    const auto all = events.all<CommandResult>();
    ASSERT_EQ(all.size(), 4U);
    EXPECT_EQ(all[0].outcome, CommandOutcome::accepted);
    EXPECT_EQ(link->pending(), 0U);
    ASSERT_EQ(robot.received().size(), 2U);
    EXPECT_EQ(robot.received()[0].args, std::vector<std::string>{"hall01"});
}

TEST_F(IceRoundTrip, VariablesArriveAndAStopReachesTheRobot) {
    robot.publish("battery_level", "42");
    ASSERT_TRUE(wait_until([&] {
        const auto updates = events.all<VariableUpdate>();
        return !updates.empty() && updates.back().name == "battery_level" && updates.back().value == "42";
    }));
    // The agent stamps robot-relative times with epoch milliseconds.
    EXPECT_GT(events.all<VariableUpdate>().back().timestamp_ms, 1000000000000);
    // Heartbeats (every 200 ms here) repeat an unchanged status: the link reports it once.
    EXPECT_EQ(events.all<RobotStatus>().size(), 1U);
    link->stop();
    EXPECT_TRUE(wait_until([&] { return robot.stops() == 1; }));
}

TEST_F(IceRoundTrip, ADuplicateCommandIdIsNotRunTwiceButItsResultIsSentAgain) {
    link->send(LowCommand{"d1", "move", {"hall01"}});
    ASSERT_TRUE(final_count_is(1));
    link->send(LowCommand{"d1", "move", {"hall01"}});  // a resend with the same id
    link->send(LowCommand{"d2", "move", {"hall02"}});
    ASSERT_TRUE(final_count_is(3));
    EXPECT_EQ(agent->duplicates(), 1U);
    ASSERT_EQ(agent->executed().size(), 2U);
    EXPECT_EQ(agent->executed()[0].id, "d1");
    EXPECT_EQ(agent->executed()[1].id, "d2");
    // The robot itself saw each id once...
    ASSERT_EQ(robot.received().size(), 2U);
    EXPECT_EQ(robot.received()[1].id, "d2");
    // ...and the resend got the first answer again (the first may have been lost), not a new run.
    const auto finals = events.finals();
    ASSERT_EQ(finals.size(), 3U);
    EXPECT_EQ(finals[1].id, "d1");
    EXPECT_EQ(finals[1].outcome, CommandOutcome::done);
    EXPECT_EQ(finals[2].id, "d2");
    EXPECT_TRUE(events.all<MalformedMessage>().empty());
}

TEST_F(IceRoundTrip, AnUnknownCommandFailsWithTheRobotsReasonAndRunsNothing) {
    link->send(LowCommand{"u1", "juggle", {}});
    ASSERT_TRUE(final_count_is(1));
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::failed);
    EXPECT_EQ(events.finals()[0].reason, "this robot has no low-level action juggle/0");
    EXPECT_TRUE(robot.received().empty());
    EXPECT_TRUE(agent->executed().empty());
}

TEST_F(IceRoundTrip, CommandsWithoutIdOrNameFailWithTheProtocolsCodes) {
    link->send(LowCommand{"", "move", {"hall01"}});
    link->send(LowCommand{"n1", "", {}});
    ASSERT_TRUE(final_count_is(2));
    EXPECT_EQ(events.finals()[0].reason, "command: field 'id' must not be empty [robot.wire.missing-field]");
    EXPECT_EQ(events.finals()[1].id, "n1");
    EXPECT_EQ(events.finals()[1].reason,
              "malformed command: command: field 'name' must not be empty [robot.wire.missing-field]");
    EXPECT_TRUE(robot.received().empty());
}

TEST_F(IceRoundTrip, AnAgentThatShutsDownIsReportedAndPendingCommandsFail) {
    EchoRobot slow(std::chrono::milliseconds(60000));
    const int other = free_port();
    ice::AgentOptions options = agent_on(other);
    auto slow_agent = std::make_unique<ice::IceAgent>(options, slow);
    slow_agent->start();
    EventLog slow_events;
    ice::IceLink slow_link(link_to(other));
    slow_link.set_event_handler(slow_events.handler());
    slow_link.connect();
    slow_link.send(LowCommand{"s1", "move", {"hall01"}});
    ASSERT_TRUE(wait_until([&] { return slow.received().size() == 1; }));
    slow.disconnect();  // lets the agent's robot side stop at once
    slow_agent->stop();
    ASSERT_TRUE(wait_until([&] { return !slow_events.finals().empty(); }));
    EXPECT_EQ(slow_events.finals()[0].id, "s1");
    EXPECT_EQ(slow_events.finals()[0].outcome, CommandOutcome::failed);
    EXPECT_NE(slow_events.finals()[0].reason.find("connection to the Ice agent lost"), std::string::npos)
        << slow_events.finals()[0].reason;
    const auto statuses = slow_events.all<RobotStatus>();
    ASSERT_FALSE(statuses.empty());
    EXPECT_EQ(statuses.back().state, RobotState::offline);
    EXPECT_FALSE(slow_link.connected());
    // A later command fails at once with the reason instead of hanging.
    slow_link.send(LowCommand{"s2", "move", {"hall02"}});
    ASSERT_TRUE(wait_until([&] { return slow_events.finals().size() == 2; }));
    EXPECT_NE(slow_events.finals()[1].reason.find("cannot reach Ice agent"), std::string::npos)
        << slow_events.finals()[1].reason;
    // The agent comes back on the same port: the link reaches it again by itself
    // (backoff up to 2 s) and reports the robot online, so a waiting run resumes.
    EchoRobot again;
    ice::IceAgent restarted(options, again);
    restarted.start();
    ASSERT_TRUE(wait_until([&] {
        return slow_link.connected() && slow_events.all<RobotStatus>().back().state == RobotState::online;
    }));
    slow_link.send(LowCommand{"s3", "move", {"hall03"}});
    ASSERT_TRUE(wait_until([&] { return slow_events.finals().size() == 3; }));
    EXPECT_EQ(slow_events.finals()[2].id, "s3");
    EXPECT_EQ(slow_events.finals()[2].outcome, CommandOutcome::done);
    EXPECT_TRUE(slow_link.connected());
    EXPECT_EQ(slow_events.all<RobotStatus>().back().state, RobotState::online);
    slow_link.disconnect();
}

TEST(IceSimulatedRobot, ScenarioVariablesAndMessagesTheRobotCannotExpressReachThePlanner) {
    auto scenario = sim::read_scenario(
        "variables:\n"
        "  battery_level: 90\n"
        "events:\n"
        "  - when: {after: move}\n"
        "    malformed: [\"{not json\"]\n");
    ASSERT_TRUE(scenario.ok()) << format_diagnostics(scenario.diagnostics());
    SystemClock clock;
    sim::SimulatedRobot simulated(clock, scenario.value());
    SimLink sim_link(simulated);
    const int port = free_port();
    ice::AgentOptions options = agent_on(port);
    ice::IceAgent agent(options, sim_link);
    agent.start();
    EventLog events;
    ice::IceLink link(link_to(port));
    link.set_event_handler(events.handler());
    link.connect();
    // subscribe replays the latest values: the planner starts from the robot's view.
    ASSERT_TRUE(wait_until([&] {
        const auto updates = events.all<VariableUpdate>();
        return !updates.empty() && updates.front().name == "battery_level" && updates.front().value == "90";
    }));
    link.send(LowCommand{"m1", "move", {"hall01"}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::done);
    // What the robot could not express as a result, variable or status arrives as notUnderstood.
    ASSERT_TRUE(wait_until([&] { return !events.all<MalformedMessage>().empty(); }));
    EXPECT_EQ(events.all<MalformedMessage>().front().raw, "{not json");
    link.disconnect();
    agent.stop();
    simulated.shutdown();
}

TEST(IceLinkErrors, AnAgentThatNeverAnswersTheHandshakeTimesOut) {
    EchoRobot robot;
    const int port = free_port();
    ice::AgentOptions options = agent_on(port);
    auto agent = std::make_unique<ice::IceAgent>(options, robot);
    agent->start();
    auto settings = link_to(port);
    settings.connect_timeout = std::chrono::milliseconds(300);
    EventLog events;
    ice::IceLink link(settings);
    link.set_event_handler(events.handler());
    link.connect();
    // The agent goes away and a listener that accepts but never speaks Ice takes its port.
    agent->stop();
    agent.reset();
    const int silent = ::socket(AF_INET, SOCK_STREAM, 0);
    int yes = 1;
    ::setsockopt(silent, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    ASSERT_EQ(::bind(silent, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(::listen(silent, 4), 0);
    ASSERT_TRUE(wait_until([&] { return !link.connected(); }));
    const auto start = std::chrono::steady_clock::now();
    link.send(LowCommand{"f1", "move", {"hall01"}});
    const auto took = std::chrono::steady_clock::now() - start;
    ::close(silent);
    EXPECT_TRUE(failed_once(events, "cannot reach Ice agent lowlevelagent:tcp -h 127.0.0.1 -p " +
                                        std::to_string(port) + ": connection timed out"));
    EXPECT_LT(took, std::chrono::seconds(3));
}

// A robot driver that hangs inside send() until released: the agent's one
// dispatch thread is stuck, as in a frozen component.
class HangingRobot final : public RobotLink {
public:
    void set_event_handler(std::function<void(const RobotEvent&)>) override {}
    void connect() override {}
    void send(const LowCommand&) override {
        std::unique_lock lock(mutex_);
        released_.wait(lock, [this] { return released; });
    }
    void stop() override {}
    void disconnect() override { release(); }
    [[nodiscard]] std::string describe() const override { return "hanging robot"; }
    void release() {
        std::lock_guard lock(mutex_);
        released = true;
        released_.notify_all();
    }

private:
    std::mutex mutex_;
    std::condition_variable released_;
    bool released = false;
};

TEST(IceLinkErrors, AFrozenAgentTimesOutAndTheCommandFailsWithTheReason) {
    HangingRobot robot;
    const int port = free_port();
    ice::IceAgent agent(agent_on(port), robot);
    agent.start();
    auto settings = link_to(port);
    settings.invocation_timeout = std::chrono::milliseconds(300);
    EventLog events;
    ice::IceLink link(settings);
    link.set_event_handler(events.handler());
    link.connect();
    link.send(LowCommand{"t1", "move", {"hall01"}});  // returns after the invocation timeout
    EXPECT_TRUE(failed_once(events, "cannot send to Ice agent lowlevelagent:tcp -h 127.0.0.1 -p " +
                                        std::to_string(port) + ": no answer in time"));
    robot.release();
    link.disconnect();
    agent.stop();
}

TEST(IceLinkErrors, AnUnreachableAgentGivesAClearError) {
    const int port = free_port();  // nobody listens here
    ice::IceLink link(link_to(port));
    try {
        link.connect();
        FAIL() << "connect() to a closed port succeeded";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()), "cannot reach Ice agent lowlevelagent:tcp -h 127.0.0.1 -p " +
                                                 std::to_string(port) + ": connection refused");
    }
}

TEST(IceLinkErrors, AWrongIdentityIsNamed) {
    EchoRobot robot;
    const int port = free_port();
    ice::AgentOptions options = agent_on(port);
    ice::IceAgent agent(options, robot);
    agent.start();
    ice::IceLink link(ice::parse_ice_spec("ice:laser:tcp -h 127.0.0.1 -p " + std::to_string(port)).value());
    try {
        link.connect();
        FAIL() << "connect() to a missing identity succeeded";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()), "cannot reach Ice agent laser:tcp -h 127.0.0.1 -p " +
                                                 std::to_string(port) + ": no Ice object 'laser' there");
    }
}

TEST(IceLinkErrors, SpecsAndEndpointsAreParsedOrExplained) {
    EXPECT_EQ(ice::parse_ice_spec("ice:robot.local:10000").value().proxy,
              "lowlevelagent:tcp -h robot.local -p 10000");
    EXPECT_EQ(ice::parse_ice_spec("ice:clarc:tcp -h 10.0.0.5 -p 10000").value().proxy,
              "clarc:tcp -h 10.0.0.5 -p 10000");
    auto bad = [](const char* spec, const std::string& message) {
        auto parsed = ice::parse_ice_spec(spec);
        ASSERT_FALSE(parsed.ok()) << spec;
        EXPECT_EQ(parsed.diagnostics().items()[0].code, "robot.ice.bad-spec");
        EXPECT_EQ(parsed.diagnostics().items()[0].message, message);
    };
    bad("ice:host:99999", "bad Ice link 'ice:host:99999': port '99999' is not a number between 1 and 65535");
    bad("ice::10000", "bad Ice link 'ice::10000': missing host (expected ice:HOST:PORT)");
    bad("ice:justahost",
        "bad Ice link 'ice:justahost': expected ice:HOST:PORT or ice:IDENTITY:ENDPOINTS, e.g. "
        "ice:lowlevelagent:tcp -h 127.0.0.1 -p 10000");

    EXPECT_EQ(ice::parse_ice_endpoint("0.0.0.0:10000").value(), "tcp -h 0.0.0.0 -p 10000");
    EXPECT_EQ(ice::parse_ice_endpoint("default -p 10000").value(), "default -p 10000");
    auto endpoint = ice::parse_ice_endpoint("localhost:x");
    ASSERT_FALSE(endpoint.ok());
    EXPECT_EQ(endpoint.diagnostics().items()[0].code, "robot.ice.bad-endpoint");

    auto link = make_remote_link("ice:127.0.0.1:10000");
    ASSERT_TRUE(link.ok()) << format_diagnostics(link.diagnostics());
    EXPECT_EQ(link.value()->describe(), "ice:lowlevelagent:tcp -h 127.0.0.1 -p 10000");
    EXPECT_TRUE(is_remote_link("ice:127.0.0.1:10000"));
}

TEST(IceLinkErrors, APortInUseIsAClearErrorForTheAgent) {
    EchoRobot robot;
    const int port = free_port();
    ice::AgentOptions options = agent_on(port);
    ice::IceAgent first(options, robot);
    first.start();
    EchoRobot other_robot;
    ice::IceAgent second(options, other_robot);
    try {
        second.start();
        FAIL() << "two agents on one port";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(
            std::string(error.what())
                .find("cannot serve the Ice agent on 'tcp -h 127.0.0.1 -p " + std::to_string(port) + "'"),
            std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace optio::robot::testing
