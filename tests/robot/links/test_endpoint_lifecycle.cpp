// Regression: the robot endpoint subscribes (and announces the robot online)
// before it connects the robot, so a controller can send a command in
// between. It used to hand that command to a robot not yet connected (the
// simulator threw on the network thread and `optio robot sim` died). Now it
// waits and runs once the robot is connected.
#include <gtest/gtest.h>

#include "broker.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"

namespace optio::robot::testing {
namespace {

using namespace std::chrono_literals;

// A robot whose connect() waits for the test to open the gate, and which
// refuses commands before it is connected (as the simulator does).
class GatedRobot final : public RobotLink {
public:
    void set_event_handler(std::function<void(const RobotEvent&)> handler) override {
        inner_.set_event_handler(std::move(handler));
    }
    void connect() override {
        {
            std::unique_lock lock(mutex_);
            connecting_ = true;
            changed_.notify_all();
            changed_.wait(lock, [this] { return open_; });
        }
        inner_.connect();
        connected_ = true;
    }
    void send(const LowCommand& command) override {
        if (!connected_) throw std::runtime_error("robot: send before connect");
        inner_.send(command);
    }
    void stop() override { inner_.stop(); }
    void disconnect() override {
        connected_ = false;
        inner_.disconnect();
    }
    [[nodiscard]] std::string describe() const override { return "gated robot"; }
    void wait_until_connecting() {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [this] { return connecting_; });
    }
    void open() {
        std::lock_guard lock(mutex_);
        open_ = true;
        changed_.notify_all();
    }
    std::vector<LowCommand> received() const { return inner_.received(); }

private:
    EchoRobot inner_;
    std::mutex mutex_;
    std::condition_variable changed_;
    bool connecting_ = false;
    bool open_ = false;
    std::atomic<bool> connected_{false};
};

TEST(EndpointLifecycle, ACommandThatArrivesBeforeTheRobotIsConnectedRunsOnceItIs) {
    Broker broker(false);
    GatedRobot robot;
    mqtt::RobotEndpoint endpoint(mqtt::parse_mqtt_url(broker.url("clarc1")).value(), robot);
    std::thread starting([&] { endpoint.start(); });
    robot.wait_until_connecting();  // subscribed and announced online, robot not connected yet

    EventLog events;
    mqtt::MqttLink link(mqtt::parse_mqtt_url(broker.url("clarc1")).value());
    link.set_event_handler(events.handler());
    link.connect();
    link.send(LowCommand{"early", "move", {"hall01"}});
    ASSERT_TRUE(wait_until([&] { return endpoint.executed().size() == 1; }));  // received, waiting
    EXPECT_TRUE(robot.received().empty());
    EXPECT_TRUE(events.finals().empty());

    robot.open();
    starting.join();
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 1; }));
    EXPECT_EQ(events.finals()[0].id, "early");
    EXPECT_EQ(events.finals()[0].outcome, CommandOutcome::done);
    ASSERT_EQ(robot.received().size(), 1u);
    EXPECT_EQ(robot.received()[0].id, "early");
    link.send(LowCommand{"later", "say", {"hello"}});
    ASSERT_TRUE(wait_until([&] { return events.finals().size() == 2; }));
    EXPECT_EQ(robot.received().size(), 2u);
    link.disconnect();
    endpoint.stop();
}

}  // namespace
}  // namespace optio::robot::testing
