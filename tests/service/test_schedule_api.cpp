// The schedule through the service's HTTP routes (docs/api.md, "Service"):
// the day's occurrences with their states, entries added, replaced and
// deleted (written to schedule.yaml and in force at once), and bad bodies
// refused with located errors.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/file.h"
#include "home.h"
#include "service/http_routes.h"

namespace optio::service::testing {
namespace {

using json = nlohmann::json;

constexpr const char* SCHEDULE = R"(# comments are not kept once the API writes
timezone: Europe/Madrid
entries:
  - {id: menu, usecase: announcer, label: menu, at: "12:45", except: [2026-12-18]}
)";

class ScheduleApi : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("schedule-api", "usecases:\n  announcer: {estimate: 2m}\n");
        std::ofstream(home_ / "schedule.yaml") << SCHEDULE;
        robot_ = std::make_unique<SimRobot>(clock_, "durations:\n  default: 10s\n");
        service_ = open_service(home_, clock_, &log_);
        ASSERT_TRUE(service_);
        ASSERT_TRUE(add_robot(*service_, "clarc1", *robot_->link, home_));
        routes_ = http_routes(*service_);
    }
    void TearDown() override {
        service_.reset();
        if (!getenv("KEEP")) std::filesystem::remove_all(home_);
    }
    // Calls the route as the studio's server does once its checks passed.
    std::pair<int, json> call(const std::string& method, const std::string& path, const json& body = nullptr,
                              std::map<std::string, std::string> query = {}) {
        std::vector<std::string> segments;
        for (std::size_t at = 1; at < path.size();) {
            const auto slash = path.find('/', at);
            segments.push_back(path.substr(at, slash == std::string::npos ? std::string::npos : slash - at));
            at = slash == std::string::npos ? path.size() : slash + 1;
        }
        for (const auto& route : routes_) {
            if (route.method != method || route.pattern.size() != segments.size()) continue;
            std::vector<std::string> params;
            bool match = true;
            for (std::size_t i = 0; i < segments.size() && match; ++i) {
                if (route.pattern[i] == "{}") {
                    params.push_back(segments[i]);
                } else {
                    match = route.pattern[i] == segments[i];
                }
            }
            if (!match) continue;
            server::HttpRequest request;
            request.method = method;
            request.path = path;
            request.query = std::move(query);
            const auto response = route.handler(request, params, body);
            return {response.status, json::parse(response.body)};
        }
        ADD_FAILURE() << "no route " << method << " " << path;
        return {0, nullptr};
    }
    std::string file_text() { return *read_text_file(home_ / "schedule.yaml", "test"); }

    robot::VirtualClock clock_;
    std::filesystem::path home_;
    std::unique_ptr<SimRobot> robot_;
    std::unique_ptr<Service> service_;
    EventLog log_;
    std::vector<server::MountedRoute> routes_;
};

TEST_F(ScheduleApi, TodaysOccurrencesCarryTheirState) {
    auto [status, day] = call("GET", "/api/service/schedule");
    ASSERT_EQ(status, 200) << day.dump();
    EXPECT_EQ(day["timezone"], "Europe/Madrid");
    ASSERT_EQ(day["entries"].size(), 1U);
    EXPECT_EQ(day["entries"][0]["id"], "menu");
    EXPECT_EQ(day["entries"][0]["at"], "12:45");
    EXPECT_EQ(day["entries"][0]["after_downtime"], "skip");
    ASSERT_EQ(day["occurrences"].size(), 1U) << day.dump();
    EXPECT_EQ(day["occurrences"][0],
              json::parse(R"({"entry": "menu", "at": "2026-12-17T11:45:00Z", "usecase": "announcer",
                             "label": "menu", "robot": null, "mission": null, "state": "upcoming"})"));

    service_->run_until(at(11, 50));
    day = call("GET", "/api/service/schedule").second;
    EXPECT_EQ(day["occurrences"][0]["state"], "created") << day.dump();
    ASSERT_TRUE(day["occurrences"][0]["mission"].is_number());
    EXPECT_EQ(day["occurrences"][0]["robot"], "clarc1");
    const auto mission =
        call("GET", "/api/service/missions/" + day["occurrences"][0]["mission"].dump()).second;
    EXPECT_EQ(mission["mission"]["schedule_entry"], "menu");

    // Tomorrow (18 December) is excepted.
    const auto tomorrow = call("GET", "/api/service/schedule", nullptr,
                               {{"from", "2026-12-18T00:00:00+01:00"}, {"to", "2026-12-19T00:00:00+01:00"}});
    ASSERT_EQ(tomorrow.first, 200);
    ASSERT_EQ(tomorrow.second["occurrences"].size(), 1U);
    EXPECT_EQ(tomorrow.second["occurrences"][0]["state"], "excepted");
    EXPECT_EQ(tomorrow.second["occurrences"][0]["at"], "2026-12-18T11:45:00Z");

    // The status (retained on MQTT) lists today's schedule too.
    const auto service_status = call("GET", "/api/service/status").second;
    EXPECT_EQ(service_status["schedule"]["timezone"], "Europe/Madrid");
    EXPECT_EQ(service_status["schedule"]["today"], day["occurrences"]) << service_status.dump();

    const auto bad = call("GET", "/api/service/schedule", nullptr, {{"from", "tomorrow"}});
    EXPECT_EQ(bad.first, 400);
    EXPECT_EQ(bad.second["error"]["code"], "schedule.bad-window");
}

