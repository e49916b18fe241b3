// RunEvent: everything a run does, in order, as plain values. The trace
// writer (executor/trace_jsonl.h), the terminal progress, the run history and
// the studio's event stream all read the same events.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace optio::executor {

enum class EventKind {
    run_started,
    plan,      // the first plan
    replan,    // a new plan after a divergence or a failure
    no_plan,   // the planner found none (reason in `reason`)
    fallback,  // the run now pursues the use case's fallback
    action_started,
    action_done,
    action_failed,
    checkpoint_recovery,  // a recovery action of a checkpoint is being run
    command_sent,
    command_accepted,
    command_done,
    command_failed,
    command_timeout,
    command_cancelled,  // preemption: the plan no longer holds while the command runs
    variable_update,
    facts_changed,  // from an action's effects or from low-to-high rules
    divergence,     // the belief no longer supports the rest of the plan
    robot_status,
    malformed_message,  // a robot message or value that could not be used; ignored
    warning,
    alert,  // failure policy: a retry, an action excluded, the fallback (for staff; also sent on the link)
    stop_requested,
    goal_reached,
    run_finished,
};

[[nodiscard]] const char* to_string(EventKind kind);

struct RunEvent {
    std::uint64_t sequence = 0;  // 1, 2, ... within a run
    EventKind kind = EventKind::run_started;
    std::int64_t at_ms = 0;  // run clock
    std::string message;     // one readable line
    std::string action;      // "(move charging_base hall_announce)"
    int step = -1;           // index in the current plan
    std::string command_id;
    std::string command;               // "say(\"rest\")"
    std::vector<std::string> plan;     // plan, replan: the steps
    std::vector<std::string> added;    // facts_changed, divergence: facts made true
    std::vector<std::string> deleted;  // facts made false
    std::vector<std::string> values;   // "(battery_level) = 15"
    // facts_changed from an action: the atoms and functions whose predicted
    // effect a value sensed during the action overruled, as they stand now.
    std::vector<std::string> overruled;
    std::string variable;
    std::string value;
    std::string reason;  // failures, divergences, no plan, run_finished status
    std::string source;  // facts_changed: "action" or "observation"
};

}  // namespace optio::executor
