#include "service/arbiter.h"

#include <chrono>
#include <cstdio>

namespace optio::service {

namespace {

using days = std::chrono::duration<std::int64_t, std::ratio<86400>>;

struct CivilTime {
    int year, month, day, hour, minute, second;
};

CivilTime civil(Time at) {
    const auto ms = std::chrono::milliseconds(at);
    const auto day_point = std::chrono::floor<days>(ms);
    const std::chrono::sys_days date{std::chrono::duration_cast<std::chrono::sys_days::duration>(day_point)};
    const std::chrono::year_month_day ymd{date};
    const auto in_day = std::chrono::duration_cast<std::chrono::seconds>(ms - day_point).count();
    return {static_cast<int>(ymd.year()),
            static_cast<int>(static_cast<unsigned>(ymd.month())),
            static_cast<int>(static_cast<unsigned>(ymd.day())),
            static_cast<int>(in_day / 3600),
            static_cast<int>(in_day / 60 % 60),
            static_cast<int>(in_day % 60)};
}

}  // namespace

std::string clock_text(Time at) {
    const auto c = civil(at);
    char text[16];
    std::snprintf(text, sizeof text, "%02d:%02d", c.hour, c.minute);
    return text;
}

std::string iso_text(Time at) {
    const auto c = civil(at);
    char text[32];
    std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02dZ", c.year, c.month, c.day, c.hour,
                  c.minute, c.second);
    return text;
}

std::optional<Time> parse_iso_time(const std::string& text) {
    if (text.size() > 40) return std::nullopt;
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
    int used = 0;
    if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d%n", &year, &month, &day, &hour, &minute, &used) != 5)
        return std::nullopt;
    std::size_t at = static_cast<std::size_t>(used);
    if (at < text.size() && text[at] == ':') {
        int more = 0;
        if (std::sscanf(text.c_str() + at, ":%2d%n", &second, &more) != 1) return std::nullopt;
        at += static_cast<std::size_t>(more);
    }
    int offset_minutes = 0;
    if (at < text.size() && (text[at] == 'Z' || text[at] == 'z')) {
        ++at;
    } else if (at < text.size() && (text[at] == '+' || text[at] == '-')) {
        int oh = 0, om = 0, more = 0;
        if (std::sscanf(text.c_str() + at + 1, "%2d:%2d%n", &oh, &om, &more) != 2) return std::nullopt;
        offset_minutes = (text[at] == '+' ? 1 : -1) * (oh * 60 + om);
        at += 1 + static_cast<std::size_t>(more);
    } else {
        return std::nullopt;  // a time without a zone is ambiguous
    }
    if (at != text.size()) return std::nullopt;
    const std::chrono::year_month_day ymd{std::chrono::year{year},
                                          std::chrono::month{static_cast<unsigned>(month)},
                                          std::chrono::day{static_cast<unsigned>(day)}};
    if (!ymd.ok() || hour > 23 || minute > 59 || second > 60) return std::nullopt;
    const auto date = std::chrono::sys_days{ymd}.time_since_epoch();
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(date).count() +
                    ((hour * 60 + minute - offset_minutes) * 60 + second) * 1000LL;
    return ms;
}

bool ready_for(const MissionRecord& mission, const std::string& robot, const CapableFn& capable, Time now) {
    if (mission.state != MissionState::queued && mission.state != MissionState::suspended) return false;
    if (mission.request.earliest_start && *mission.request.earliest_start > now) return false;
    if (!mission.robot.empty()) return mission.robot == robot;
    if (!mission.request.robot.empty()) return mission.request.robot == robot;
    return capable(mission.request.use_case);
}

bool runs_before(const MissionRecord& a, const MissionRecord& b) {
    if (a.priority != b.priority) return a.priority > b.priority;
    const Time a_start = a.request.earliest_start.value_or(a.accepted_at);
    const Time b_start = b.request.earliest_start.value_or(b.accepted_at);
    if (a_start != b_start) return a_start < b_start;
    return a.id < b.id;
}

const MissionRecord* pick_next(const std::vector<const MissionRecord*>& missions, const std::string& robot,
                               const CapableFn& capable, Time now) {
    const MissionRecord* best = nullptr;
    for (const auto* mission : missions) {
        if (!ready_for(*mission, robot, capable, now)) continue;
        if (!best || runs_before(*mission, *best)) best = mission;
    }
    return best;
}

Verdict challenge_running(const MissionRecord& running, Time running_until,
                          const std::vector<const MissionRecord*>& missions, const std::string& robot,
                          const CapableFn& capable, Time now, const ServiceConfig& config) {
    Verdict verdict;
    const auto* best = pick_next(missions, robot, capable, now);
    if (!best) return verdict;
    verdict.challenger = best;
    const auto running_policy = config.policy_of(running.request.use_case);
    if (best->priority > running.priority && running_policy.policy != Policy::queue) {
        verdict.challenge =
            running_policy.policy == Policy::preempt ? Challenge::preempt : Challenge::abandon;
        verdict.message = best->label + " (priority " + std::to_string(best->priority) +
                          ") takes over from " + running.label + " (priority " +
                          std::to_string(running.priority) + ", policy " + to_string(running_policy.policy) +
                          ") at the next safe point";
        return verdict;
    }
    verdict.challenge = Challenge::waits;
    if (best->priority > running.priority) {
        verdict.message = best->label + " waits: " + running.label +
                          " is not preempted (policy queue) until " + clock_text(running_until);
    } else {
        verdict.message =
            best->label + " waits: " + running.label + " has priority until " + clock_text(running_until);
    }
    return verdict;
}

}  // namespace optio::service
