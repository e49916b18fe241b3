// The process link with real child processes: a round trip with the example
// JSON-lines bridge, a bridge that crashes (reported, pending commands
// failed), a bridge that cannot start or stays silent, bad lines rejected.
#include <sstream>

#include <gtest/gtest.h>

#include "broker.h"
#include "link_checks.h"
#include "robot/process/process_link.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;
using process::ProcessLink;
using process::ProcessOptions;

const std::string EXAMPLE_BRIDGE = std::string(OPTIO_SOURCE_DIR) + "/examples/bridges/jsonl_bridge.py";
const std::string HELLO = R"({"v":1,"type":"status","robot":"t","state":"online"})";

TEST(ProcessLink, RoundTripWithTheExampleBridge) {
    EventLog events;  // outlives the link, which delivers into it
    ProcessOptions options;
    options.argv = {"python3", EXAMPLE_BRIDGE, "clarc1"};
    std::ostringstream bridge_stderr;
    options.stderr_out = &bridge_stderr;
    ProcessLink link(options);
    link.set_event_handler(events.handler());
    link.connect();
    ASSERT_TRUE(events.wait_for_count<VariableUpdate>(1));
    EXPECT_EQ(events.all<VariableUpdate>()[0].name, "battery_level");
    EXPECT_EQ(events.all<VariableUpdate>()[0].value, "100");

    link.send(LowCommand{"c1", "move", {"hall01"}});
    link.send(LowCommand{"c2", "say", {"lunch is ready"}});
    link.send(LowCommand{"c3", "fly", {"moon"}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 3; }));
    const auto finals = events.finals();
    EXPECT_EQ(finals[0].id, "c1");
    EXPECT_EQ(finals[0].outcome, CommandOutcome::done);
    EXPECT_EQ(finals[1].outcome, CommandOutcome::done);
    EXPECT_EQ(finals[2].outcome, CommandOutcome::failed);
    EXPECT_EQ(finals[2].reason, "this robot has no low-level action fly/1");
    ASSERT_TRUE(events.wait_for_count<VariableUpdate>(2));  // the move drained the battery
    EXPECT_EQ(events.all<VariableUpdate>()[1].value, "99");
    EXPECT_TRUE(events.all<MalformedMessage>().empty());
    link.disconnect();  // closes its stdin: the bridge says goodbye and exits
    EXPECT_NE(bridge_stderr.str().find("[bridge] [jsonl_bridge] saying: lunch is ready"), std::string::npos);
    EXPECT_NE(bridge_stderr.str().find("stdin closed, bye"), std::string::npos);
    EXPECT_TRUE(events.all<RobotStatus>().size() == 1);  // online only: a requested exit is no death
}

TEST(ProcessLink, ACrashingBridgeIsReportedAndItsPendingCommandsFail) {
    EventLog events;  // outlives the link, which delivers into it
    ProcessLink link(
        shell("echo '" + HELLO + "'; read line; echo 'Traceback: robot SDK exploded' >&2; exit 3"));
    link.set_event_handler(events.handler());
    link.connect();
    link.send(LowCommand{"c1", "move", {"hall01"}});
    ASSERT_TRUE(
        wait_until([&] { return events.finals().size() == 1 && events.all<RobotStatus>().size() == 2; }));
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::failed);
    EXPECT_EQ(events.finals()[0].reason,
              "robot bridge exited with code 3; last stderr: | Traceback: robot SDK exploded");
    const RobotStatus offline = events.all<RobotStatus>().back();
    EXPECT_EQ(offline.state, RobotState::offline);
    EXPECT_EQ(offline.detail, events.finals()[0].reason);
    EXPECT_FALSE(link.alive());
    // A command sent after the death fails at once instead of waiting forever.
    link.send(LowCommand{"c2", "say", {}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 2; }));
    EXPECT_EQ(events.finals()[1].reason, "robot bridge is not running");
}

TEST(ProcessLink, ABridgeKilledByASignalIsReported) {
    EventLog events;  // outlives the link, which delivers into it
    ProcessLink link(shell("echo '" + HELLO + "'; exec sleep 30"));
    link.set_event_handler(events.handler());
    link.connect();
    ::kill(link.pid(), SIGSEGV);
    ASSERT_TRUE(wait_until([&] { return events.all<RobotStatus>().size() == 2; }));
    EXPECT_EQ(events.all<RobotStatus>().back().detail,
              "robot bridge was killed by signal 11 (Segmentation fault)");
}

TEST(ProcessLink, ABridgeThatCannotStartOrDiesAtOnceIsAClearError) {
    ProcessOptions missing;
    missing.argv = {"no-such-bridge-program-optio"};
    ProcessLink absent(missing);
    EXPECT_THROW(
        {
            try {
                absent.connect();
            } catch (const std::runtime_error& error) {
                EXPECT_STREQ(
                    error.what(),
                    "cannot start robot bridge 'no-such-bridge-program-optio': No such file or directory");
                throw;
            }
        },
        std::runtime_error);

    ProcessLink early(shell("echo 'config file missing' >&2; exit 2"));
    try {
        early.connect();
        FAIL() << "connect() succeeded";
    } catch (const std::runtime_error& error) {
        EXPECT_EQ(std::string(error.what()),
                  "robot bridge '/bin/sh -c echo 'config file missing' >&2; exit 2' exited with code 2; last "
                  "stderr: | config file missing before announcing itself");
    }
}

TEST(ProcessLink, ASilentBridgeTimesOut) {
    ProcessOptions options = shell("exec sleep 30");
    options.hello_timeout = 200ms;
    ProcessLink link(options);
    try {
        link.connect();
        FAIL() << "connect() succeeded";
    } catch (const std::runtime_error& error) {
        EXPECT_NE(std::string(error.what()).find("did not print its status line within 200 ms"),
                  std::string::npos);
    }
}

TEST(ProcessLink, BadLinesFromTheBridgeAreRejectedWithAReason) {
    EventLog events;  // outlives the link, which delivers into it
    ProcessLink link(
        shell("echo '" + HELLO +
              "'; echo 'hello there'; echo '{\"v\":1,\"type\":\"command\",\"id\":\"x\","
              "\"name\":\"n\"}'; echo '{\"v\":1,\"type\":\"result\",\"id\":\"ghost\",\"outcome\":"
              "\"done\"}'; exec sleep 30"));
    link.set_event_handler(events.handler());
    link.connect();
    ASSERT_TRUE(events.wait_for_count<MalformedMessage>(3));
    const auto malformed = events.all<MalformedMessage>();
    EXPECT_EQ(malformed[0].raw, "hello there");
    EXPECT_NE(malformed[0].reason.find("[robot.wire.invalid-json]"), std::string::npos);
    EXPECT_EQ(malformed[1].reason,
              "unexpected 'command' message from the bridge [robot.wire.wrong-direction]");
    EXPECT_EQ(malformed[2].reason, "result for unknown command id 'ghost' [robot.wire.unknown-id]");
}

TEST(ProcessLink, CommandLinesSplitLikeAShell) {
    EXPECT_EQ(process::split_command_line("python3  bridge.py --name 'my robot' \"a b\""),
              (std::vector<std::string>{"python3", "bridge.py", "--name", "my robot", "a b"}));
    EXPECT_EQ(process::split_command_line("x ''"), (std::vector<std::string>{"x", ""}));
}

}  // namespace
}  // namespace optio::robot::testing
