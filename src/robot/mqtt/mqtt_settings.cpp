#include "robot/mqtt/mqtt_settings.h"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <yaml-cpp/yaml.h>

namespace optio::robot::mqtt {
namespace {

namespace fs = std::filesystem;

Diagnostic url_error(std::string_view url, std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = "robot.mqtt.bad-url";
    diagnostic.span.file = "<url>";
    diagnostic.message = "bad MQTT URL '" + std::string(url) + "': " + std::move(message);
    diagnostic.notes.push_back("expected mqtt://[user[:password]@]host[:port][/robot] or mqtts://...");
    return diagnostic;
}

// Parts the URL states explicitly, so they can be laid over a profile.
struct UrlParts {
    bool tls = false;
    std::string host;
    std::optional<int> port;
    std::string robot;
    std::optional<std::string> username, password;
};

std::optional<UrlParts> split_url(std::string_view url, std::string& error) {
    UrlParts parts;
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

Diagnostic yaml_error(const std::string& file, const YAML::Mark& mark, std::string code,
                      std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.span.file = file;
    if (mark.line >= 0) {
        diagnostic.span.line = static_cast<std::uint32_t>(mark.line + 1);
        diagnostic.span.column = static_cast<std::uint32_t>(mark.column + 1);
    }
    diagnostic.message = std::move(message);
    return diagnostic;
}

class SectionReader {
public:
    SectionReader(std::string file, DiagnosticList& diagnostics)
        : file_(std::move(file)), diagnostics_(diagnostics) {}

    std::optional<std::string> text(const YAML::Node& map, const char* key) {
        const YAML::Node node = map[key];
        if (!node || node.IsNull()) return std::nullopt;
        if (!node.IsScalar()) {
            diagnostics_.add(yaml_error(file_, node.Mark(), "robot.mqtt.wrong-type",
                                        std::string("link.mqtt.") + key + " must be a single value"));
            return std::nullopt;
        }
        return node.Scalar();
    }
    template <class T>
    std::optional<T> number(const YAML::Node& map, const char* key, T min, T max) {
        const YAML::Node node = map[key];
        if (!node || node.IsNull()) return std::nullopt;
        try {
            const T value = node.as<T>();
            if (value >= min && value <= max) return value;
        } catch (const YAML::Exception&) {
        }
        diagnostics_.add(yaml_error(file_, node.Mark(), "robot.mqtt.wrong-type",
                                    std::string("link.mqtt.") + key + " must be a number between " +
                                        std::to_string(min) + " and " + std::to_string(max)));
        return std::nullopt;
    }
    std::optional<bool> flag(const YAML::Node& map, const char* key) {
        const YAML::Node node = map[key];
        if (!node || node.IsNull()) return std::nullopt;
        try {
            return node.as<bool>();
        } catch (const YAML::Exception&) {
            diagnostics_.add(yaml_error(file_, node.Mark(), "robot.mqtt.wrong-type",
                                        std::string("link.mqtt.") + key + " must be true or false"));
            return std::nullopt;
        }
    }
    void unknown_keys(const YAML::Node& map, std::initializer_list<const char*> known,
                      const std::string& where) {
        for (const auto& entry : map) {
            const std::string key = entry.first.Scalar();
            bool found = false;
            for (const char* k : known) found = found || key == k;
            if (!found) {
                Diagnostic diagnostic = yaml_error(file_, entry.first.Mark(), "robot.mqtt.unknown-key",
                                                   "unknown key '" + key + "' in " + where);
                std::string expected;
                for (const char* k : known) expected += (expected.empty() ? "" : ", ") + std::string(k);
                diagnostic.notes.push_back("expected one of: " + expected);
                diagnostics_.add(std::move(diagnostic));
            }
        }
    }

private:
    std::string file_;
    DiagnosticList& diagnostics_;
};

std::string resolve(const fs::path& dir, const std::string& file) {
    if (file.empty()) return file;
    const fs::path path(file);
    return path.is_absolute() ? file : (dir / path).string();
}

}  // namespace

std::string MqttSettings::broker() const {
    return host + ":" + std::to_string(port);
}

std::string MqttSettings::describe() const {
    return std::string(tls.enabled ? "mqtts://" : "mqtt://") + broker() + " robot " + robot;
}

Topics topics_for(const std::string& robot) {
    const std::string base = "optio/" + robot + "/";
    return Topics{base + "cmd", base + "result", base + "vars", base + "status"};
}

Result<MqttSettings> apply_mqtt_url(MqttSettings base, std::string_view url) {
    std::string error;
    const auto parts = split_url(url, error);
    if (!parts) return url_error(url, error);
    base.host = parts->host;
    if (parts->tls) base.tls.enabled = true;
    base.port = parts->port.value_or(base.tls.enabled ? 8883 : 1883);
    if (!parts->robot.empty()) base.robot = parts->robot;
    if (parts->username) base.username = *parts->username;
    if (parts->password) base.password = *parts->password;
    return base;
}

Result<MqttSettings> parse_mqtt_url(std::string_view url) {
    return apply_mqtt_url(MqttSettings{}, url);
}

Result<MqttSettings> load_mqtt_settings(const std::string& profile_dir, std::string_view url) {
    const fs::path dir(profile_dir);
    const std::string file = (dir / "robot.yaml").string();
    MqttSettings settings;
    DiagnosticList diagnostics;
    YAML::Node root;
    try {
        root = YAML::LoadFile(file);
    } catch (const YAML::BadFile&) {
        Diagnostic diagnostic;
        diagnostic.code = "robot.mqtt.no-profile";
        diagnostic.span.file = file;
        diagnostic.message = "cannot read robot profile '" + file + "'";
        return diagnostic;
    } catch (const YAML::Exception& error) {
        return yaml_error(file, error.mark, "robot.mqtt.bad-yaml", "malformed YAML: " + error.msg);
    }
    if (!root.IsMap())
        return yaml_error(file, root.Mark(), "robot.mqtt.bad-yaml", "robot.yaml must be a mapping");
    if (const YAML::Node name = root["name"]; name && name.IsScalar()) settings.robot = name.Scalar();

    SectionReader read(file, diagnostics);
    const YAML::Node mqtt = root["link"] && root["link"].IsMap() ? root["link"]["mqtt"] : YAML::Node();
    std::string section_url;
    if (mqtt && mqtt.IsMap()) {
        read.unknown_keys(mqtt,
                          {"url", "robot", "username", "password", "password_env", "keepalive_s",
                           "reconnect_min_ms", "reconnect_max_ms", "connect_timeout_ms", "tls"},
                          "link.mqtt");
        section_url = read.text(mqtt, "url").value_or("");
        if (!section_url.empty()) {
            auto parsed = apply_mqtt_url(settings, section_url);
            if (!parsed) {
                for (Diagnostic diagnostic : parsed.diagnostics()) {
                    diagnostic.span = yaml_error(file, mqtt["url"].Mark(), "", "").span;
                    diagnostics.add(std::move(diagnostic));
                }
            } else {
                settings = std::move(parsed.value());
            }
        }
        if (auto robot = read.text(mqtt, "robot")) settings.robot = *robot;
        if (auto user = read.text(mqtt, "username")) settings.username = *user;
        if (auto password = read.text(mqtt, "password")) settings.password = *password;
        if (auto variable = read.text(mqtt, "password_env")) {
            if (const char* value = std::getenv(variable->c_str())) {
                settings.password = value;
            } else {
                diagnostics.add(yaml_error(
                    file, mqtt["password_env"].Mark(), "robot.mqtt.missing-env",
                    "environment variable '" + *variable + "' named by link.mqtt.password_env is not set"));
            }
        }
        if (auto keepalive = read.number<int>(mqtt, "keepalive_s", 5, 3600))
            settings.keepalive_s = *keepalive;
        if (auto ms = read.number<int>(mqtt, "reconnect_min_ms", 10, 600000))
            settings.reconnect_min = Millis(*ms);
        if (auto ms = read.number<int>(mqtt, "reconnect_max_ms", 10, 600000))
            settings.reconnect_max = Millis(*ms);
        if (auto ms = read.number<int>(mqtt, "connect_timeout_ms", 100, 600000))
            settings.connect_timeout = Millis(*ms);
        if (const YAML::Node tls = mqtt["tls"]; tls && tls.IsMap()) {
            read.unknown_keys(tls, {"enabled", "cafile", "capath", "certfile", "keyfile", "insecure"},
                              "link.mqtt.tls");
            settings.tls.enabled = read.flag(tls, "enabled").value_or(true);
            settings.tls.cafile = resolve(dir, read.text(tls, "cafile").value_or(""));
            settings.tls.capath = resolve(dir, read.text(tls, "capath").value_or(""));
            settings.tls.certfile = resolve(dir, read.text(tls, "certfile").value_or(""));
            settings.tls.keyfile = resolve(dir, read.text(tls, "keyfile").value_or(""));
            settings.tls.insecure = read.flag(tls, "insecure").value_or(false);
            if (settings.tls.certfile.empty() != settings.tls.keyfile.empty())
                diagnostics.add(yaml_error(file, tls.Mark(), "robot.mqtt.bad-tls",
                                           "link.mqtt.tls needs both certfile and keyfile, or neither"));
        }
        if (settings.reconnect_max < settings.reconnect_min)
            diagnostics.add(yaml_error(file, mqtt.Mark(), "robot.mqtt.bad-backoff",
                                       "link.mqtt.reconnect_max_ms is smaller than reconnect_min_ms"));
    }
    if (diagnostics.has_errors()) return diagnostics;
    if (!url.empty()) {
        auto parsed = apply_mqtt_url(settings, url);
        if (!parsed) return parsed.diagnostics();
        settings = std::move(parsed.value());
    }
    return settings;
}

}  // namespace optio::robot::mqtt
