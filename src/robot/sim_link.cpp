#include "robot/sim_link.h"

#include <stdexcept>

namespace optio::robot {

void SimLink::set_event_handler(std::function<void(const RobotEvent&)> handler) {
    // Values the scenario or a test sets are held to the same limit as a real robot's.
    robot_.set_sink([handler = std::move(handler)](const RobotEvent& event) {
        if (!handler) return;
        if (const auto* update = std::get_if<VariableUpdate>(&event)) {
            handler(checked_update(*update));
        } else {
            handler(event);
        }
    });
}

void SimLink::connect() {
    if (connected_) return;
    connected_ = true;
    robot_.start();
}

void SimLink::send(const LowCommand& command) {
    if (!connected_) throw std::runtime_error("simulator: send before connect");
    robot_.execute(command);
}

void SimLink::stop() {
    robot_.stop();
}

void SimLink::disconnect() {
    if (!connected_) return;
    connected_ = false;
    robot_.shutdown();
}

}  // namespace optio::robot
