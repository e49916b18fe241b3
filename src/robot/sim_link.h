// SimLink: the in-process RobotLink onto a SimulatedRobot. No encoding, no
// thread of its own: events arrive on the clock's thread (wall clock) or on
// the thread that advances a virtual clock, which the executor's queue handles.
#pragma once

#include <string>

#include "robot/robot_link.h"
#include "robot/sim/simulated_robot.h"

namespace optio::robot {

class SimLink final : public RobotLink {
public:
    explicit SimLink(sim::SimulatedRobot& robot) : robot_(robot) {}
    void set_event_handler(std::function<void(const RobotEvent&)> handler) override;
    void connect() override;
    void send(const LowCommand& command) override;
    void stop() override;
    void disconnect() override;
    [[nodiscard]] std::string describe() const override { return "simulator"; }
    [[nodiscard]] sim::SimulatedRobot& robot() { return robot_; }

private:
    sim::SimulatedRobot& robot_;
    bool connected_ = false;
};

}  // namespace optio::robot
