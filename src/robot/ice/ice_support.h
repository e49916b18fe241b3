// Internal to the Ice link (not a public header): conversions between the
// Slice types of optio_robot.ice and the RobotLink domain types, and a short
// description of an Ice exception for users. Included only when OPTIO_HAVE_ICE.
#pragma once

#include <string>

#include <Ice/Ice.h>

#include "robot/ice/optio_robot.h"
#include "robot/robot_link.h"

namespace optio::robot::ice::detail {

[[nodiscard]] RoboCompOptio::Command to_slice(const LowCommand& command);
[[nodiscard]] LowCommand from_slice(const RoboCompOptio::Command& command);
[[nodiscard]] RoboCompOptio::Outcome to_slice(CommandOutcome outcome);
[[nodiscard]] CommandOutcome from_slice(RoboCompOptio::Outcome outcome);
[[nodiscard]] RoboCompOptio::RobotState to_slice(RobotState state);
[[nodiscard]] RobotState from_slice(RoboCompOptio::RobotState state);
[[nodiscard]] RoboCompOptio::Variable to_slice(const VariableUpdate& update);
[[nodiscard]] VariableUpdate from_slice(const RoboCompOptio::Variable& variable);

// "connection refused", "connection lost", "no Ice object 'x' at that address"...
[[nodiscard]] std::string describe(const Ice::Exception& error);
// The same for whatever a connection was closed with.
[[nodiscard]] std::string close_reason(const std::shared_ptr<Ice::Connection>& connection);

}  // namespace optio::robot::ice::detail
