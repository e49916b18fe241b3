// Recurrence and time zones of schedule.yaml entries: a daily local time
// stays at that local time across DST changes, a local time the clocks skip
// or repeat follows the documented rule, weekly days and dates excepted.
#include <gtest/gtest.h>

#include "service/arbiter.h"
#include "service/calendar.h"
#include "service/schedule.h"

namespace optio::service {
namespace {

Schedule schedule_of(const std::string& yaml) {
    auto schedule = parse_schedule(yaml, "schedule.yaml");
    EXPECT_TRUE(schedule.ok()) << (schedule.ok() ? "" : schedule.diagnostics().items().front().message);
    return schedule.ok() ? std::move(schedule).value() : Schedule{};
}

std::vector<std::string> times(const Schedule& schedule, const std::string& from, const std::string& to) {
    std::vector<std::string> out;
    for (const auto& occurrence : occurrences(schedule, *parse_iso_time(from), *parse_iso_time(to)))
        out.push_back(iso_text(occurrence.at) + (occurrence.excepted ? " excepted" : ""));
    return out;
}

TEST(ScheduleCalendar, DailyLocalTimeStaysLocalAcrossSpringForward) {
    const auto schedule =
        schedule_of("timezone: Europe/Madrid\nentries:\n  - {id: menu, usecase: announcer, at: \"12:45\"}\n");
    // Madrid goes from UTC+1 to UTC+2 on 2026-03-29 at 02:00.
    EXPECT_EQ(times(schedule, "2026-03-28T00:00:00Z", "2026-03-30T00:00:00Z"),
              (std::vector<std::string>{"2026-03-28T11:45:00Z", "2026-03-29T10:45:00Z"}));
}

TEST(ScheduleCalendar, DailyLocalTimeStaysLocalAcrossFallBack) {
    const auto schedule =
        schedule_of("timezone: Europe/Madrid\nentries:\n  - {id: menu, usecase: announcer, at: \"12:45\"}\n");
    // Back from UTC+2 to UTC+1 on 2026-10-25 at 03:00.
    EXPECT_EQ(times(schedule, "2026-10-24T00:00:00Z", "2026-10-26T00:00:00Z"),
              (std::vector<std::string>{"2026-10-24T10:45:00Z", "2026-10-25T11:45:00Z"}));
}

TEST(ScheduleCalendar, NonexistentLocalTimeIsTheMomentTheClocksChange) {
    const auto schedule =
        schedule_of("timezone: Europe/Madrid\nentries:\n  - {id: night, usecase: charge, at: \"02:30\"}\n");
    // 02:30 does not exist on 2026-03-29: the first instant after the gap, 03:00 local (01:00 UTC).
    EXPECT_EQ(times(schedule, "2026-03-28T12:00:00Z", "2026-03-30T12:00:00Z"),
              (std::vector<std::string>{"2026-03-29T01:00:00Z", "2026-03-30T00:30:00Z"}));
}

TEST(ScheduleCalendar, AmbiguousLocalTimeIsTheEarlierOne) {
    const auto schedule =
        schedule_of("timezone: Europe/Madrid\nentries:\n  - {id: night, usecase: charge, at: \"02:30\"}\n");
    // 02:30 happens twice on 2026-10-25 (CEST, then CET): once, at the first (00:30 UTC).
    EXPECT_EQ(times(schedule, "2026-10-24T12:00:00Z", "2026-10-26T12:00:00Z"),
              (std::vector<std::string>{"2026-10-25T00:30:00Z", "2026-10-26T01:30:00Z"}));
}

TEST(ScheduleCalendar, WeeklyDaysAndExceptedDates) {
    const auto schedule = schedule_of(R"(timezone: UTC
entries:
  - id: gym
    usecase: announcer
    at: "09:00"
    days: [thu, mon]
    except: [2026-12-21]
)");
    // 2026-12-17 is a Thursday; Monday the 21st is excepted (listed, marked), Thursday the 24th is not.
    EXPECT_EQ(times(schedule, "2026-12-17T00:00:00Z", "2026-12-25T00:00:00Z"),
              (std::vector<std::string>{"2026-12-17T09:00:00Z", "2026-12-21T09:00:00Z excepted",
                                        "2026-12-24T09:00:00Z"}));
    // The next one to run after the 17th skips the excepted Monday.
    EXPECT_EQ(iso_text(*next_occurrence(schedule, *parse_iso_time("2026-12-17T10:00:00Z"))),
              "2026-12-24T09:00:00Z");
}

TEST(ScheduleCalendar, EntryZoneOverridesTheSchedulesAndOnceKeepsItsOffset) {
    const auto schedule = schedule_of(R"(timezone: Europe/Madrid
entries:
  - {id: madrid, usecase: announcer, at: "12:45"}
  - {id: new-york, usecase: announcer, at: "12:45", timezone: America/New_York}
  - {id: visit, usecase: videocall, once: "2026-12-17T16:00:00+01:00"}
)");
    EXPECT_EQ(
        times(schedule, "2026-12-17T00:00:00Z", "2026-12-18T00:00:00Z"),
        (std::vector<std::string>{"2026-12-17T11:45:00Z", "2026-12-17T15:00:00Z", "2026-12-17T17:45:00Z"}));
}

TEST(ScheduleCalendar, LocalDatesAndWeekdays) {
    const auto zone = calendar::TimeZone::find("Europe/Madrid");
    ASSERT_TRUE(zone.ok());
    // 23:30 UTC on the 31st is already the 1st in Madrid.
    EXPECT_EQ(calendar::date_text(zone->date_of(*parse_iso_time("2026-12-31T23:30:00Z"))), "2027-01-01");
    EXPECT_EQ(zone->clock_text(*parse_iso_time("2026-12-31T23:30:00Z")), "00:30");
    EXPECT_EQ(calendar::weekday(*calendar::parse_date("2026-12-17")), 3);  // Thursday
    EXPECT_FALSE(calendar::parse_date("2026-02-30"));
    const auto unknown = calendar::TimeZone::find("Europe/Madird");
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.diagnostics().items().front().code, "schedule.bad-zone");
    EXPECT_EQ(unknown.diagnostics().items().front().notes.front(), "did you mean 'Europe/Madrid'?");
}

}  // namespace
}  // namespace optio::service
