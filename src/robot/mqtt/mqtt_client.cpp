#include "robot/mqtt/mqtt_client.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include <mosquitto.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

namespace optio::robot::mqtt {
namespace {

void init_library() {
    static const int initialised = [] { return mosquitto_lib_init(); }();
    (void)initialised;
}

const char* or_null(const std::string& text) {
    return text.empty() ? nullptr : text.c_str();
}

}  // namespace

std::string mosquitto_error_text(int rc) {
    if (rc == MOSQ_ERR_ERRNO) return std::strerror(errno);
    return mosquitto_strerror(rc);
}

MqttClient::MqttClient(MqttSettings settings, std::string client_id, std::vector<std::string> subscriptions,
                       std::optional<LastWill> will)
    : settings_(std::move(settings)),
      client_id_(std::move(client_id)),
      subscriptions_(std::move(subscriptions)) {
    init_library();
    mosq_ = mosquitto_new(client_id_.c_str(), true, this);
    if (!mosq_)
        throw std::runtime_error("cannot create an MQTT client: " + mosquitto_error_text(MOSQ_ERR_ERRNO));
    mosquitto_threaded_set(mosq_, true);
    wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    // Commands and results are tiny: without this, Nagle and delayed ACKs add ~40 ms per hop.
    mosquitto_int_option(mosq_, MOSQ_OPT_TCP_NODELAY, 1);
    mosquitto_connect_callback_set(mosq_, &MqttClient::on_connect_cb);
    mosquitto_disconnect_callback_set(mosq_, &MqttClient::on_disconnect_cb);
    mosquitto_subscribe_callback_set(mosq_, &MqttClient::on_subscribe_cb);
    mosquitto_message_callback_set(mosq_, &MqttClient::on_message_cb);
    mosquitto_publish_callback_set(mosq_, &MqttClient::on_publish_cb);
    if (!settings_.username.empty())
        mosquitto_username_pw_set(mosq_, settings_.username.c_str(), or_null(settings_.password));
    if (will) {
        mosquitto_will_set(mosq_, will->topic.c_str(), static_cast<int>(will->payload.size()),
                           will->payload.data(), 1, true);
    }
    if (settings_.tls.enabled) {
        const TlsSettings& tls = settings_.tls;
        int rc = MOSQ_ERR_SUCCESS;
        if (tls.cafile.empty() && tls.capath.empty()) {
            rc = mosquitto_int_option(mosq_, MOSQ_OPT_TLS_USE_OS_CERTS, 1);
        } else {
            rc = mosquitto_tls_set(mosq_, or_null(tls.cafile), or_null(tls.capath), or_null(tls.certfile),
                                   or_null(tls.keyfile), nullptr);
        }
        if (rc == MOSQ_ERR_SUCCESS && tls.insecure) rc = mosquitto_tls_insecure_set(mosq_, true);
        if (rc != MOSQ_ERR_SUCCESS) {
            mosquitto_destroy(mosq_);
            mosq_ = nullptr;
            throw std::runtime_error("bad TLS settings for MQTT broker " + settings_.broker() + ": " +
                                     mosquitto_error_text(rc));
        }
    }
}

MqttClient::~MqttClient() {
    stop();
    if (mosq_) mosquitto_destroy(mosq_);
    if (wake_fd_ >= 0) ::close(wake_fd_);
}

void MqttClient::wake() {
    const std::uint64_t one = 1;
    if (wake_fd_ >= 0 && ::write(wake_fd_, &one, sizeof one) < 0) {
        // Already signalled (counter saturated) or closing: the loop wakes anyway.
    }
}

int MqttClient::step(int timeout_ms) {
    const int sock = mosquitto_socket(mosq_);
    if (sock < 0) return MOSQ_ERR_NO_CONN;
    pollfd fds[2] = {{sock, static_cast<short>(POLLIN | (mosquitto_want_write(mosq_) ? POLLOUT : 0)), 0},
                     {wake_fd_, POLLIN, 0}};
    if (::poll(fds, 2, timeout_ms) < 0 && errno != EINTR) return MOSQ_ERR_ERRNO;
    if (fds[1].revents & POLLIN) {
        std::uint64_t count = 0;
        if (::read(wake_fd_, &count, sizeof count) < 0) count = 0;
    }
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
        const int rc = mosquitto_loop_read(mosq_, 1);
        if (rc != MOSQ_ERR_SUCCESS) return rc;
    }
    if (mosquitto_socket(mosq_) >= 0 && mosquitto_want_write(mosq_)) {
        const int rc = mosquitto_loop_write(mosq_, 1);
        if (rc != MOSQ_ERR_SUCCESS) return rc;
    }
    if (mosquitto_socket(mosq_) < 0) return MOSQ_ERR_NO_CONN;
    return mosquitto_loop_misc(mosq_);
}

