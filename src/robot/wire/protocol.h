// The Optio robot protocol, version 1 (docs/robot-protocol.md), as JSON.
// One encoder and one strict decoder shared by every remote link: MQTT
// payloads and the JSON lines of a child-process bridge are the same text.
// The decoder names what is wrong (missing field, wrong type, unknown message
// type, unsupported version) so a link can log it and drop the message.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/result.h"
#include "robot/robot_link.h"

namespace optio::robot::wire {

inline constexpr int PROTOCOL_VERSION = 1;

// Controller -> robot: stop whatever is running (no reply is required).
struct StopRequest {
    std::string id;  // optional, for logs
};

// Controller -> robot: republish the status and the latest value of every
// variable (sent by a controller after it connects, so it starts from the
// robot's current view of the world).
struct SyncRequest {};

// Robot -> controller: presence, heartbeat and what the robot is doing.
struct StatusMessage {
    std::string robot;
    RobotState state = RobotState::online;
    std::string detail;
    std::optional<LowCommand> current;  // the command being executed, if any
    std::int64_t session = 0;           // changes when the robot (re)connects
    std::int64_t timestamp_ms = 0;
};

using Message =
    std::variant<LowCommand, StopRequest, SyncRequest, CommandResult, VariableUpdate, StatusMessage>;

[[nodiscard]] std::string encode(const Message& message);
// Controller -> staff:
// {"v":1,"type":"alert","run":...,"message":...,"action":...,"reason":...,"timestamp_ms":...}
[[nodiscard]] std::string encode_alert(const RunAlert& alert);

// `where` names the channel in diagnostics ("optio/clarc1/result", "bridge stdout").
// Diagnostic codes: robot.wire.invalid-json, robot.wire.not-an-object,
// robot.wire.unsupported-version, robot.wire.unknown-type, robot.wire.missing-field,
// robot.wire.wrong-type, robot.wire.bad-value.
[[nodiscard]] Result<Message> decode(std::string_view text, std::string_view where);

// One line for MalformedMessage::reason and logs: "message [code]".
[[nodiscard]] std::string describe_error(const DiagnosticList& diagnostics);

[[nodiscard]] const char* to_string(CommandOutcome outcome);
[[nodiscard]] const char* to_string(RobotState state);
[[nodiscard]] std::string message_type(const Message& message);  // "command", "result", ...

// Milliseconds since the Unix epoch, as the protocol's timestamps use.
[[nodiscard]] std::int64_t now_ms();

}  // namespace optio::robot::wire
