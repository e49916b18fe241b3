// The Optio robot protocol, version 1 (docs/robot-protocol.md), as JSON.
// One encoder and one strict decoder shared by every remote link: MQTT
// payloads and the JSON lines of a child-process bridge are the same text.
// The decoder names what is wrong (missing field, wrong type, unknown message
// type, unsupported version) so a link can log it and drop the message.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "core/result.h"
#include "robot/robot_link.h"

namespace optio::robot::wire {

inline constexpr int PROTOCOL_VERSION = 1;

// Limits (docs/robot-protocol.md, "Limits"): a message longer than this is
// refused unread; a variable value longer than MAX_VALUE_BYTES is refused;
// a refused message is quoted in reports up to MAX_RAW_IN_REPORT bytes.
inline constexpr std::size_t MAX_MESSAGE_BYTES = 512 * 1024;  // a 64 KiB value escaped (6x) still fits
inline constexpr std::size_t MAX_VALUE_BYTES = MAX_VARIABLE_VALUE_BYTES;
inline constexpr std::size_t MAX_RAW_IN_REPORT = 512;

// Controller -> robot: stop whatever is running (no reply is required).
struct StopRequest {
    std::string id;  // optional, for logs
};

// Controller -> robot: republish the status and the latest value of every
// variable (sent by a controller after it connects, so it starts from the
// robot's current view of the world).
struct SyncRequest {};

// Controller -> robot, in virtual time only (docs/robot-protocol.md "Virtual
// time"): after handling everything sent before, bring your clock to `to_ms`
// (firing what is due by then), then answer with a ClockReply of this `seq`.
struct ClockRequest {
    std::int64_t seq = 0;
    std::int64_t to_ms = 0;  // the controller's virtual time, ms since its clock's 0
};

// Robot -> controller: the answer to a ClockRequest, published after every
// message the robot sent on the way, so the controller has them all.
struct ClockReply {
    std::int64_t seq = 0;
    bool follows = true;                  // false: this robot keeps wall time and cannot follow
    std::int64_t now_ms = 0;              // the robot's virtual time now
    std::optional<std::int64_t> next_ms;  // its earliest pending timer, if any
    std::int64_t published = 0;           // messages it published since its previous reply
};

// Robot -> controller: presence, heartbeat and what the robot is doing.
struct StatusMessage {
    std::string robot;
    RobotState state = RobotState::online;
    std::string detail;
    std::optional<LowCommand> current;  // the command being executed, if any
    std::int64_t session = 0;           // changes when the robot (re)connects
    std::int64_t timestamp_ms = 0;
};

using Message = std::variant<LowCommand, StopRequest, SyncRequest, CommandResult, VariableUpdate,
                             StatusMessage, ClockRequest, ClockReply>;

[[nodiscard]] std::string encode(const Message& message);
// Controller -> staff:
// {"v":1,"type":"alert","run":...,"message":...,"action":...,"reason":...,"timestamp_ms":...}
[[nodiscard]] std::string encode_alert(const RunAlert& alert);

// `where` names the channel in diagnostics ("optio/clarc1/result", "bridge stdout").
// Diagnostic codes: robot.wire.invalid-json, robot.wire.not-an-object,
// robot.wire.unsupported-version, robot.wire.unknown-type, robot.wire.missing-field,
// robot.wire.wrong-type, robot.wire.bad-value, robot.wire.too-large,
// robot.wire.value-too-large. Never throws: invalid JSON, numbers out of
// double range (1e999) and nesting deeper than JSON_MAX_DEPTH are all
// robot.wire.invalid-json at the column where reading stopped.
[[nodiscard]] Result<Message> decode(std::string_view text, std::string_view where);

// `raw` for MalformedMessage::raw: at most MAX_RAW_IN_REPORT bytes and the full length.
[[nodiscard]] std::string clip_raw(std::string_view raw);

// One line for MalformedMessage::reason and logs: "message [code]".
[[nodiscard]] std::string describe_error(const DiagnosticList& diagnostics);

[[nodiscard]] const char* to_string(CommandOutcome outcome);
[[nodiscard]] const char* to_string(RobotState state);
[[nodiscard]] std::string message_type(const Message& message);  // "command", "result", ...

// Milliseconds since the Unix epoch, as the protocol's timestamps use.
[[nodiscard]] std::int64_t now_ms();

}  // namespace optio::robot::wire