void MqttClient::on_connect_cb(mosquitto*, void* self, int rc) {
    static_cast<MqttClient*>(self)->handle_connect(rc);
}

void MqttClient::on_disconnect_cb(mosquitto*, void* self, int) {
    static_cast<MqttClient*>(self)->ready_ = false;
}

void MqttClient::on_subscribe_cb(mosquitto*, void* self, int mid, int, const int*) {
    static_cast<MqttClient*>(self)->handle_subscribed(mid);
}

void MqttClient::on_publish_cb(mosquitto*, void* self, int mid) {
    auto* client = static_cast<MqttClient*>(self);
    {
        std::lock_guard lock(client->mutex_);
        client->unacknowledged_.erase(mid);
    }
    client->wake_.notify_all();
}

void MqttClient::on_message_cb(mosquitto*, void* self, const mosquitto_message* message) {
    auto* client = static_cast<MqttClient*>(self);
    if (!client->message_handler_) return;
    client->message_handler_(message->topic, std::string_view(static_cast<const char*>(message->payload),
                                                              static_cast<std::size_t>(message->payloadlen)));
}

void MqttClient::handle_connect(int rc) {
    bool none = false;
    {
        std::lock_guard lock(mutex_);
        connack_seen_ = true;
        connack_rc_ = rc;
        if (rc != 0) return;
        pending_subscriptions_.clear();
        for (const std::string& topic : subscriptions_) {
            int mid = 0;
            if (mosquitto_subscribe(mosq_, &mid, topic.c_str(), 1) == MOSQ_ERR_SUCCESS)
                pending_subscriptions_.insert(mid);
        }
        none = pending_subscriptions_.empty();
    }
    if (none) handle_subscribed(-1);
}

void MqttClient::handle_subscribed(int mid) {
    bool first = false;
    {
        std::lock_guard lock(mutex_);
        pending_subscriptions_.erase(mid);
        if (!pending_subscriptions_.empty() || ready_) return;
        ready_ = true;
        first = first_ready_;
        first_ready_ = false;
    }
    if (ready_handler_) ready_handler_(first);
    wake_.notify_all();
}

void MqttClient::start() {
    const std::string where = "MQTT broker " + settings_.broker();
    int rc = mosquitto_connect(mosq_, settings_.host.c_str(), settings_.port, settings_.keepalive_s);
    if (rc != MOSQ_ERR_SUCCESS)
        throw std::runtime_error("cannot reach " + where + ": " + mosquitto_error_text(rc));
    const auto deadline = std::chrono::steady_clock::now() + settings_.connect_timeout;
    while (!ready_) {
        if (std::chrono::steady_clock::now() > deadline)
            throw std::runtime_error(where + " accepted the connection but did not answer within " +
                                     std::to_string(settings_.connect_timeout.count()) + " ms");
        rc = step(50);
        {
            std::lock_guard lock(mutex_);
            if (connack_seen_ && connack_rc_ != 0)
                throw std::runtime_error(where +
                                         " refused the connection: " + mosquitto_connack_string(connack_rc_));
        }
        if (rc != MOSQ_ERR_SUCCESS)
            throw std::runtime_error("connection to " + where + " failed: " + mosquitto_error_text(rc));
    }
    thread_ = std::thread([this] { run(); });
}

