// The compressed day at the home (tests/service/test_compressed_day.cpp in
// this process, test_serve_compressed_day.cpp across processes): its
// schedule.yaml, its missions, and what its event stream must show.
#pragma once

#include "home.h"

namespace optio::service::testing {

inline constexpr Time HOUR = 3'600'000;

// The home's day in Madrid (UTC+1 in December): the menu at 12:45, a medication round at 12:50.
extern const char* const HOME_SCHEDULE;

// The day's missions, their times `shift` after the UTC ones.
[[nodiscard]] MissionRequest announcer(Time shift);
[[nodiscard]] MissionRequest call_for_ana(Time shift);
[[nodiscard]] MissionRequest urgent_call(Time shift);
[[nodiscard]] MissionRequest medication(Time shift);

// Every start, preemption and resumption of the day, its times `shift` after the UTC ones.
void expect_home_day(const EventLog& log, Time shift);

}  // namespace optio::service::testing
