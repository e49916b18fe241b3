#include "service/calendar.h"

#include <charconv>
#include <cstdio>

#include <date/tz.h>

#include "core/text.h"

namespace optio::service::calendar {

namespace {

constexpr const char* WEEKDAYS[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};

date::local_days local_days_of(const CivilDate& civil) {
    return date::local_days{date::year{civil.year} / date::month{civil.month} / date::day{civil.day}};
}

CivilDate civil_of(const date::year_month_day& ymd) {
    return {static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()),
            static_cast<unsigned>(ymd.day())};
}

std::optional<int> number(const std::string& text, std::size_t from, std::size_t length) {
    int value = 0;
    const char* begin = text.data() + from;
    const auto [end, error] = std::from_chars(begin, begin + length, value);
    if (error != std::errc() || end != begin + length) return std::nullopt;
    return value;
}

}  // namespace

std::optional<CivilDate> parse_date(const std::string& text) {
    if (text.size() != 10 || text[4] != '-' || text[7] != '-') return std::nullopt;
    const auto year = number(text, 0, 4);
    const auto month = number(text, 5, 2);
    const auto day = number(text, 8, 2);
    if (!year || !month || !day || *year < 1900 || *month < 1 || *day < 1) return std::nullopt;
    const date::year_month_day ymd{date::year{*year} / date::month{static_cast<unsigned>(*month)} /
                                   date::day{static_cast<unsigned>(*day)}};
    if (!ymd.ok()) return std::nullopt;
    return civil_of(ymd);
}

std::string date_text(const CivilDate& civil) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%04d-%02u-%02u", civil.year, civil.month, civil.day);
    return buffer;
}

CivilDate add_days(const CivilDate& civil, int days) {
    return civil_of(date::year_month_day{local_days_of(civil) + date::days{days}});
}

int weekday(const CivilDate& civil) {
    // ISO: Monday 1 ... Sunday 7.
    return static_cast<int>(date::weekday{local_days_of(civil)}.iso_encoding()) - 1;
}

const char* weekday_name(int day) {
    return day >= 0 && day < 7 ? WEEKDAYS[day] : "?";
}

std::optional<int> weekday_from(const std::string& name) {
    for (int day = 0; day < 7; ++day)
        if (name == WEEKDAYS[day]) return day;
    return std::nullopt;
}

Result<TimeZone> TimeZone::find(const std::string& name) {
    try {
        return TimeZone(date::locate_zone(name), name);
    } catch (const std::exception& error) {
        Diagnostic diagnostic;
        diagnostic.code = "schedule.bad-zone";
        diagnostic.message = "'" + name + "' is not a time zone of the tz database (Europe/Madrid, UTC, ...)";
        try {
            std::vector<std::string> names;
            for (const auto& zone : date::get_tzdb().zones) names.emplace_back(zone.name());
            if (const auto close = closest_match(name, names); !close.empty())
                diagnostic.notes.push_back("did you mean '" + close + "'?");
        } catch (const std::exception& database) {
            diagnostic.notes.push_back(std::string("the tz database cannot be read: ") + database.what());
        }
        return diagnostic;
    }
}

Time TimeZone::to_utc(const CivilDate& civil, int minute_of_day) const {
    const auto local = local_days_of(civil) + std::chrono::minutes(minute_of_day);
    // choose::earliest: the earlier of an ambiguous time; a nonexistent one maps to the change itself.
    const auto utc = zone_->to_sys(local, date::choose::earliest);
    return std::chrono::duration_cast<std::chrono::milliseconds>(utc.time_since_epoch()).count();
}

CivilDate TimeZone::date_of(Time at) const {
    const auto local =
        zone_->to_local(date::sys_time<std::chrono::milliseconds>(std::chrono::milliseconds(at)));
    return civil_of(date::year_month_day{date::floor<date::days>(local)});
}

std::string TimeZone::clock_text(Time at) const {
    const auto local =
        zone_->to_local(date::sys_time<std::chrono::milliseconds>(std::chrono::milliseconds(at)));
    const auto minutes =
        std::chrono::duration_cast<std::chrono::minutes>(local - date::floor<date::days>(local)).count();
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%02d:%02d", static_cast<int>(minutes / 60),
                  static_cast<int>(minutes % 60));
    return buffer;
}

}  // namespace optio::service::calendar
