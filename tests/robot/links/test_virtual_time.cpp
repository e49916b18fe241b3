// Virtual time across the MQTT link (docs/robot-protocol.md, "Virtual time"):
// a leading VirtualClock here, the simulated robot on its own VirtualClock
// behind a RobotEndpoint, through a real mosquitto. The robot's timers fire at
// the leader's time, what it sends is delivered before the leader moves on,
// and a robot on wall time says it cannot follow.
#include <gtest/gtest.h>

#include "broker.h"
#include "link_checks.h"
#include "robot/clock.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"
#include "robot/sim/scenario.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "robot/wire/protocol.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

sim::Scenario scenario(const char* text) {
    auto read = sim::read_scenario(text);
    EXPECT_TRUE(read.ok());
    return read.ok() ? std::move(read).value() : sim::Scenario{};
}

// The robot follows; the leader's time is recorded with each event it hears.
struct FollowingRobot : ::testing::Test {
    VirtualClock lead;
    std::mutex mutex;
    std::vector<std::pair<RobotEvent, Millis>> heard;  // the event, the leader's time when delivered
    Broker broker{false};
    VirtualClock robot_clock;
    sim::SimulatedRobot simulated{robot_clock, scenario(R"(durations:
  default: 10s
  move: 2m
variables:
  battery_level: 80
events:
  - when: {at: 3600s}
    set: {battery_level: 15}
)")};
    SimLink sim_link{simulated};
    mqtt::RobotEndpoint endpoint{settings_for(broker, "clarc1"), sim_link, [this] {
                                     mqtt::EndpointOptions options;
                                     options.virtual_clock = &robot_clock;
                                     return options;
                                 }()};
    mqtt::MqttLink link{settings_for(broker, "clarc1")};

    void SetUp() override {
        endpoint.start();
        link.set_event_handler([this](const RobotEvent& event) {
            std::lock_guard lock(mutex);
            heard.emplace_back(event, lead.now());
        });
        link.connect();
        ASSERT_TRUE(wait_until([&] { return online(); }));
        lead.add_follower(link);
    }
    void TearDown() override {
        link.disconnect();
        endpoint.stop();
    }
    bool online() {
        std::lock_guard lock(mutex);
        for (const auto& [event, at] : heard)
            if (const auto* status = std::get_if<RobotStatus>(&event);
                status && status->state == RobotState::online)
                return true;
        return false;
    }
    std::optional<Millis> done_at(const std::string& id) {
        std::lock_guard lock(mutex);
        for (const auto& [event, at] : heard)
            if (const auto* result = std::get_if<CommandResult>(&event);
                result && result->id == id && result->outcome == CommandOutcome::done)
                return at;
        return std::nullopt;
    }
    std::optional<Millis> value_at(const std::string& name, const std::string& value) {
        std::lock_guard lock(mutex);
        for (const auto& [event, at] : heard)
            if (const auto* update = std::get_if<VariableUpdate>(&event);
                update && update->name == name && update->value == value)
                return at;
        return std::nullopt;
    }
};

TEST_F(FollowingRobot, CommandsEndAtTheLeadersTimeAndAreDeliveredBeforeItMovesOn) {
    lead.run_until(Millis(60'000));  // a minute passes first, for both
    EXPECT_EQ(robot_clock.now(), Millis(60'000));
    link.send(LowCommand{"c1", "move", {"hall01"}});
    link.send(LowCommand{"c2", "say", {"hello"}});
    // Both run at once on the simulator: the ten-second say ends at 1:10, the two-minute move at 3:00.
    lead.run_until(Millis(10 * 60'000));
    EXPECT_EQ(done_at("c2"), Millis(70'000));
    EXPECT_EQ(done_at("c1"), Millis(180'000));
    EXPECT_EQ(robot_clock.now(), Millis(10 * 60'000));
    EXPECT_EQ(lead.now(), Millis(10 * 60'000));
    // The robot's own timers lead time too: the scenario's battery drop at one hour.
    lead.run_until(Millis(2 * 3'600'000));
    EXPECT_EQ(value_at("battery_level", "15"), Millis(3'600'000));
    EXPECT_EQ(link.follows(), true);
}

TEST_F(FollowingRobot, WithNothingPendingTimeGoesStraightToTheDeadline) {
    lead.run_until(Millis(3'600'000));
    // advance() reports no timer: the battery drop at one hour fired on the way, nothing is left.
    EXPECT_FALSE(lead.advance(Millis(5 * 3'600'000)));
    EXPECT_EQ(lead.now(), Millis(5 * 3'600'000));
    EXPECT_EQ(robot_clock.now(), Millis(5 * 3'600'000));
}

TEST(RobotOnWallTime, SaysItCannotFollowAndIsNotWaitedFor) {
    Broker broker{false};
    EchoRobot robot;
    mqtt::RobotEndpoint endpoint{settings_for(broker, "clarc1"), robot};
    mqtt::MqttLink link{settings_for(broker, "clarc1")};
    EventLog events;
    endpoint.start();
    link.set_event_handler(events.handler());
    link.connect();
    ASSERT_TRUE(events.wait_for_count<RobotStatus>(1));
    const auto settled = link.follow(Millis(1000));
    EXPECT_FALSE(settled.next);
    EXPECT_EQ(link.follows(), false);
    // Asked again, the link answers at once: it knows this robot keeps wall time.
    const auto started = std::chrono::steady_clock::now();
    EXPECT_FALSE(link.follow(Millis(2000)).next);
    EXPECT_LT(std::chrono::steady_clock::now() - started, 1s);
    link.disconnect();
    endpoint.stop();
}

TEST(ClockMessages, RoundTripAndRefuseBadFields) {
    const auto request = wire::decode(wire::encode(wire::ClockRequest{7, 180'000}), "optio/clarc1/cmd");
    ASSERT_TRUE(request.ok());
    const auto& clock = std::get<wire::ClockRequest>(request.value());
    EXPECT_EQ(clock.seq, 7);
    EXPECT_EQ(clock.to_ms, 180'000);

    wire::ClockReply reply;
    reply.seq = 7;
    reply.now_ms = 180'000;
    reply.next_ms = 190'000;
    reply.published = 2;
    const auto back = wire::decode(wire::encode(reply), "optio/clarc1/clock");
    ASSERT_TRUE(back.ok());
    const auto& read = std::get<wire::ClockReply>(back.value());
    EXPECT_EQ(read.seq, 7);
    EXPECT_TRUE(read.follows);
    EXPECT_EQ(read.next_ms, 190'000);
    EXPECT_EQ(read.published, 2);

    for (const char* bad :
         {R"({"v":1,"type":"clock","to_ms":5})", R"({"v":1,"type":"clock","seq":1,"to_ms":-5})",
          R"({"v":1,"type":"clock","seq":"x","to_ms":5})",
          R"({"v":1,"type":"clock_reply","seq":1,"follows":"yes"})"}) {
        const auto decoded = wire::decode(bad, "optio/clarc1/cmd");
        EXPECT_FALSE(decoded.ok()) << bad;
    }
}

}  // namespace
}  // namespace optio::robot::testing
