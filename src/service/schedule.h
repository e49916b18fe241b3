// PROJECT/schedule.yaml: missions the service creates by itself, recurring
// (daily, or weekly on given days, at a local time in a time zone, with dates
// skipped) or once (an ISO time with its zone). docs/service.md, "Schedules".
//
//   timezone: Europe/Madrid          # the entries' zone unless they name one; default UTC
//   entries:
//     - id: menu
//       usecase: announcer           # and any mission request field but the times:
//       at: "12:45"                  #   problem, objects, init, goals, priority, robot,
//       days: [mon, tue, wed]        #   requester, label (service/mission_json.h)
//       except: [2026-12-25]
//       deadline: 10m                # after the occurrence
//       after_downtime: {late: 30m}  # or skip (the default)
//     - id: visit
//       usecase: videocall
//       once: 2026-12-24T16:00:00+01:00
//
// An entry is read from JSON (the HTTP API's ENTRY, "$.field" errors) or from
// its YAML node (converted to the same JSON, its errors located at the node:
// FILE:LINE:COL). Codes: schedule.* for the schedule's own fields, and the
// mission request's own (service.bad-request, service.unknown-use-case,
// usecase.*) for the request fields.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/result.h"
#include "service/calendar.h"
#include "service/mission.h"

namespace optio::service {

enum class AfterDowntime { skip, late };

struct ScheduleEntry {
    std::string id;
    MissionRequest request;                   // earliest_start and deadline come from each occurrence
    std::optional<int> at_minute;             // recurring: minutes after local midnight ("12:45" = 765)
    std::optional<Time> once;                 // one-off
    std::string once_text;                    // as written, zone kept ("2026-12-24T16:00:00+01:00")
    std::vector<int> days;                    // 0 = mon ... 6 = sun, sorted; empty = every day
    std::string timezone;                     // "" = the schedule's
    std::vector<calendar::CivilDate> except;  // local dates skipped
    std::optional<std::int64_t> deadline_ms;  // after the occurrence
    AfterDowntime after_downtime = AfterDowntime::skip;
    std::int64_t late_ms = 0;  // with late: how late it may still run
};

struct Schedule {
    std::string timezone = "UTC";
    std::vector<ScheduleEntry> entries;
    [[nodiscard]] const ScheduleEntry* find(const std::string& id) const;
    [[nodiscard]] const std::string& zone_of(const ScheduleEntry& entry) const {
        return entry.timezone.empty() ? timezone : entry.timezone;
    }
};

struct Occurrence {
    std::string entry;
    Time at = 0;
    bool excepted = false;  // on a date of the entry's except list
};

// Limits on what a schedule may hold.
inline constexpr std::size_t MAX_SCHEDULE_ENTRIES = 1000;
inline constexpr std::size_t MAX_EXCEPT_DATES = 1000;
inline constexpr int MAX_WINDOW_DAYS = 400;  // occurrences are listed over at most this many days

// Checks what the schedule itself cannot (the use case and its objects): the
// diagnostics name request fields as "$.field", as a mission request's do.
using EntryCheck = std::function<DiagnosticList(const ScheduleEntry& entry)>;

[[nodiscard]] Result<ScheduleEntry> entry_from_json(const nlohmann::json& json);
[[nodiscard]] nlohmann::json to_json(const ScheduleEntry& entry);

// A missing file is the empty schedule.
[[nodiscard]] Result<Schedule> read_schedule(const std::string& path, const EntryCheck& check = {});
[[nodiscard]] Result<Schedule> parse_schedule(const std::string& text, const std::string& file,
                                              const EntryCheck& check = {});
// The schedule as YAML (comments are not kept), and written atomically (temporary file, then rename).
[[nodiscard]] std::string schedule_yaml(const Schedule& schedule);
[[nodiscard]] Result<bool> write_schedule(const std::string& path, const Schedule& schedule);

// The occurrences of `entry` with from <= at < to, by time; at most MAX_WINDOW_DAYS are looked at.
[[nodiscard]] std::vector<Occurrence> occurrences_of(const ScheduleEntry& entry,
                                                     const calendar::TimeZone& zone, Time from, Time to);
// Every entry's, by time (then entry id).
[[nodiscard]] std::vector<Occurrence> occurrences(const Schedule& schedule, Time from, Time to);
// The first occurrence after `after` that is not excepted, within MAX_WINDOW_DAYS.
[[nodiscard]] std::optional<Time> next_occurrence(const Schedule& schedule, Time after);

// "daily at 12:45 Europe/Madrid", "mon, thu at 9:00 UTC", "once at 2026-12-24T16:00:00+01:00".
[[nodiscard]] std::string describe(const Schedule& schedule, const ScheduleEntry& entry);

}  // namespace optio::service
