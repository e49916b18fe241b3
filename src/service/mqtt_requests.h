// The service over MQTT (docs/service.md, "MQTT"): requests and controls on
// topics, answers, events and status published back.
//
//   optio/service/request   <- a mission request (JSON, as POST /api/service/missions),
//                              with an optional "request_id" echoed in the answer
//   optio/service/control   <- {"mission": ID, "action": "cancel"|"pause"|"resume"|"priority",
//                               "priority": N, "request_id": ...}
//   optio/service/answer    -> {"request_id", "ok": true, "mission": {...}} or
//                              {"request_id", "ok": false, "error": {"code", "message", "where", "notes"}}
//   optio/service/events    -> every service event (JSON, as GET /api/service/events)
//   optio/service/status    -> the status (as GET /api/service/status), retained, after each change
// A payload that is not JSON, or not a request, gets an answer with the error;
// the service goes on.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "robot/mqtt/mqtt_settings.h"
#include "service/service.h"

namespace optio::robot::mqtt {
class MqttClient;
}

namespace optio::service {

class MqttRequests {
public:
    // Connects (throws std::runtime_error naming the broker when unreachable)
    // and subscribes; the service must outlive this.
    MqttRequests(Service& service, robot::mqtt::MqttSettings settings);
    ~MqttRequests();
    MqttRequests(const MqttRequests&) = delete;
    MqttRequests& operator=(const MqttRequests&) = delete;
    // Publishes an event and the status after it (a Service subscriber).
    void publish(const ServiceEvent& event);

    // The answer to one payload (what is published on optio/service/answer).
    [[nodiscard]] static std::string answer(Service& service, const std::string& topic,
                                            std::string_view payload);

private:
    Service& service_;
    std::unique_ptr<robot::mqtt::MqttClient> client_;
};

}  // namespace optio::service
