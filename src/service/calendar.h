// Civil time for schedules: dates, local times and time zones, behind an
// interface small enough that C++20's std::chrono time zones (missing from
// GCC 12's libstdc++, Debian 12's toolchain) can replace the library under
// it later. Today it is Howard Hinnant's date/tz (Debian's
// libhowardhinnant-date-dev, libdate-tz built with USE_OS_TZDB: it reads the
// system's tzdata, /usr/share/zoneinfo).
//
// The DST rules (docs/service.md, "Schedules"):
//   - a local time that does not exist (the clocks spring forward over it,
//     02:30 on the last Sunday of March in Europe/Madrid) is the first instant
//     after the gap: the moment of the change (03:00 local);
//   - a local time that happens twice (the clocks fall back, 02:30 on the last
//     Sunday of October) is the earlier of the two.
#pragma once

#include <compare>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "service/mission.h"

namespace date {
class time_zone;
}

namespace optio::service::calendar {

struct CivilDate {
    int year = 1970;
    unsigned month = 1;  // 1..12
    unsigned day = 1;    // 1..31
    auto operator<=>(const CivilDate&) const = default;
};

// "2026-12-25"; nullopt unless a valid date of years 1900..9999.
[[nodiscard]] std::optional<CivilDate> parse_date(const std::string& text);
[[nodiscard]] std::string date_text(const CivilDate& date);
[[nodiscard]] CivilDate add_days(const CivilDate& date, int days);
// 0 = Monday ... 6 = Sunday.
[[nodiscard]] int weekday(const CivilDate& date);
// "mon" ... "sun".
[[nodiscard]] const char* weekday_name(int weekday);
[[nodiscard]] std::optional<int> weekday_from(const std::string& name);

class TimeZone {
public:
    // Errors: schedule.bad-zone, with the closest known name as a note.
    [[nodiscard]] static Result<TimeZone> find(const std::string& name);
    [[nodiscard]] const std::string& name() const { return name_; }
    // The UTC instant of a local date and time (minutes after local midnight), by the rules above.
    [[nodiscard]] Time to_utc(const CivilDate& date, int minute_of_day) const;
    [[nodiscard]] CivilDate date_of(Time at) const;
    // "12:45" local.
    [[nodiscard]] std::string clock_text(Time at) const;

private:
    TimeZone(const date::time_zone* zone, std::string name) : zone_(zone), name_(std::move(name)) {}
    const date::time_zone* zone_;  // owned by the library's database, lives as long as the process
    std::string name_;
};

}  // namespace optio::service::calendar
