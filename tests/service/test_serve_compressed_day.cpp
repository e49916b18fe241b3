// The compressed day of test_compressed_day.cpp, as deployed: a real
// mosquitto on a free loopback port, the robot simulated by `optio robot sim
// --virtual-clock` over MQTT, `optio serve --virtual-clock` a child process.
// The service leads the virtual time and the robot follows it (clock requests
// on its /cmd topic, docs/robot-protocol.md "Virtual time"), so the 2-minute
// moves and the 15:00 battery drop happen at their virtual times, in seconds.
// The menu and the medication round come from schedule.yaml (Madrid), Ana's
// call is booked over HTTP, the urgent call over the MQTT request topic; the
// day is then run with POST /api/service/clock and its event stream, read
// back over HTTP, must show every start, preemption and resumption.
#include <fstream>

#include <gtest/gtest.h>

#include "../robot/links/broker.h"
#include "home_day.h"
#include "robot/mqtt/mqtt_client.h"
#include "robot/mqtt/mqtt_settings.h"
#include "served.h"
#include "service/arbiter.h"
#include "service/mission_json.h"

namespace optio::service::testing {
namespace {

namespace fs = std::filesystem;
using robot::testing::Broker;
using robot::testing::Child;
using robot::testing::free_port;
using robot::testing::wait_until;
using json = nlohmann::json;

class ServeCompressedDay : public ::testing::Test {
protected:
    void SetUp() override {
        home_ = make_home("serve-day", HOME_DAY_SERVICE);
        std::ofstream(home_ / "schedule.yaml") << HOME_SCHEDULE;
        std::ofstream(home_ / "scenario.yaml") << HOME_DAY_SCENARIO;
        sim_ = std::make_unique<Child>(
            std::vector<std::string>{OPTIO, "robot", "sim", "--mqtt", broker_.url("clarc1"),
                                     "--robot-profile", (home_ / "robots" / "clarc").string(), "--scenario",
                                     (home_ / "scenario.yaml").string(), "--virtual-clock", "--quiet"},
            home_ / "sim.out");
        port_ = free_port();
        serve_ = std::make_unique<Child>(
            std::vector<std::string>{OPTIO, "serve", home_.string(), "--robot",
                                     "clarc1=" + broker_.url("clarc1"), "--profile", "clarc1=clarc", "--port",
                                     std::to_string(port_), "--mqtt", broker_.url(""), "--virtual-clock",
                                     iso_text(DAY)},
            home_ / "serve.out");
        ASSERT_TRUE(wait_until([&] { return robot::testing::accepts_connections(port_); }))
            << serve_->output();
        api_ = std::make_unique<ServeApi>(port_);
    }
    void TearDown() override {
        serve_.reset();
        sim_.reset();
        if (!getenv("KEEP")) fs::remove_all(home_);
    }
    json get(const std::string& path) { return api_->get(path); }
    httplib::Result post(const std::string& path, const json& body) { return api_->post(path, body); }
    // The service's events, as the in-process test's log holds them.
    EventLog events() {
        EventLog log;
        const auto all = get("/api/service/events?after=0")["events"];
        EXPECT_TRUE(all.is_array()) << all.dump();
        if (!all.is_array()) return log;
        for (const auto& item : all) {
            ServiceEvent event;
            event.sequence = item.value("seq", std::uint64_t{0});
            event.at = parse_iso_time(item.value("at", "")).value_or(0);
            event.kind = item.value("event", "");
            event.message = item.value("message", "");
            event.robot = item.value("robot", "");
            log.events.push_back(event);
        }
        return log;
    }
    std::string outputs() const { return "serve:\n" + serve_->output() + "\nsim:\n" + sim_->output(); }

