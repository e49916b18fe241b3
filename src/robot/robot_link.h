// RobotLink: how the executor talks to a robot, whatever carries the messages
// (in-process simulator, child process over JSON lines, MQTT, Ice). Values
// here are plain domain types; wire encodings live in each link's folder.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

namespace optio::robot {

// A low-level command as the robot's LowActions catalogue names it: move("hall01").
struct LowCommand {
    std::string id;  // unique per run, so a robot can drop a resent duplicate
    std::string name;
    std::vector<std::string> args;
};

enum class CommandOutcome { accepted, done, failed };

struct CommandResult {
    std::string id;
    CommandOutcome outcome = CommandOutcome::done;
    std::string reason;  // for failed
};

// A variable as in the Variables catalogue; the value is kept as text with its
// declared type applied by the rule runtime ("true", "42", "0.5", "idle").
struct VariableUpdate {
    std::string name;
    std::string value;
    std::int64_t timestamp_ms = 0;
};

enum class RobotState { online, offline, stuck };

struct RobotStatus {
    RobotState state = RobotState::online;
    std::string detail;
};

// A message the link could not understand; reported and ignored, never fatal.
struct MalformedMessage {
    std::string raw;
    std::string reason;
};

using RobotEvent = std::variant<CommandResult, VariableUpdate, RobotStatus, MalformedMessage>;

// The longest variable value a link delivers (docs/robot-protocol.md,
// "Limits"). A longer one is refused: the link reports a MalformedMessage
// (reason ending in [robot.value-too-large]) and never a VariableUpdate, so
// it is neither stored nor copied whole into a trace.
inline constexpr std::size_t MAX_VARIABLE_VALUE_BYTES = 64 * 1024;

// `update` as the event a link delivers: itself, or its refusal when too long.
inline RobotEvent checked_update(VariableUpdate update) {
    if (update.value.size() <= MAX_VARIABLE_VALUE_BYTES) return update;
    return MalformedMessage{update.name + " = " + update.value.substr(0, 64) + "... (" +
                                std::to_string(update.value.size()) + " bytes)",
                            "variable " + update.name + ": value of " + std::to_string(update.value.size()) +
                                " bytes is over the limit of " + std::to_string(MAX_VARIABLE_VALUE_BYTES) +
                                " bytes [robot.value-too-large]"};
}

// Something staff should be told about a run (a retry, an action given up,
// the fallback): the executor's failure policy sends it to the link as well
// as to the trace.
struct RunAlert {
    std::string run;      // the run id ("run7")
    std::string message;  // one readable sentence
    std::string action;   // "(move charging_base hall_tv)", if any
    std::string reason;   // why, if known
};

class RobotLink {
public:
    virtual ~RobotLink() = default;
    // Events are delivered on a link-owned thread; the handler must be thread-safe.
    virtual void set_event_handler(std::function<void(const RobotEvent&)> handler) = 0;
    virtual void connect() = 0;  // throws std::runtime_error with a clear message when unreachable
    virtual void send(const LowCommand& command) = 0;
    virtual void stop() = 0;  // ask the robot to stop whatever it is doing
    // Ask the robot to stop this running command; it answers the command's
    // result (failed, "stopped") when it has. Links without a per-command
    // cancel stop whatever runs, which is the same while one command runs.
    virtual void cancel(const std::string& command_id) {
        (void)command_id;
        stop();
    }
    virtual void disconnect() = 0;
    // Best effort, never throws: links with a place for alerts (MQTT: optio/<robot>/alert) publish them.
    virtual void report_alert(const RunAlert& alert) { (void)alert; }
    [[nodiscard]] virtual std::string describe()
        const = 0;  // "simulator", "mqtt://127.0.0.1:1883 robot clarc1"
};

}  // namespace optio::robot
