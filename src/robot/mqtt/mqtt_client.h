// MqttClient: one libmosquitto connection with our own poll()-based network
// thread, so
// reconnection uses millisecond backoff (reconnect_min doubling up to
// reconnect_max) and every (re)connection re-subscribes before the owner is
// told it is ready. QoS 1 publications made while disconnected stay in
// libmosquitto's queue and go out after reconnecting. Internal to the MQTT
// link and the robot endpoint.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "robot/mqtt/mqtt_settings.h"

struct mosquitto;
struct mosquitto_message;

namespace optio::robot::mqtt {

struct LastWill {
    std::string topic;
    std::string payload;
};

class MqttClient {
public:
    using MessageHandler = std::function<void(const std::string& topic, std::string_view payload)>;
    // `first` is true for the initial connection, false after a reconnection.
    using ReadyHandler = std::function<void(bool first)>;

    MqttClient(MqttSettings settings, std::string client_id, std::vector<std::string> subscriptions,
               std::optional<LastWill> will);
    ~MqttClient();
    MqttClient(const MqttClient&) = delete;
    MqttClient& operator=(const MqttClient&) = delete;

    // Both called on the network thread (or on the caller's during start()).
    void on_message(MessageHandler handler) { message_handler_ = std::move(handler); }
    void on_ready(ReadyHandler handler) { ready_handler_ = std::move(handler); }

    // Connects, waits for the broker's acknowledgement and the subscriptions,
    // then starts the network thread. Throws std::runtime_error naming the
    // broker and the cause when it is unreachable or refuses us.
    void start();
    // QoS 1. Thread-safe; queued by libmosquitto while disconnected.
    void publish(const std::string& topic, std::string_view payload, bool retain);
    // Publishes and waits (up to `timeout`) for the broker's acknowledgement;
    // for last words before stop(). Returns false if none came.
    bool publish_confirmed(const std::string& topic, std::string_view payload, bool retain, Millis timeout);
    // Disconnects cleanly (the broker does not publish the will) and joins.
    void stop();

    [[nodiscard]] bool ready() const { return ready_; }
    [[nodiscard]] int reconnections() const { return reconnections_; }
    [[nodiscard]] const MqttSettings& settings() const { return settings_; }

private:
    static void on_connect_cb(mosquitto*, void* self, int rc);
    static void on_disconnect_cb(mosquitto*, void* self, int rc);
    static void on_subscribe_cb(mosquitto*, void* self, int mid, int count, const int* granted);
    static void on_publish_cb(mosquitto*, void* self, int mid);
    static void on_message_cb(mosquitto*, void* self, const mosquitto_message* message);
    int publish_mid(const std::string& topic, std::string_view payload, bool retain);
    void handle_connect(int rc);
    void handle_subscribed(int mid);
    void run();
    // One turn of the network loop: poll() on the socket and our wake-up descriptor
    // (select(), which mosquitto_loop() uses, fails above descriptor 1024, so a
    // process could not hold a few hundred links).
    int step(int timeout_ms);
    void wake();

    MqttSettings settings_;
    std::string client_id_;
    std::vector<std::string> subscriptions_;
    mosquitto* mosq_ = nullptr;
    int wake_fd_ = -1;  // eventfd: publications and stop() interrupt poll()
    MessageHandler message_handler_;
    ReadyHandler ready_handler_;

    std::mutex mutex_;
    std::condition_variable wake_;
    std::set<int> pending_subscriptions_;
    std::set<int> unacknowledged_;  // QoS 1 publications the broker has not acknowledged yet
    bool stopping_ = false;
    bool connack_seen_ = false;
    int connack_rc_ = 0;
    bool first_ready_ = true;
    std::atomic<bool> ready_{false};
    std::atomic<int> reconnections_{0};
    std::thread thread_;
};

[[nodiscard]] std::string mosquitto_error_text(int rc);

}  // namespace optio::robot::mqtt
