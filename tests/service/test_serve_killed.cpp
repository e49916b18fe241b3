// `optio serve` as a deployment runs it: a real mosquitto on a free loopback
// port, the simulated robot served over MQTT by `optio robot sim`, the
// service a child process driven over its HTTP API. Killed with SIGKILL in
// the middle of a mission and started again: nothing accepted is lost,
// nothing done is done again, and the interrupted mission is resumed by its
// policy. Bad requests get a clear error and the service keeps serving.
#include <gtest/gtest.h>

#include "../robot/links/broker.h"
#include "home.h"
#include "served.h"
#include "service/arbiter.h"

namespace optio::service::testing {
namespace {

namespace fs = std::filesystem;
using robot::testing::Broker;
using robot::testing::Child;
using robot::testing::free_port;
using robot::testing::wait_until;
using json = nlohmann::json;

constexpr const char* SCENARIO = "durations:\n  default: 200ms\n  print: 20ms\n  move: 1500ms\n";

class ServeKilled : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("killed", "usecases:\n  announcer: {policy: preempt, estimate: 1m}\n");
        std::ofstream(home_ / "scenario.yaml") << SCENARIO;
        sim_ = std::make_unique<Child>(
            std::vector<std::string>{OPTIO, "robot", "sim", "--mqtt", broker_.url("clarc1"),
                                     "--robot-profile", (home_ / "robots" / "clarc").string(), "--scenario",
                                     (home_ / "scenario.yaml").string()},
            home_ / "sim.out");
    }
    void TearDown() override {
        serve_.reset();
        sim_.reset();
        fs::remove_all(home_);
    }
    void start_service() {
        port_ = free_port();
        serve_ = std::make_unique<Child>(
            std::vector<std::string>{OPTIO, "serve", home_.string(), "--robot",
                                     "clarc1=" + broker_.url("clarc1"), "--port", std::to_string(port_)},
            home_ / ("serve-" + std::to_string(port_) + ".out"));
        ASSERT_TRUE(wait_until([&] { return robot::testing::accepts_connections(port_); }))
            << serve_->output();
        api_ = std::make_unique<ServeApi>(port_);
    }
    json get(const std::string& path) { return api_->get(path); }
    httplib::Result post(const std::string& path, const std::string& body) { return api_->post(path, body); }
    json events() { return get("/api/service/events?after=0")["events"]; }
    int count(const json& list, const std::string& kind, const std::string& part) {
        int n = 0;
        for (const auto& event : list)
            n +=
                event["event"] == kind && event["message"].get<std::string>().find(part) != std::string::npos;
        return n;
    }

    Broker broker_{false};
    fs::path home_;
    std::unique_ptr<Child> sim_;
    std::unique_ptr<Child> serve_;
    std::unique_ptr<ServeApi> api_;
    int port_ = 0;
};

TEST_F(ServeKilled, KilledMidMissionThenRestartedLosesNothingAndRepeatsNothing) {
    ASSERT_TRUE(fs::exists(OPTIO)) << "optio is a build dependency of this test";
    start_service();
    const auto accepted =
        post("/api/service/missions", R"({"usecase": "announcer", "requester": "the kitchen"})");
    ASSERT_TRUE(accepted);
    ASSERT_EQ(accepted->status, 201) << accepted->body;
    const auto second = post("/api/service/missions", R"({"usecase": "announcer", "label": "second round"})");
    ASSERT_TRUE(second);
    ASSERT_EQ(second->status, 201) << second->body;
    // The first action done (a safe point stored), then kill -9.
    ASSERT_TRUE(
        wait_until([&] { return count(events(), "progress", "(move charging_base hall_announce)") >= 1; },
                   std::chrono::seconds(30)))
        << serve_->output();
    serve_->signal(SIGKILL);
    EXPECT_EQ(serve_->wait(), 128 + SIGKILL);

    start_service();
    ASSERT_TRUE(wait_until(
        [&] {
            const auto one = get("/api/service/missions/1")["mission"];
            const auto two = get("/api/service/missions/2")["mission"];
            return one.is_object() && one["state"] == "done" && two.is_object() && two["state"] == "done";
        },
        std::chrono::seconds(60)))
        << serve_->output();
    const auto all = events();
    EXPECT_EQ(count(all, "interrupted", "was running when the service stopped"), 1) << all.dump(1);
    EXPECT_EQ(get("/api/service/missions/1")["mission"]["runs"], 2);
    EXPECT_EQ(get("/api/service/missions/2")["mission"]["runs"], 1);
    // Each announcement made its first move and said the menu once: nothing was done twice.
    EXPECT_EQ(count(all, "progress", "(move charging_base hall_announce)"), 2) << all.dump(1);
    EXPECT_EQ(count(all, "progress", "(say_menu hall_announce)"), 2) << all.dump(1);
    EXPECT_EQ(count(all, "started", "started announcer for the kitchen"), 1) << all.dump(1);
    EXPECT_EQ(count(all, "resumed", "resumed announcer for the kitchen"), 1) << all.dump(1);
}

