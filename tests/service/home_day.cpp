#include "home_day.h"

#include <gtest/gtest.h>

namespace optio::service::testing {
namespace {

Time at_of(const EventLog& log, int index) {
    return log.events[static_cast<std::size_t>(index)].at;
}

}  // namespace

const char* const HOME_SCHEDULE = R"(# The home's day, in Madrid.
timezone: Europe/Madrid
entries:
  - id: menu
    usecase: announcer
    label: announcer
    requester: the kitchen
    at: "12:45"
  - id: medication-noon
    usecase: reminder
    label: medication round
    at: "12:50"
    deadline: 10m
)";

MissionRequest announcer(Time shift) {
    MissionRequest request;
    request.use_case = "announcer";
    request.earliest_start = at(12, 45) + shift;
    request.requester = "the kitchen";
    request.label = "announcer";
    return request;
}

MissionRequest call_for_ana(Time shift) {
    MissionRequest request;
    request.use_case = "videocall";
    request.objects = {"ana:patient"};
    request.init = {"(in_hall ana hall_tv)", "(current_patient ana)"};
    request.goals = {"(attended ana)"};
    request.earliest_start = at(12, 50) + shift;
    request.requester = "ana's family";
    request.label = "videocall for ana";
    return request;
}

MissionRequest urgent_call(Time shift) {
    MissionRequest request;
    request.use_case = "videocall";
    request.priority = 9;
    request.earliest_start = at(12, 47) + shift;
    request.requester = "the doctor";
    request.label = "urgent call";
    return request;
}

MissionRequest medication(Time shift) {
    MissionRequest request;
    request.use_case = "reminder";
    request.earliest_start = at(12, 50) + shift;
    request.deadline = at(13, 0) + shift;
    request.requester = "the nurse station";
    request.label = "medication round";
    return request;
}

// Every start, preemption and resumption of the day, its times `shift` after the UTC ones.
void expect_home_day(const EventLog& log, Time shift) {
    const auto trace = log.text();
    // Charging first: nothing is ready at midnight.
    const int idle_charge = log.find("started", "started charge on clarc1");
    ASSERT_GE(idle_charge, 0) << trace;
    EXPECT_LT(at_of(log, idle_charge), at(12, 45) + shift);

    // The announcer at 12:45, preempted at a safe point for the urgent call, then resumed.
    const int started = log.find("started", "started announcer on clarc1");
    ASSERT_GE(started, 0) << trace;
    EXPECT_EQ(at_of(log, started), at(12, 45) + shift) << trace;
    const int preempting = log.find("preempting", "urgent call (priority 9) takes over from announcer");
    const int preempted = log.find("preempted", "announcer suspended");
    const int urgent = log.find("started", "started urgent call");
    const int resumed =
        log.find("resumed", "resumed announcer on clarc1, replanning from the observed state");
    ASSERT_GE(preempting, 0) << trace;
    EXPECT_EQ(at_of(log, preempting), at(12, 47) + shift) << trace;
    ASSERT_GT(preempted, preempting) << trace;
    // The safe point: the running action (print 1 s, then move 2 min) ended first.
    EXPECT_EQ(at_of(log, preempted), at(12, 47) + shift + 1'000) << trace;
    ASSERT_GT(urgent, preempted) << trace;
    ASSERT_GT(resumed, urgent) << trace;

    // Ana's call waits for the announcer, and says why.
    const int waits = log.find("waits", "videocall for ana waits: announcer has priority until");
    ASSERT_GE(waits, 0) << trace;
    EXPECT_GT(waits, resumed) << trace;
    const int ana = log.find("started", "started videocall for ana");
    ASSERT_GT(ana, waits) << trace;
    EXPECT_GT(ana, log.find("finished", "announcer done")) << trace;

    // The medication round: reported at risk before its deadline, then missed.
    const int risk = log.find("deadline_at_risk", "medication round cannot meet its deadline");
    const int missed = log.find("missed", "medication round missed");
    ASSERT_GE(risk, 0) << trace;
    ASSERT_GT(missed, risk) << trace;
    EXPECT_LT(at_of(log, risk), at(13, 0) + shift);
    EXPECT_EQ(at_of(log, missed), at(13, 0) + shift) << trace;

    // Low battery at 15:00 UTC: charging before anything else.
    const int low = log.find("idle", "charge first: battery_level < 20");
    ASSERT_GE(low, 0) << trace;
    EXPECT_EQ(at_of(log, low), at(15, 0)) << trace;

    // The menu was said once: the resumed announcer did not start over.
    int menus = 0;
    for (const auto& line : log.of("progress"))
        menus += line.find("(say_menu hall_announce)") != std::string::npos;
    EXPECT_EQ(menus, 1) << trace;
}

}  // namespace optio::service::testing