TEST_F(ScheduleApi, EntriesAreAddedReplacedAndDeletedInForceAtOnce) {
    // Added without an id: one is made from the use case.
    auto [status, added] = call("POST", "/api/service/schedule/entries",
                                json::parse(R"({"usecase": "announcer", "label": "tea", "at": "14:00",
                                                "deadline": "20m", "after_downtime": {"late": "15m"}})"));
    ASSERT_EQ(status, 201) << added.dump();
    EXPECT_EQ(added["entry"]["id"], "announcer-1");
    EXPECT_EQ(added["entry"]["after_downtime"]["late"], "15m");
    EXPECT_NE(file_text().find("announcer-1"), std::string::npos);
    EXPECT_EQ(file_text().find("comments are not kept once"), std::string::npos);
    EXPECT_GE(
        log_.find("schedule", "schedule entry announcer-1 added: announcer daily at 14:00 Europe/Madrid"), 0)
        << log_.text();

    // Replaced: the tea moves to 15:00.
    auto replaced = call("PUT", "/api/service/schedule/entries/announcer-1",
                         json::parse(R"({"usecase": "announcer", "label": "tea", "at": "15:00"})"));
    ASSERT_EQ(replaced.first, 200) << replaced.second.dump();
    EXPECT_EQ(replaced.second["entry"]["at"], "15:00");

    // In force at once: the 15:00 (14:00 UTC) tea is created, the menu too; the old 14:00 is not.
    service_->run_until(at(14, 30));
    int teas = 0;
    for (const auto& mission : service_->missions())
        if (mission.schedule_entry == "announcer-1") {
            ++teas;
            EXPECT_EQ(mission.request.earliest_start, at(14, 0));
            EXPECT_FALSE(mission.request.deadline);
        }
    EXPECT_EQ(teas, 1) << log_.text();

    // The file reads back as the service holds it.
    auto reread = read_schedule((home_ / "schedule.yaml").string());
    ASSERT_TRUE(reread.ok());
    ASSERT_EQ(reread->entries.size(), 2U);
    EXPECT_EQ(to_json(reread->entries[1]).dump(), replaced.second["entry"].dump());

    const auto deleted = call("DELETE", "/api/service/schedule/entries/announcer-1");
    EXPECT_EQ(deleted.first, 200);
    EXPECT_EQ(deleted.second, json::parse(R"({"deleted": "announcer-1"})"));
    EXPECT_EQ(call("DELETE", "/api/service/schedule/entries/announcer-1").first, 404);
    EXPECT_EQ(read_schedule((home_ / "schedule.yaml").string())->entries.size(), 1U);
}

TEST_F(ScheduleApi, BadBodiesAreRefusedWithLocatedErrors) {
    struct Bad {
        const char* body;
        int status;
        const char* code;
        const char* where;
    };
    const Bad cases[] = {
        {R"({"usecase": "anouncer", "at": "12:00"})", 400, "service.unknown-use-case", "$.usecase"},
        {R"({"usecase": "videocall", "objects": ["ana:patiant"], "at": "12:00"})", 400,
         "usecase.unknown-type", "$.objects[0]:1:5"},
        {R"({"usecase": "announcer", "at": "12h"})", 400, "schedule.bad-time", "$.at"},
        {R"({"usecase": "announcer", "at": "12:00", "days": ["monday"]})", 400, "schedule.bad-day",
         "$.days[0]"},
        {R"({"usecase": "announcer", "at": "12:00", "timezone": "Madrid"})", 400, "schedule.bad-zone",
         "$.timezone"},
        {R"({"usecase": "announcer", "once": "2026-12-24 16:00"})", 400, "schedule.bad-time", "$.once"},
        {R"({"usecase": "announcer", "at": "12:00", "priority": "high"})", 400, "service.bad-request",
         "$.priority"},
        {R"({"usecase": "announcer", "at": "12:00", "robot": "clarc9"})", 400, "service.unknown-robot",
         "$.robot"},
        {R"({"usecase": "announcer"})", 400, "schedule.bad-when", "$.at"},
        {R"({"id": "menu", "usecase": "announcer", "at": "12:00"})", 409, "schedule.duplicate-id", "$.id"},
        {R"(["announcer"])", 400, "schedule.shape", "$."},
    };
    for (const auto& bad : cases) {
        const auto [status, answer] = call("POST", "/api/service/schedule/entries", json::parse(bad.body));
        EXPECT_EQ(status, bad.status) << bad.body << answer.dump();
        EXPECT_EQ(answer["error"]["code"], bad.code) << bad.body << answer.dump();
        EXPECT_EQ(answer["error"]["where"], bad.where) << bad.body << answer.dump();
    }
    const auto mismatch = call("PUT", "/api/service/schedule/entries/menu",
                               json::parse(R"({"id": "other", "usecase": "announcer", "at": "12:00"})"));
    EXPECT_EQ(mismatch.first, 400);
    EXPECT_EQ(mismatch.second["error"]["code"], "schedule.bad-id");
    const auto unknown = call("PUT", "/api/service/schedule/entries/nothing",
                              json::parse(R"({"usecase": "announcer", "at": "12:00"})"));
    EXPECT_EQ(unknown.first, 404);
    EXPECT_EQ(unknown.second["error"]["code"], "schedule.unknown-entry");
    // Nothing refused reached the file.
    EXPECT_EQ(read_schedule((home_ / "schedule.yaml").string())->entries.size(), 1U);
}

}  // namespace
}  // namespace optio::service::testing