// The wall clock's now, in ms since the epoch, as the service reads it.
Time wall_now() {
    return std::chrono::duration_cast<std::chrono::milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

TEST_F(ServeKilled, KilledWithAScheduleThenRestartedCreatesNoOccurrenceTwice) {
    ASSERT_TRUE(fs::exists(OPTIO));
    const std::string soon = "  - {id: soon, usecase: announcer, label: soon round, once: \"" +
                             iso_text(wall_now() + 3000) + "\", after_downtime: {late: 10m}}\n";
    std::ofstream(home_ / "schedule.yaml") << "entries:\n" << soon;
    start_service();
    // The scheduled mission's first action done (a safe point stored), then kill -9.
    ASSERT_TRUE(wait_until(
        [&] {
            return count(events(), "progress", "soon round: done: (move charging_base hall_announce)") >= 1;
        },
        std::chrono::seconds(30)))
        << serve_->output() << events().dump(1);
    serve_->signal(SIGKILL);
    EXPECT_EQ(serve_->wait(), 128 + SIGKILL);

    // While it is down, two one-off entries come due: one may run late, one is skipped (the default).
    const Time due = wall_now() + 1500;  // written to the second: still after the kill
    std::ofstream(home_ / "schedule.yaml")
        << "entries:\n"
        << soon << "  - {id: late-one, usecase: announcer, label: late round, once: \"" << iso_text(due)
        << "\", after_downtime: {late: 10m}}\n"
        << "  - {id: skip-one, usecase: announcer, label: skipped round, once: \"" << iso_text(due)
        << "\"}\n";
    // Their time passes while the service is down.
    ASSERT_TRUE(wait_until([&] { return wall_now() > due + 1000; }));

    start_service();
    const auto by_entry = [&](const std::string& entry) {
        std::vector<json> out;
        const auto missions = get("/api/service/missions")["missions"];
        for (const auto& mission : missions)
            if (mission["schedule_entry"] == entry) out.push_back(mission);
        return out;
    };
    ASSERT_TRUE(wait_until(
        [&] {
            const auto soon_missions = by_entry("soon");
            const auto late_missions = by_entry("late-one");
            return soon_missions.size() == 1 && soon_missions[0]["state"] == "done" &&
                   late_missions.size() == 1 && late_missions[0]["state"] == "done";
        },
        std::chrono::seconds(60)))
        << serve_->output() << events().dump(1);
    const auto all = events();
    EXPECT_EQ(by_entry("soon").size(), 1U) << all.dump(1);
    EXPECT_EQ(by_entry("soon")[0]["runs"], 2) << all.dump(1);  // resumed after the kill, not made again
    EXPECT_EQ(by_entry("skip-one").size(), 0U) << all.dump(1);
    EXPECT_EQ(count(all, "scheduled", "(entry soon"), 1) << all.dump(1);
    EXPECT_EQ(count(all, "interrupted", "soon round was running when the service stopped"), 1) << all.dump(1);
    EXPECT_EQ(
        count(all, "scheduled", "(entry late-one, priority 0) late: the service was down when it was due"), 1)
        << all.dump(1);
    EXPECT_EQ(count(all, "skipped",
                    "(entry skip-one): the service was down when it was due (after_downtime: skip)"),
              1)
        << all.dump(1);
    // Each occurrence's state in the schedule.
    const auto schedule = get("/api/service/schedule?from=" + iso_text(due - 3'600'000) +
                              "&to=" + iso_text(due + 3'600'000))["occurrences"];
    std::map<std::string, std::string> states;
    for (const auto& occurrence : schedule) states[occurrence["entry"]] = occurrence["state"];
    EXPECT_EQ(states["soon"], "created") << schedule.dump(1);
    EXPECT_EQ(states["late-one"], "created") << schedule.dump(1);
    EXPECT_EQ(states["skip-one"], "skipped") << schedule.dump(1);
}

TEST_F(ServeKilled, BadRequestsGetAClearErrorAndTheServiceKeepsServing) {
    ASSERT_TRUE(fs::exists(OPTIO));
    start_service();
    const auto malformed = post("/api/service/missions", R"({"usecase": "announcer",)");
    ASSERT_TRUE(malformed);
    EXPECT_EQ(malformed->status, 400);
    EXPECT_EQ(json::parse(malformed->body)["error"]["code"], "studio.bad-json") << malformed->body;
    const auto unknown = post("/api/service/missions", R"({"usecase": "anouncer"})");
    ASSERT_TRUE(unknown);
    EXPECT_EQ(unknown->status, 400);
    const auto error = json::parse(unknown->body)["error"];
    EXPECT_EQ(error["code"], "service.unknown-use-case");
    EXPECT_EQ(error["where"], "$.usecase");
    EXPECT_EQ(error["notes"][0], "did you mean 'announcer'?");
    const auto type =
        post("/api/service/missions", R"({"usecase": "videocall", "objects": ["ana:patiant"]})");
    ASSERT_TRUE(type);
    EXPECT_EQ(json::parse(type->body)["error"]["where"], "$.objects[0]:1:5") << type->body;
    const auto priority = post("/api/service/missions", R"({"usecase": "announcer", "priority": "high"})");
    ASSERT_TRUE(priority);
    EXPECT_EQ(json::parse(priority->body)["error"]["message"], "$.priority: expected an integer");
    const auto deadline =
        post("/api/service/missions", R"({"usecase": "announcer", "deadline": "2000-01-01T00:00:00Z"})");
    ASSERT_TRUE(deadline);
    EXPECT_EQ(json::parse(deadline->body)["error"]["code"], "service.impossible-deadline");
    const auto no_mission = post("/api/service/missions/77/cancel", "");
    ASSERT_TRUE(no_mission);
    EXPECT_EQ(no_mission->status, 404);
    // Still serving.
    const auto status = get("/api/service/status");
    ASSERT_TRUE(status.is_object());
    EXPECT_EQ(status["robots"][0]["name"], "clarc1");
    const auto good = post("/api/service/missions", R"({"usecase": "announcer"})");
    ASSERT_TRUE(good);
    EXPECT_EQ(good->status, 201) << good->body;
}

}  // namespace
}  // namespace optio::service::testing
