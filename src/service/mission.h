// Missions of the robot service: what was asked (MissionRequest), and what
// became of it (MissionRecord). Plain values: JSON lives in mission_json.h.
//
// Times are milliseconds since the Unix epoch, UTC (service::Time). A
// mission's state moves
//   queued -> running -> done | fallback | failed
//   running -> suspended (preempted at a safe point) -> running ...
//   running -> paused (paused at a safe point) -> suspended (resumed) ...
//   queued | suspended | paused -> cancelled | missed (deadline passed)
//   running -> interrupted (the service died) -> suspended | abandoned
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace optio::service {

using Time = std::int64_t;  // ms since the Unix epoch, UTC

struct MissionRequest {
    std::string use_case;              // id of PROJECT/usecases/<id>.yaml
    std::string problem;               // "" = the use case's first problem
    std::vector<std::string> objects;  // "ana:patient" (usecase::ProblemExtension)
    std::vector<std::string> init;     // "(in_hall ana hall_tv)"
    std::vector<std::string> goals;    // "(attended ana)"
    // The problem's declared parameters: {"patient": "ana"} (usecase::ProblemParameter).
    std::map<std::string, std::string> parameters;
    std::optional<int> priority;  // default: the use case's (service.yaml), else 0
    std::optional<Time> earliest_start;
    std::optional<Time> deadline;
    std::string requester;  // "ana's family", "nurse station"
    std::string robot;      // a robot's name, or "" for any capable robot
    std::string label;      // "videocall for ana"; default: use case and requester
};

enum class MissionState {
    queued,
    running,
    suspended,  // preempted or resumed: runs again by replanning from the observed state
    paused,     // held by a user until resume
    done,
    fallback,  // ended in the use case's fallback
    failed,
    cancelled,
    missed,     // its deadline passed before it could start
    abandoned,  // given up through its fallback for a mission of higher priority
};

[[nodiscard]] const char* to_string(MissionState state);
[[nodiscard]] std::optional<MissionState> mission_state_from(const std::string& text);
// done, fallback, failed, cancelled, missed, abandoned: never runs again.
[[nodiscard]] bool is_final(MissionState state);

struct MissionRecord {
    std::int64_t id = 0;
    MissionRequest request;
    int priority = 0;
    MissionState state = MissionState::queued;
    std::string robot;  // assigned robot ("" while queued for any robot)
    std::string label;
    Time accepted_at = 0;
    Time started_at = 0;   // first start
    Time finished_at = 0;  // when it reached a final state
    std::int64_t estimate_ms = 0;
    int runs = 0;         // executions started (a resumption is one more)
    std::string outcome;  // why it ended, was suspended or was missed
    // What the mission's last run believed at its last safe point, so a
    // resumption replans from there: "(robot_at hall_call)", "(= (battery) 15)".
    std::vector<std::string> resume_facts;
    bool abandon_pending = false;  // its next run pursues the fallback, then it is abandoned
    bool pause_requested = false;
    bool deadline_warned = false;
    std::string waits_reported;  // the explanation last reported for its wait (reported once)
    std::string schedule_entry;  // the schedule.yaml entry that made it, if any
    bool idle = false;           // the idle use case, started by the service: never resumed
};

// An event of the service's stream, explained in one line.
struct ServiceEvent {
    std::uint64_t sequence = 0;
    Time at = 0;
    std::string kind;  // accepted, started, waits, preempting, preempted, resumed, paused, ...
    std::int64_t mission = 0;
    std::string robot;
    std::string message;
};

}  // namespace optio::service
