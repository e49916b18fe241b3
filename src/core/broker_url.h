// The syntax of a broker URL, mqtt[s]://[user[:password]@]host[:port][/robot]
// ("tcp://" and "ssl://" are synonyms), shared by the MQTT link (which
// connects with it) and the robot profile reader (which checks a profile's
// link.mqtt_url, so `optio check` reports a bad one at its file:line:col).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace optio {

// The parts a URL states explicitly, so they can be laid over other settings.
struct BrokerUrl {
    bool tls = false;
    std::string host;
    std::optional<int> port;  // 1..65535 when given
    std::string robot;        // "" when the URL has no path
    std::optional<std::string> username, password;
};

// nullopt with `error` saying what is wrong: "missing scheme", "unknown scheme 'http'",
// "port '99999' is not a number between 1 and 65535", "missing host", ...
[[nodiscard]] std::optional<BrokerUrl> split_broker_url(std::string_view url, std::string& error);

}  // namespace optio
