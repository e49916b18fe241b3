#include "robot/mqtt/fleet.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <random>

#include "robot/mqtt/mqtt_client.h"

namespace optio::robot::mqtt {

std::vector<FleetEntry> list_robots(const MqttSettings& settings, Millis quiet, Millis max_wait) {
    std::mutex mutex;
    std::condition_variable arrived;
    std::map<std::string, FleetEntry> by_topic;
    auto last = std::chrono::steady_clock::now();
    std::random_device device;
    MqttClient client(settings, "optio-fleet-" + std::to_string(device() % 1000000U), {STATUS_WILDCARD},
                      std::nullopt);
    client.on_message([&](const std::string& topic, std::string_view payload) {
        FleetEntry entry;
        entry.topic = topic;
        auto decoded = wire::decode(payload, topic);
        if (decoded && std::holds_alternative<wire::StatusMessage>(decoded.value())) {
            entry.status = std::get<wire::StatusMessage>(decoded.value());
        } else {
            entry.status.robot = topic.substr(6, topic.size() - 6 - 7);  // optio/<robot>/status
            entry.status.state = RobotState::offline;
            entry.malformed = decoded ? "not a status message" : wire::describe_error(decoded.diagnostics());
        }
        std::lock_guard lock(mutex);
        by_topic[topic] = std::move(entry);
        last = std::chrono::steady_clock::now();
        arrived.notify_all();
    });
    client.start();
    const auto deadline = std::chrono::steady_clock::now() + max_wait;
    {
        std::unique_lock lock(mutex);
        last = std::chrono::steady_clock::now();
        while (std::chrono::steady_clock::now() < deadline && std::chrono::steady_clock::now() - last < quiet)
            arrived.wait_until(lock, std::min(deadline, last + quiet));
    }
    client.stop();
    std::vector<FleetEntry> out;
    for (auto& [topic, entry] : by_topic) out.push_back(std::move(entry));
    std::sort(out.begin(), out.end(),
              [](const FleetEntry& a, const FleetEntry& b) { return a.status.robot < b.status.robot; });
    return out;
}

}  // namespace optio::robot::mqtt