void MqttClient::run() {
    Millis backoff = settings_.reconnect_min;
    bool socket_up = true;
    while (true) {
        bool stopping = false;
        {
            std::lock_guard lock(mutex_);
            stopping = stopping_;
        }
        if (stopping) {
            // Let the broker acknowledge what is in flight, then say goodbye from this
            // thread, which owns the socket. Closing with an acknowledgement still
            // unread would reset the connection, and the broker would publish the
            // last will although we left cleanly.
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
            auto in_flight = [this] {
                std::lock_guard lock(mutex_);
                return !unacknowledged_.empty();
            };
            while (socket_up && in_flight() && std::chrono::steady_clock::now() < deadline)
                socket_up = step(20) == MOSQ_ERR_SUCCESS;
            if (socket_up && mosquitto_disconnect(mosq_) == MOSQ_ERR_SUCCESS) {
                // Write the DISCONNECT now: mosquitto_loop() may see the disconnected
                // state first and close the socket without sending it.
                mosquitto_loop_write(mosq_, 1);
            }
            while (socket_up && std::chrono::steady_clock::now() < deadline + std::chrono::seconds(1))
                socket_up = step(50) == MOSQ_ERR_SUCCESS;
            return;
        }
        if (!socket_up) {
            {
                std::unique_lock lock(mutex_);
                wake_.wait_for(lock, backoff, [this] { return stopping_; });
                if (stopping_) return;
            }
            if (mosquitto_reconnect(mosq_) != MOSQ_ERR_SUCCESS) {
                backoff = std::min(backoff * 2, settings_.reconnect_max);
                continue;
            }
            socket_up = true;
            ++reconnections_;
        }
        if (step(50) != MOSQ_ERR_SUCCESS) {
            socket_up = false;
            ready_ = false;
            continue;
        }
        if (ready_) backoff = settings_.reconnect_min;
    }
}

void MqttClient::publish(const std::string& topic, std::string_view payload, bool retain) {
    publish_mid(topic, payload, retain);
}

int MqttClient::publish_mid(const std::string& topic, std::string_view payload, bool retain) {
    int mid = 0;
    // Under our lock, so the acknowledgement cannot be handled before `mid` is recorded.
    std::lock_guard lock(mutex_);
    const int rc = mosquitto_publish(mosq_, &mid, topic.c_str(), static_cast<int>(payload.size()),
                                     payload.data(), 1, retain);
    // NO_CONN: the QoS 1 message stays queued and is sent after reconnecting.
    if (rc != MOSQ_ERR_SUCCESS && rc != MOSQ_ERR_NO_CONN && rc != MOSQ_ERR_CONN_LOST)
        throw std::runtime_error("cannot publish on " + topic + ": " + mosquitto_error_text(rc));
    unacknowledged_.insert(mid);
    wake();
    return mid;
}

bool MqttClient::publish_confirmed(const std::string& topic, std::string_view payload, bool retain,
                                   Millis timeout) {
    const int mid = publish_mid(topic, payload, retain);
    std::unique_lock lock(mutex_);
    return wake_.wait_for(lock, timeout, [&] { return unacknowledged_.count(mid) == 0; });
}

void MqttClient::stop() {
    {
        std::lock_guard lock(mutex_);
        if (stopping_) return;
        stopping_ = true;
    }
    wake_.notify_all();
    wake();
    if (thread_.joinable()) {
        thread_.join();  // the network thread disconnects
    } else if (mosq_) {
        mosquitto_disconnect(mosq_);  // never started, or start() failed
    }
    ready_ = false;
}

}  // namespace optio::robot::mqtt
