#include "core/broker_url.h"

#include <charconv>

namespace optio {

std::optional<BrokerUrl> split_broker_url(std::string_view url, std::string& error) {
    BrokerUrl parts;
    const auto scheme_end = url.find("://");
    if (scheme_end == std::string_view::npos) {
        error = "missing scheme";
        return std::nullopt;
    }
    const std::string_view scheme = url.substr(0, scheme_end);
    if (scheme == "mqtts" || scheme == "ssl") {
        parts.tls = true;
    } else if (scheme != "mqtt" && scheme != "tcp") {
        error = "unknown scheme '" + std::string(scheme) + "'";
        return std::nullopt;
    }
    std::string_view rest = url.substr(scheme_end + 3);
    const auto slash = rest.find('/');
    std::string_view authority = rest.substr(0, slash);
    if (slash != std::string_view::npos) {
        parts.robot = std::string(rest.substr(slash + 1));
        if (parts.robot.find_first_of("/+#") != std::string::npos) {
            error = "robot name '" + parts.robot + "' must not contain '/', '+' or '#'";
            return std::nullopt;
        }
    }
    if (const auto at = authority.rfind('@'); at != std::string_view::npos) {
        const std::string_view user = authority.substr(0, at);
        const auto colon = user.find(':');
        parts.username = std::string(user.substr(0, colon));
        if (colon != std::string_view::npos) parts.password = std::string(user.substr(colon + 1));
        authority = authority.substr(at + 1);
    }
    const auto colon = authority.rfind(':');
    parts.host = std::string(authority.substr(0, colon));
    if (colon != std::string_view::npos) {
        const std::string_view port_text = authority.substr(colon + 1);
        int port = 0;
        const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
        if (ec != std::errc() || end != port_text.data() + port_text.size() || port <= 0 || port > 65535) {
            error = "port '" + std::string(port_text) + "' is not a number between 1 and 65535";
            return std::nullopt;
        }
        parts.port = port;
    }
    if (parts.host.empty()) {
        error = "missing host";
        return std::nullopt;
    }
    return parts;
}

}  // namespace optio
