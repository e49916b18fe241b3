// Where an MQTT robot link connects and how: broker address, robot name (the
// topic segment), credentials, TLS, keep-alive and reconnection backoff. Read
// from a URL (mqtt://user:pass@host:1883/clarc1, mqtts:// for TLS) and/or the
// flat `mqtt_*` keys of a robot profile's `link:` section (docs/robot-profile.md);
// the URL wins for the parts it states.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "core/result.h"

namespace optio::robot::mqtt {

using Millis = std::chrono::milliseconds;

struct TlsSettings {
    bool enabled = false;
    std::string cafile;  // CA bundle; with capath also empty, the system's certificates are used
    std::string capath;
    std::string certfile;  // client certificate and key, both or neither
    std::string keyfile;
    bool insecure = false;  // skip host-name verification (test brokers only)
};

struct MqttSettings {
    std::string host = "127.0.0.1";
    int port = 1883;
    std::string robot;  // topic segment: optio/<robot>/...
    std::string username;
    std::string password;
    TlsSettings tls;
    int keepalive_s = 10;
    Millis reconnect_min{100};
    Millis reconnect_max{5000};
    Millis connect_timeout{5000};

    // "mqtt://127.0.0.1:1883 robot clarc1" (no credentials).
    [[nodiscard]] std::string describe() const;
    [[nodiscard]] std::string broker() const;  // "host:port"
};

// The four topics of one robot.
struct Topics {
    std::string cmd, result, vars, status;
    std::string alert;  // the controller's alerts for staff (not subscribed by the link)
    std::string clock;  // robot -> controller: clock replies, in virtual time only
};
[[nodiscard]] Topics topics_for(const std::string& robot);
inline constexpr const char* STATUS_WILDCARD = "optio/+/status";

// mqtt[s]://[user[:password]@]host[:port][/robot]; "tcp://" and "ssl://" are
// accepted as synonyms. Diagnostic code robot.mqtt.bad-url.
[[nodiscard]] Result<MqttSettings> parse_mqtt_url(std::string_view url);

// Applies the URL's explicit parts over `base`.
[[nodiscard]] Result<MqttSettings> apply_mqtt_url(MqttSettings base, std::string_view url);

// Reads `profile_dir/robot.yaml` (its `name` and the `mqtt_*` keys of `link:`;
// missing keys give defaults), then applies `url` if not empty. Relative
// TLS file names are resolved against the profile folder. Diagnostics name
// robot.yaml:line:col (codes robot.mqtt.*).
[[nodiscard]] Result<MqttSettings> load_mqtt_settings(const std::string& profile_dir, std::string_view url);

}  // namespace optio::robot::mqtt
