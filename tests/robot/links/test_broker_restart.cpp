// The broker dies (SIGKILL) and comes back during a sequence of commands: the
// sequence completes, every command is executed exactly once (the robot
// side's own log proves it) and every result reaches the controller once.
#include <gtest/gtest.h>

#include "broker.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

mqtt::MqttSettings fast_reconnect(const Broker& broker) {
    auto settings = mqtt::parse_mqtt_url(broker.url("clarc1")).value();
    settings.reconnect_min = 20ms;
    settings.reconnect_max = 200ms;
    return settings;
}

void run_sequence_with_restarts(bool persistence, const std::vector<int>& restart_at) {
    EventLog events;  // outlives the link, which delivers into it
    Broker broker(persistence);
    EchoRobot robot(30ms);  // long enough for a restart to land while a command runs
    const auto log_file = broker.dir() / "executed.jsonl";
    mqtt::EndpointOptions options;
    options.log_file = log_file.string();
    mqtt::RobotEndpoint endpoint(fast_reconnect(broker), robot, options);
    endpoint.start();
    mqtt::MqttLink link(fast_reconnect(broker));
    link.set_event_handler(events.handler());
    link.connect();

    constexpr int COMMANDS = 24;
    for (int i = 0; i < COMMANDS; ++i) {
        // Like the executor: send one, wait for its done, send the next.
        link.send(LowCommand{"cmd-" + std::to_string(i), "move", {"hall" + std::to_string(i)}});
        for (const int at : restart_at)
            if (at == i) broker.restart();
        ASSERT_TRUE(
            wait_until([&] { return events.finals().size() == static_cast<std::size_t>(i + 1); }, 20s))
            << "command " << i << " never finished";
    }

    const auto executed = endpoint.executed();
    ASSERT_EQ(executed.size(), static_cast<std::size_t>(COMMANDS));
    for (int i = 0; i < COMMANDS; ++i) EXPECT_EQ(executed[i].id, "cmd-" + std::to_string(i));
    EXPECT_EQ(robot.received().size(), static_cast<std::size_t>(COMMANDS));  // the robot ran each once
    const auto finals = events.finals();
    for (int i = 0; i < COMMANDS; ++i) {
        EXPECT_EQ(finals[i].id, "cmd-" + std::to_string(i));
        EXPECT_EQ(finals[i].outcome, CommandOutcome::done);
    }
    EXPECT_EQ(link.pending(), 0u);
    EXPECT_GE(link.reconnections(), static_cast<int>(restart_at.size()));
    // The endpoint's command log on disk says the same: one line per command.
    std::ifstream in(log_file);
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) ++lines;
    EXPECT_EQ(lines, COMMANDS);
    link.disconnect();
    endpoint.stop();
}

TEST(BrokerRestart, EveryCommandRunsExactlyOnceAcrossARestart) {
    run_sequence_with_restarts(true, {5});
}

TEST(BrokerRestart, SeveralRestartsWithoutPersistenceLoseNothing) {
    run_sequence_with_restarts(false, {3, 9, 15});
}

}  // namespace
}  // namespace optio::robot::testing