    Broker broker_{false};
    fs::path home_;
    std::unique_ptr<Child> sim_;
    std::unique_ptr<Child> serve_;
    std::unique_ptr<ServeApi> api_;
    int port_ = 0;
};

TEST_F(ServeCompressedDay, EveryStartPreemptionAndResumptionIsInTheEventStream) {
    ASSERT_TRUE(fs::exists(OPTIO)) << "optio is a build dependency of this test";
    // The robot is online (its retained status reached the service) before time moves.
    ASSERT_TRUE(wait_until(
        [&] {
            const auto status = get("/api/service/status");
            return status["robots"].is_array() && !status["robots"].empty() &&
                   status["robots"][0].value("online", false);
        },
        std::chrono::seconds(30)))
        << outputs();
    EXPECT_EQ(get("/api/service/clock")["now"], iso_text(DAY));

    const Time madrid = -HOUR;  // 12:45 in Madrid is 11:45 UTC
    const auto ana = post("/api/service/missions", to_json(call_for_ana(madrid)));
    ASSERT_TRUE(ana);
    ASSERT_EQ(ana->status, 201) << ana->body;

    // The urgent call over MQTT, once the service says (its retained status) that it takes requests.
    std::mutex mutex;
    std::optional<json> answer;
    bool service_listens = false;
    robot::mqtt::MqttClient requester(
        robot::mqtt::parse_mqtt_url(broker_.url("")).value(), "optio-test-requester",
        std::vector<std::string>{"optio/service/answer", "optio/service/status"}, std::nullopt);
    requester.on_message([&](const std::string& topic, std::string_view payload) {
        auto body = json::parse(payload, nullptr, false);
        std::lock_guard lock(mutex);
        if (topic == "optio/service/status") service_listens = true;
        if (body.is_object() && body.value("request_id", "") == "urgent") answer = body;
    });
    requester.start();
    const auto heard = [&](const auto& condition) {
        return wait_until(
            [&] {
                std::lock_guard lock(mutex);
                return condition();
            },
            std::chrono::seconds(20));
    };
    ASSERT_TRUE(heard([&] { return service_listens; })) << outputs();
    auto urgent = to_json(urgent_call(madrid));
    urgent["request_id"] = "urgent";
    requester.publish("optio/service/request", urgent.dump(), false);
    ASSERT_TRUE(heard([&] { return answer.has_value(); })) << outputs();
    requester.stop();
    ASSERT_TRUE(answer->value("ok", false)) << answer->dump();

    // The day, to 16:00 UTC: the answer comes when the service's time is there.
    const auto ran = post("/api/service/clock", {{"until", iso_text(at(16, 0))}});
    ASSERT_TRUE(ran) << httplib::to_string(ran.error()) << outputs();
    ASSERT_EQ(ran->status, 200) << ran->body;
    EXPECT_EQ(json::parse(ran->body)["now"], iso_text(at(16, 0)));

    const EventLog log = events();
    expect_home_day(log, madrid);
    // The menu and the round came from the schedule, at their local times.
    const int menu = log.find("scheduled", "scheduled announcer for 12:45 Europe/Madrid (entry menu");
    ASSERT_GE(menu, 0) << log.text();
    EXPECT_EQ(log.events[static_cast<std::size_t>(menu)].at, at(11, 45)) << log.text();
    EXPECT_GE(log.find("scheduled", "scheduled medication round for 12:50 Europe/Madrid"), 0) << log.text();

    // Every mission ended as in the in-process day, each once; the announcer ran twice (preempted, resumed).
    EXPECT_EQ(log.of("accepted").size(), 2U)
        << log.text();  // the two requested; schedules and idle add the rest
    std::map<std::string, json> by_label;
    const auto missions = get("/api/service/missions");
    ASSERT_TRUE(missions["missions"].is_array()) << missions.dump(1);
    for (const auto& mission : missions["missions"]) by_label[mission.value("label", "")] = mission;
    ASSERT_EQ(by_label.count("announcer"), 1U) << missions.dump(1);
    EXPECT_EQ(by_label["announcer"]["state"], "done") << log.text();
    EXPECT_EQ(by_label["announcer"]["runs"], 2) << log.text();
    EXPECT_EQ(by_label["urgent call"]["state"], "done") << log.text();
    EXPECT_EQ(by_label["videocall for ana"]["state"], "done") << log.text();
    EXPECT_EQ(by_label["medication round"]["state"], "missed") << log.text();

    // A second run cannot go back in time.
    const auto back = post("/api/service/clock", {{"until", iso_text(at(15, 0))}});
    ASSERT_TRUE(back);
    EXPECT_EQ(back->status, 400) << back->body;
    EXPECT_NE(back->body.find("service.clock-past"), std::string::npos) << back->body;
}

}  // namespace
}  // namespace optio::service::testing
