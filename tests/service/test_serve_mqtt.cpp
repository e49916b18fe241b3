// Requests over MQTT: `optio serve --mqtt` takes mission requests and
// controls on optio/service/request and .../control, answers on
// .../answer, and publishes its events and status. A malformed payload gets
// an answer with the error, and the service goes on. Real mosquitto, the
// simulated robot served over MQTT, the service a child process.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../robot/links/broker.h"
#include "home.h"
#include "robot/mqtt/mqtt_client.h"
#include "robot/mqtt/mqtt_settings.h"
#include "served.h"

namespace optio::service::testing {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using robot::testing::Broker;
using robot::testing::Child;
using robot::testing::wait_until;

// A client of the service's topics, keeping what it hears.
class Listener {
public:
    explicit Listener(const std::string& url) {
        client_ = std::make_unique<robot::mqtt::MqttClient>(
            robot::mqtt::parse_mqtt_url(url).value(), "optio-test-listener",
            std::vector<std::string>{"optio/service/answer", "optio/service/events", "optio/service/status"},
            std::nullopt);
        client_->on_message([this](const std::string& topic, std::string_view payload) {
            std::lock_guard lock(mutex_);
            heard_.emplace_back(topic, json::parse(payload, nullptr, false));
        });
        client_->start();
    }
    ~Listener() { client_->stop(); }
    void send(const std::string& topic, const std::string& payload) {
        client_->publish(topic, payload, false);
    }
    std::optional<json> answer_to(const std::string& request_id) {
        std::lock_guard lock(mutex_);
        for (const auto& [topic, body] : heard_)
            if (topic == "optio/service/answer" && body.is_object() && body["request_id"] == request_id)
                return body;
        return std::nullopt;
    }
    bool heard_event(const std::string& kind, std::int64_t mission) {
        std::lock_guard lock(mutex_);
        for (const auto& [topic, body] : heard_)
            if (topic == "optio/service/events" && body.is_object() && body["event"] == kind &&
                body.value("mission", 0) == mission)
                return true;
        return false;
    }
    std::optional<json> last_status() {
        std::lock_guard lock(mutex_);
        for (auto it = heard_.rbegin(); it != heard_.rend(); ++it)
            if (it->first == "optio/service/status") return it->second;
        return std::nullopt;
    }

private:
    std::unique_ptr<robot::mqtt::MqttClient> client_;
    std::mutex mutex_;
    std::vector<std::pair<std::string, json>> heard_;
};

TEST(ServeMqtt, RequestsAndControlsOverMqttWithErrorsAnswered) {
    ASSERT_TRUE(fs::exists(OPTIO)) << "optio is a build dependency of this test";
    Broker broker(false);
    const auto home = make_home("mqtt", "usecases:\n  announcer: {estimate: 1m}\n");
    std::ofstream(home / "scenario.yaml") << "durations:\n  default: 100ms\n  print: 10ms\n  move: 300ms\n";
    Child sim({OPTIO, "robot", "sim", "--mqtt", broker.url("clarc1"), "--robot-profile",
               (home / "robots" / "clarc").string(), "--scenario", (home / "scenario.yaml").string()},
              home / "sim.out");
    Child serve({OPTIO, "serve", home.string(), "--robot", "clarc1=" + broker.url("clarc1"), "--port", "0",
                 "--mqtt", broker.url("")},
                home / "serve.out");
    Listener listener(broker.url(""));
    const auto answered = [&](const std::string& id) {
        std::optional<json> answer;
        EXPECT_TRUE(wait_until([&] { return (answer = listener.answer_to(id)).has_value(); },
                               std::chrono::seconds(20)))
            << serve.output();
        return answer.value_or(json());
    };
    // Until the service has subscribed, a request may be lost: ask until one is answered.
    ASSERT_TRUE(wait_until(
        [&] {
            listener.send("optio/service/request", R"({"request_id": "ping", "usecase": "nothing"})");
            return listener.answer_to("ping").has_value();
        },
        std::chrono::seconds(20)))
        << serve.output();

    listener.send("optio/service/request", "{not json");
    listener.send("optio/service/request",
                  R"({"request_id": "bad-type", "usecase": "announcer", "priority": "x"})");
    listener.send("optio/service/control",
                  R"({"request_id": "bad-control", "mission": 5, "action": "explode"})");
    listener.send("optio/service/request", R"({"request_id": "good", "usecase": "announcer"})");
    EXPECT_EQ(answered("bad-type")["error"]["message"], "$.priority: expected an integer");
    EXPECT_EQ(answered("bad-control")["error"]["code"], "service.bad-request");
    EXPECT_EQ(answered("ping")["error"]["code"], "service.unknown-use-case");
    const auto good = answered("good");
    ASSERT_EQ(good["ok"], true) << good.dump();
    const auto id = good["mission"]["id"].get<std::int64_t>();
    EXPECT_TRUE(wait_until([&] { return listener.heard_event("finished", id); }, std::chrono::seconds(30)))
        << serve.output();
    const auto status = listener.last_status();
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ((*status)["robots"][0]["name"], "clarc1");
    // The malformed payload got its answer too (request_id null), and the service went on.
    listener.send("optio/service/control", R"({"request_id": "cancel-done", "mission": )" +
                                               std::to_string(id) + R"(, "action": "cancel"})");
    EXPECT_EQ(answered("cancel-done")["error"]["code"], "service.mission-final");
    fs::remove_all(home);
}

}  // namespace
}  // namespace optio::service::testing
