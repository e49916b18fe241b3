// The MQTT link through a real mosquitto: command round trip, variables and
// status, duplicates dropped on both sides, malformed and unknown messages
// rejected with a logged reason, retained online/offline status.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include "broker.h"
#include "link_checks.h"
#include "robot/mqtt/mqtt_client.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"
#include "robot/wire/protocol.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;
using mqtt::MqttLink;
using mqtt::RobotEndpoint;

TEST_F(OverTheBroker, CommandRoundTripThroughTheBroker) {
    link.send(LowCommand{"c1", "move", {"hall01"}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
    const CommandResult result = events.finals().front();
    EXPECT_EQ(result.id, "c1");
    EXPECT_EQ(result.outcome, CommandOutcome::done);
    ASSERT_EQ(endpoint.executed().size(), 1u);
    EXPECT_EQ(endpoint.executed()[0].name, "move");
    EXPECT_EQ(endpoint.executed()[0].args, std::vector<std::string>{"hall01"});
    EXPECT_EQ(link.pending(), 0u);
    // The robot's acknowledgement travels too, exactly once.
    EXPECT_EQ(events.all<CommandResult>().size(), 2u);
    EXPECT_EQ(events.all<CommandResult>()[0].outcome, CommandOutcome::accepted);
}

TEST_F(OverTheBroker, FailedCommandCarriesItsReason) {
    link.send(LowCommand{"c1", "fail", {}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::failed);
    EXPECT_EQ(events.finals()[0].reason, "asked to fail");
}

TEST_F(OverTheBroker, VariablesAndStatusReachTheController) {
    robot.publish("battery_level", "17");
    ASSERT_TRUE(events.wait_for_count<VariableUpdate>(1));
    const VariableUpdate update = events.all<VariableUpdate>().front();
    EXPECT_EQ(update.name, "battery_level");
    EXPECT_EQ(update.value, "17");
    EXPECT_GT(update.timestamp_ms, 0);
    ASSERT_TRUE(events.wait_for_count<RobotStatus>(1));
    EXPECT_EQ(events.all<RobotStatus>().front().state, RobotState::online);
}

TEST_F(OverTheBroker, ALateControllerCatchesUpWithTheRobotsVariables) {
    robot.publish("person_detected", "true");
    ASSERT_TRUE(events.wait_for_count<VariableUpdate>(1));
    EventLog late_events;
    MqttLink late(settings_for(broker, "clarc1"));
    late.set_event_handler(late_events.handler());
    late.connect();  // sends a sync request: the robot republishes what it knows
    ASSERT_TRUE(late_events.wait_for_count<VariableUpdate>(1));
    EXPECT_EQ(late_events.all<VariableUpdate>().front().value, "true");
    late.disconnect();
}

TEST_F(OverTheBroker, DuplicateCommandsRunOnceAndGetTheirResultAgain) {
    RawClient raw(broker, {"optio/clarc1/result"});
    const std::string command = wire::encode(LowCommand{"dup1", "say", {"hello"}});
    raw.publish("optio/clarc1/cmd", command);
    ASSERT_TRUE(wait_until([&] { return raw.received().size() >= 2; }));  // accepted, done
    raw.publish("optio/clarc1/cmd", command);
    ASSERT_TRUE(wait_until([&] { return raw.received().size() >= 3; }));  // done again
    EXPECT_EQ(endpoint.executed().size(), 1u);
    EXPECT_EQ(endpoint.duplicates(), 1u);
    EXPECT_NE(raw.received().back().second.find("\"outcome\":\"done\""), std::string::npos);
}

TEST_F(OverTheBroker, DuplicateResultsAreDeliveredOnce) {
    link.send(LowCommand{"c1", "say", {}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
    RawClient raw(broker, {});
    raw.publish("optio/clarc1/result", wire::encode(CommandResult{"c1", CommandOutcome::done, ""}));
    raw.publish("optio/clarc1/result", R"({"v":1,"type":"result","id":"never-sent","outcome":"done"})");
    ASSERT_TRUE(events.wait_for_count<MalformedMessage>(1));
    EXPECT_EQ(events.finals().size(), 1u);  // the duplicate of c1 was dropped silently
    EXPECT_NE(events.all<MalformedMessage>()[0].reason.find("unknown command id 'never-sent'"),
              std::string::npos);
}

TEST_F(OverTheBroker, MalformedMessagesToTheControllerAreReportedWithAReason) {
    RawClient raw(broker, {});
    raw.publish("optio/clarc1/vars", "{\"v\":1,\"type\":\"variable\",\"name\":\"x\"}");
    raw.publish("optio/clarc1/result", "garbage");
    raw.publish("optio/clarc1/vars", R"({"v":1,"type":"teleport","to":"mars"})");
    raw.publish("optio/clarc1/vars", wire::encode(CommandResult{"zz", CommandOutcome::done, ""}));
    ASSERT_TRUE(events.wait_for_count<MalformedMessage>(4));
    const auto malformed = events.all<MalformedMessage>();
    EXPECT_EQ(malformed[0].reason, "variable: missing field 'value' [robot.wire.missing-field]");
    EXPECT_EQ(malformed[0].raw, "{\"v\":1,\"type\":\"variable\",\"name\":\"x\"}");
    EXPECT_NE(malformed[1].reason.find("[robot.wire.invalid-json]"), std::string::npos);
    EXPECT_NE(malformed[2].reason.find("unknown message type 'teleport'"), std::string::npos);
    EXPECT_EQ(malformed[3].reason,
              "unexpected 'result' message on optio/clarc1/vars [robot.wire.wrong-topic]");
    // Nothing else reached the executor, and the link keeps working.
    link.send(LowCommand{"c1", "say", {}});
    EXPECT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
}

TEST_F(OverTheBroker, MalformedAndUnknownCommandsAreRejectedByTheRobotWithALoggedReason) {
    RawClient raw(broker, {"optio/clarc1/result"});
    raw.publish("optio/clarc1/cmd",
                "{\"v\":1,\"type\":\"command\",\"id\":\"bad1\",\"name\":\"move\",\"args\":[3]}");
    raw.publish("optio/clarc1/cmd", R"({"v":1,"type":"selfdestruct"})");
    raw.publish("optio/clarc1/cmd", "not json at all");
    ASSERT_TRUE(endpoint_logged("rejected message: command: args[0] must be a string, got integer"));
    ASSERT_TRUE(endpoint_logged("unknown message type 'selfdestruct'"));
    ASSERT_TRUE(endpoint_logged("[robot.wire.invalid-json]"));
    EXPECT_EQ(endpoint.rejected().size(), 3u);
    EXPECT_TRUE(endpoint.executed().empty());
    // The identifiable bad command is answered as failed so that no controller waits for it.
    ASSERT_TRUE(wait_until([&] { return !raw.received().empty(); }));
    const std::string answer = raw.received().front().second;
    EXPECT_NE(answer.find("\"id\":\"bad1\""), std::string::npos);
    EXPECT_NE(answer.find("\"outcome\":\"failed\""), std::string::npos);
}

TEST_F(OverTheBroker, StopReachesTheRobot) {
    link.stop();
    EXPECT_TRUE(wait_until([&] { return robot.stops() == 1; }));
    EXPECT_TRUE(endpoint_logged("stop requested"));
}

TEST_F(OverTheBroker, StatusIsRetainedAndShowsTheCurrentCommandThenOfflineAfterStop) {
    RawClient first(broker, {"optio/+/status"});
    ASSERT_TRUE(wait_until([&] { return !first.received().empty(); }));  // retained: arrives at once
    EXPECT_NE(first.received().front().second.find("\"state\":\"online\""), std::string::npos);
    endpoint.stop();
    RawClient later(broker, {"optio/+/status"});
    ASSERT_TRUE(wait_until([&] { return !later.received().empty(); }));
    const std::string retained = later.received().back().second;
    EXPECT_NE(retained.find("\"state\":\"offline\""), std::string::npos);
    EXPECT_NE(retained.find("\"detail\":\"stopped\""), std::string::npos);
}

// Regression: the network loop used select(), which fails for descriptors above
// 1024, so a process holding a few hundred links (a fleet controller) broke.
TEST(ManyDescriptors, ALinkWorksWhenItsSocketIsAboveDescriptor1024) {
    rlimit limit{};
    ::getrlimit(RLIMIT_NOFILE, &limit);
    if (limit.rlim_cur < 1300) GTEST_SKIP() << "needs ulimit -n of at least 1300";
    std::vector<int> filler;
    while (filler.empty() || filler.back() < 1100)
        filler.push_back(::open("/dev/null", O_RDONLY | O_CLOEXEC));
    {
        Broker broker(false);
        EchoRobot robot;
        EventLog events;
        RobotEndpoint endpoint(settings_for(broker, "high"), robot);
        endpoint.start();
        MqttLink link(settings_for(broker, "high"));
        link.set_event_handler(events.handler());
        link.connect();
        link.send(LowCommand{"c1", "move", {"hall01"}});
        EXPECT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
        link.disconnect();
        endpoint.stop();
    }
    for (const int fd : filler) ::close(fd);
}

}  // namespace
}  // namespace optio::robot::testing
