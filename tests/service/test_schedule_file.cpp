// PROJECT/schedule.yaml: every bad entry is refused with a stable code at its
// file:line:col, request fields are checked against the use case as a mission
// request is, and what the API writes reads back the same.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/file.h"
#include "home.h"
#include "service/mission_json.h"
#include "service/schedule.h"

namespace optio::service::testing {
namespace {

struct BadEntry {
    const char* yaml;
    const char* code;
    const char* where;
};

Diagnostic refusal(const std::string& yaml) {
    auto schedule = parse_schedule(yaml, "schedule.yaml");
    EXPECT_FALSE(schedule.ok()) << yaml;
    return schedule.ok() ? Diagnostic{} : schedule.diagnostics().items().front();
}

TEST(ScheduleFile, EveryBadEntryIsLocatedWithItsCode) {
    const BadEntry cases[] = {
        {"entries:\n  - {id: menu, usecase: announcer, at: \"25:00\"}\n", "schedule.bad-time",
         "schedule.yaml:2:40"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: noon\n", "schedule.bad-time",
         "schedule.yaml:4:9"},
        {"entries:\n  - {id: visit, usecase: videocall, once: \"2026-12-24T16:00:00\"}\n",
         "schedule.bad-time", "schedule.yaml:2:43"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: \"12:45\"\n    days: [mon, fry]\n",
         "schedule.bad-day", "schedule.yaml:5:17"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: \"12:45\"\n    timezone: Europe/Madird\n",
         "schedule.bad-zone", "schedule.yaml:5:15"},
        {"timezone: Mars/Olympus\n", "schedule.bad-zone", "schedule.yaml:1:11"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: \"12:45\"\n    except: [2026-12-25, "
         "2026-13-01]\n",
         "schedule.bad-date", "schedule.yaml:5:26"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: \"12:45\"\n    deadline: soon\n",
         "schedule.bad-duration", "schedule.yaml:5:15"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: \"12:45\"\n    after_downtime: later\n",
         "schedule.bad-policy", "schedule.yaml:5:21"},
        {"entries:\n  - id: menu\n    usecase: announcer\n    at: \"12:45\"\n    after_downtime: {late: "
         "forever}\n",
         "schedule.bad-duration", "schedule.yaml:5:28"},
        {"entries:\n  - {id: menu, usecase: announcer}\n", "schedule.bad-when", "schedule.yaml:2:5"},
        {"entries:\n  - {id: menu, usecase: announcer, at: \"12:45\", once: \"2026-12-24T16:00:00Z\"}\n",
         "schedule.bad-when", "schedule.yaml:2:55"},
        {"entries:\n  - {usecase: announcer, at: \"12:45\"}\n", "schedule.bad-id", "schedule.yaml:2:5"},
        {"entries:\n  - {id: menu, usecase: announcer, at: \"12:45\"}\n  - {id: menu, usecase: charge, at: "
         "\"13:00\"}\n",
         "schedule.duplicate-id", "schedule.yaml:3:10"},
        {"entries:\n  - {id: menu, usecase: announcer, at: \"12:45\", earliest_start: "
         "\"2026-12-17T12:00:00Z\"}\n",
         "schedule.bad-field", "schedule.yaml:2:65"},
        {"timezone: UTC\nentry: []\n", "schedule.unknown-key", "schedule.yaml:2:1"},
        {"entries: {menu: 1}\n", "schedule.shape", "schedule.yaml:1:10"},
        {"entries:\n  - {id: menu, usecase: announcer, at: \"12:45\"\n", "schedule.syntax", ""},
        // Request fields: the mission request's own checks and codes.
        {"entries:\n  - {id: menu, usecase: announcer, at: \"12:45\", priority: high}\n",
         "service.bad-request", "schedule.yaml:2:59"},
        {"entries:\n  - {id: menu, usecase: announcer, at: \"12:45\", colour: red}\n", "service.bad-request",
         "schedule.yaml:2:57"},
    };
    for (const auto& bad : cases) {
        const auto diagnostic = refusal(bad.yaml);
        EXPECT_EQ(diagnostic.code, bad.code) << bad.yaml << diagnostic.message;
        if (std::string(bad.where).empty()) {
            EXPECT_EQ(diagnostic.span.file, "schedule.yaml") << bad.yaml;
            EXPECT_TRUE(diagnostic.span.known()) << bad.yaml;
        } else {
            EXPECT_EQ(diagnostic.span.to_string(), bad.where) << bad.yaml << diagnostic.message;
        }
        EXPECT_FALSE(diagnostic.message.empty());
    }
}

TEST(ScheduleFile, RequestFieldsAreCheckedAgainstTheUseCaseWhenTheServiceOpens) {
    const auto home = make_home("schedule-file", "");
    const auto open_with = [&](const std::string& yaml) {
        std::ofstream(home / "schedule.yaml") << yaml;
        ServiceOptions options;
        options.project = home;
        options.epoch = DAY;
        robot::VirtualClock clock;
        auto opened = Service::open(options, clock);
        EXPECT_FALSE(opened.ok()) << yaml;
        return opened.ok() ? Diagnostic{} : first_error(opened.diagnostics());
    };
    const auto file = (home / "schedule.yaml").string();
    const auto unknown = open_with("entries:\n  - id: menu\n    usecase: anouncer\n    at: \"12:45\"\n");
    EXPECT_EQ(unknown.code, "service.unknown-use-case");
    EXPECT_EQ(unknown.span.to_string(), file + ":3:14");
    EXPECT_EQ(unknown.notes.front(), "did you mean 'announcer'?");
    // The bad type's position inside the text moves the column on: "ana:patiant" at 4:15, the type at 4:19.
    const auto type = open_with(
        "entries:\n  - id: call\n    usecase: videocall\n    objects: [ana:patiant]\n    at: \"16:00\"\n");
    EXPECT_EQ(type.code, "usecase.unknown-type") << type.message;
    EXPECT_EQ(type.span.to_string(), file + ":4:19") << type.message;
    std::filesystem::remove_all(home);
}

TEST(ScheduleFile, WrittenScheduleReadsBackTheSame) {
    const std::string yaml = R"yaml(timezone: Europe/Madrid
entries:
  - id: menu
    usecase: announcer
    label: "12:45 menu"
    priority: 5
    at: "12:45"
    days: [mon, tue]
    except: [2026-12-25]
    deadline: 10m
    after_downtime: {late: 30m}
  - id: call
    usecase: videocall
    objects: [ana:patient]
    init: ["(in_hall ana hall_tv)"]
    once: 2026-12-24T16:00:00+01:00
    timezone: UTC
)yaml";
    const auto schedule = parse_schedule(yaml, "schedule.yaml");
    ASSERT_TRUE(schedule.ok()) << schedule.diagnostics().items().front().message;
    const auto written = schedule_yaml(*schedule);
    const auto again = parse_schedule(written, "written.yaml");
    ASSERT_TRUE(again.ok()) << written;
    ASSERT_EQ(again->entries.size(), 2U);
    for (std::size_t i = 0; i < 2; ++i)
        EXPECT_EQ(to_json(again->entries[i]).dump(), to_json(schedule->entries[i]).dump()) << written;
    EXPECT_EQ(again->timezone, "Europe/Madrid");
    EXPECT_EQ(to_json(again->entries[0])["after_downtime"]["late"], "30m");
    EXPECT_EQ(to_json(again->entries[0])["label"], "12:45 menu");
    EXPECT_EQ(to_json(again->entries[1])["once"], "2026-12-24T16:00:00+01:00");
    EXPECT_EQ(to_json(again->entries[1])["after_downtime"], "skip");  // the default
}

}  // namespace
}  // namespace optio::service::testing
