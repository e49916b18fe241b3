// Arbitration on one robot: pure functions of the missions, the time and the
// policies, so every decision is deterministic and can be explained.
//
// Order of the ready missions: higher priority first, then the earlier
// earliest start, then the older request (lower id). A mission is ready when
// it is queued or suspended (not paused), its earliest start has come, and it
// is this robot's or any capable robot's.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "service/config.h"
#include "service/mission.h"

namespace optio::service {

// "12:55" (UTC) for explanations.
[[nodiscard]] std::string clock_text(Time at);
// "2026-12-17T12:55:00Z"
[[nodiscard]] std::string iso_text(Time at);
// Accepts "2026-12-17T12:55:00Z", "2026-12-17T12:55Z" and "...+01:00"; nullopt if malformed.
[[nodiscard]] std::optional<Time> parse_iso_time(const std::string& text);

using CapableFn = std::function<bool(const std::string& use_case)>;

[[nodiscard]] bool ready_for(const MissionRecord& mission, const std::string& robot, const CapableFn& capable,
                             Time now);
// True when `a` goes before `b`.
[[nodiscard]] bool runs_before(const MissionRecord& a, const MissionRecord& b);

// The ready mission this robot runs next, or nullptr.
[[nodiscard]] const MissionRecord* pick_next(const std::vector<const MissionRecord*>& missions,
                                             const std::string& robot, const CapableFn& capable, Time now);

enum class Challenge { none, waits, preempt, abandon };

struct Verdict {
    Challenge challenge = Challenge::none;
    const MissionRecord* challenger = nullptr;  // the ready mission that would go first
    std::string message;                        // the explanation, for the event stream
};

// What the best ready mission does about the running one: waits (lower or
// equal priority, or the running use case's policy is queue), or makes it
// stop at the next safe point (preempt, abandon).
[[nodiscard]] Verdict challenge_running(const MissionRecord& running, Time running_until,
                                        const std::vector<const MissionRecord*>& missions,
                                        const std::string& robot, const CapableFn& capable, Time now,
                                        const ServiceConfig& config);

}  // namespace optio::service
