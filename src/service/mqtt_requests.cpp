#include "service/mqtt_requests.h"

#include <nlohmann/json.hpp>

#include "core/json_text.h"
#include "robot/mqtt/mqtt_client.h"
#include "service/http_routes.h"
#include "service/mission_json.h"

namespace optio::service {

namespace {

using json = nlohmann::json;

constexpr const char* REQUEST_TOPIC = "optio/service/request";
constexpr const char* CONTROL_TOPIC = "optio/service/control";
constexpr const char* ANSWER_TOPIC = "optio/service/answer";
constexpr const char* EVENTS_TOPIC = "optio/service/events";
constexpr const char* STATUS_TOPIC = "optio/service/status";
constexpr std::size_t MAX_PAYLOAD = 64 * 1024;

json error_json(const DiagnosticList& diagnostics) {
    const auto& first = first_error(diagnostics);
    return {{"code", first.code},
            {"message", first.message},
            {"where", first.span.to_string()},
            {"notes", first.notes}};
}

json error_json(const std::string& code, const std::string& message) {
    return {{"code", code}, {"message", message}, {"where", ""}, {"notes", json::array()}};
}

json mission_answer(const Result<MissionRecord>& result) {
    if (!result.ok()) return {{"ok", false}, {"error", error_json(result.diagnostics())}};
    return {{"ok", true}, {"mission", to_json(*result)}};
}

json control(Service& service, const json& body) {
    const auto mission = body.find("mission");
    const auto action = body.find("action");
    if (mission == body.end() || !mission->is_number_integer())
        return {{"ok", false},
                {"error", error_json("service.bad-request", "$.mission: expected a mission id")}};
    if (action == body.end() || !action->is_string())
        return {{"ok", false},
                {"error",
                 error_json("service.bad-request", "$.action: expected cancel, pause, resume or priority")}};
    const auto id = mission->get<std::int64_t>();
    const auto& what = action->get_ref<const std::string&>();
    if (what == "cancel") return mission_answer(service.cancel(id, "an MQTT client"));
    if (what == "pause") return mission_answer(service.pause(id));
    if (what == "resume") return mission_answer(service.resume(id));
    if (what == "priority") {
        const auto priority = body.find("priority");
        if (priority == body.end() || !priority->is_number_integer() ||
            priority->get<std::int64_t>() < -1000 || priority->get<std::int64_t>() > 1000)
            return {{"ok", false},
                    {"error", error_json("service.bad-request",
                                         "$.priority: expected an integer from -1000 to 1000")}};
        return mission_answer(service.reprioritise(id, static_cast<int>(priority->get<std::int64_t>())));
    }
    return {{"ok", false},
            {"error",
             error_json("service.bad-request", "$.action: expected cancel, pause, resume or priority, got '" +
                                                   what.substr(0, 64) + "'")}};
}

}  // namespace

std::string MqttRequests::answer(Service& service, const std::string& topic, std::string_view payload) {
    json out;
    json request_id = nullptr;
    if (payload.size() > MAX_PAYLOAD) {
        out = {{"ok", false}, {"error", error_json("service.too-large", "payload larger than 64 KiB")}};
    } else {
        auto parsed = parse_json_text(payload, "payload", "service.bad-json");
        json body = parsed.ok() ? std::move(parsed).value() : json();
        if (!parsed.ok()) {
            out = {{"ok", false}, {"error", error_json(parsed.diagnostics())}};
        } else if (!body.is_object()) {
            out = {{"ok", false},
                   {"error", error_json("service.bad-request", "payload must be a JSON object")}};
        } else {
            if (const auto it = body.find("request_id"); it != body.end()) {
                request_id = *it;
                body.erase("request_id");
            }
            if (topic == CONTROL_TOPIC) {
                out = control(service, body);
            } else {
                auto request = request_from_json(body);
                out = request.ok() ? mission_answer(service.request(std::move(request).value()))
                                   : json{{"ok", false}, {"error", error_json(request.diagnostics())}};
            }
        }
    }
    out["request_id"] = request_id;
    return dump_json_text(out);
}

MqttRequests::MqttRequests(Service& service, robot::mqtt::MqttSettings settings) : service_(service) {
    client_ = std::make_unique<robot::mqtt::MqttClient>(
        settings, "optio-service", std::vector<std::string>{REQUEST_TOPIC, CONTROL_TOPIC}, std::nullopt);
    client_->on_message([this](const std::string& topic, std::string_view payload) {
        std::string reply;
        try {
            reply = answer(service_, topic, payload);
        } catch (const std::exception& error) {
            reply = dump_json_text(
                json{{"ok", false}, {"error", error_json("service.internal-error", error.what())}});
        }
        client_->publish(ANSWER_TOPIC, reply, false);
    });
    // Once subscribed (after each reconnection too): the retained status says the service
    // takes requests, before any event has happened.
    client_->on_ready(
        [this](bool) { client_->publish(STATUS_TOPIC, dump_json_text(status_json(service_)), true); });
    client_->start();
}

MqttRequests::~MqttRequests() {
    if (client_) client_->stop();
}

void MqttRequests::publish(const ServiceEvent& event) {
    client_->publish(EVENTS_TOPIC, dump_json_text(to_json(event)), false);
    client_->publish(STATUS_TOPIC, dump_json_text(status_json(service_)), true);
}

}  // namespace optio::service
