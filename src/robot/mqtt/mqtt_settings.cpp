#include "robot/mqtt/mqtt_settings.h"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <yaml-cpp/yaml.h>

#include "core/broker_url.h"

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

class SectionReader {
public:
    SectionReader(std::string file, DiagnosticList& diagnostics)
        : file_(std::move(file)), diagnostics_(diagnostics) {}

    std::optional<std::string> text(const YAML::Node& map, const char* key) {
        const YAML::Node node = map[key];
        if (!node || node.IsNull()) return std::nullopt;
        if (!node.IsScalar()) {
            diagnostics_.add(yaml_error("robot.mqtt.wrong-type", file_, node.Mark(),
                                        std::string("link.") + key + " must be a single value"));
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
        diagnostics_.add(yaml_error("robot.mqtt.wrong-type", file_, node.Mark(),
                                    std::string("link.") + key + " must be a number between " +
                                        std::to_string(min) + " and " + std::to_string(max)));
        return std::nullopt;
    }
    std::optional<bool> flag(const YAML::Node& map, const char* key) {
        const YAML::Node node = map[key];
        if (!node || node.IsNull()) return std::nullopt;
        try {
            return node.as<bool>();
        } catch (const YAML::Exception&) {
            diagnostics_.add(yaml_error("robot.mqtt.wrong-type", file_, node.Mark(),
                                        std::string("link.") + key + " must be true or false"));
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
                Diagnostic diagnostic = yaml_error("robot.mqtt.unknown-key", file_, entry.first.Mark(),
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
    return Topics{base + "cmd",    base + "result", base + "vars",
                  base + "status", base + "alert",  base + "clock"};
}

Result<MqttSettings> apply_mqtt_url(MqttSettings base, std::string_view url) {
    std::string error;
    const auto parts = split_broker_url(url, error);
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
        return yaml_error("robot.mqtt.bad-yaml", file, error.mark, "malformed YAML: " + error.msg);
    }
    if (!root.IsMap())
        return yaml_error("robot.mqtt.bad-yaml", file, root.Mark(), "robot.yaml must be a mapping");
    if (const YAML::Node name = root["name"]; name && name.IsScalar()) settings.robot = name.Scalar();

    SectionReader read(file, diagnostics);
    const YAML::Node link = root["link"];
    if (link && link.IsMap()) {
        // The link section is shared with the executor (timeouts); the MQTT keys
        // are the flat `mqtt_*` ones, so the profile reader sees plain options.
        static const std::initializer_list<const char*> KNOWN = {"mqtt_url",
                                                                 "mqtt_robot",
                                                                 "mqtt_username",
                                                                 "mqtt_password",
                                                                 "mqtt_password_env",
                                                                 "mqtt_keepalive_s",
                                                                 "mqtt_reconnect_min_ms",
                                                                 "mqtt_reconnect_max_ms",
                                                                 "mqtt_connect_timeout_ms",
                                                                 "mqtt_tls_cafile",
                                                                 "mqtt_tls_capath",
                                                                 "mqtt_tls_certfile",
                                                                 "mqtt_tls_keyfile",
                                                                 "mqtt_tls_insecure"};
        YAML::Node mqtt_keys(YAML::NodeType::Map);
        for (const auto& entry : link) {
            const std::string key = entry.first.Scalar();
            if (key.rfind("mqtt_", 0) == 0) mqtt_keys.force_insert(entry.first, entry.second);
        }
        read.unknown_keys(mqtt_keys, KNOWN, "link");
        if (auto section_url = read.text(link, "mqtt_url")) {
            auto parsed = apply_mqtt_url(settings, *section_url);
            if (!parsed) {
                for (Diagnostic diagnostic : parsed.diagnostics()) {
                    const YAML::Mark mark = link["mqtt_url"].Mark();
                    diagnostic.span = span_at(file, mark.line, mark.column);
                    diagnostics.add(std::move(diagnostic));
                }
            } else {
                settings = std::move(parsed.value());
            }
        }
        if (auto robot = read.text(link, "mqtt_robot")) settings.robot = *robot;
        if (auto user = read.text(link, "mqtt_username")) settings.username = *user;
        if (auto password = read.text(link, "mqtt_password")) settings.password = *password;
        if (auto variable = read.text(link, "mqtt_password_env")) {
            if (const char* value = std::getenv(variable->c_str())) {
                settings.password = value;
            } else {
                diagnostics.add(yaml_error(
                    "robot.mqtt.missing-env", file, link["mqtt_password_env"].Mark(),
                    "environment variable '" + *variable + "' named by link.mqtt_password_env is not set"));
            }
        }
        if (auto keepalive = read.number<int>(link, "mqtt_keepalive_s", 5, 3600))
            settings.keepalive_s = *keepalive;
        if (auto ms = read.number<int>(link, "mqtt_reconnect_min_ms", 10, 600000))
            settings.reconnect_min = Millis(*ms);
        if (auto ms = read.number<int>(link, "mqtt_reconnect_max_ms", 10, 600000))
            settings.reconnect_max = Millis(*ms);
        if (auto ms = read.number<int>(link, "mqtt_connect_timeout_ms", 100, 600000))
            settings.connect_timeout = Millis(*ms);
        TlsSettings& tls = settings.tls;
        tls.cafile = resolve(dir, read.text(link, "mqtt_tls_cafile").value_or(""));
        tls.capath = resolve(dir, read.text(link, "mqtt_tls_capath").value_or(""));
        tls.certfile = resolve(dir, read.text(link, "mqtt_tls_certfile").value_or(""));
        tls.keyfile = resolve(dir, read.text(link, "mqtt_tls_keyfile").value_or(""));
        tls.insecure = read.flag(link, "mqtt_tls_insecure").value_or(false);
        if (!tls.cafile.empty() || !tls.capath.empty() || !tls.certfile.empty()) tls.enabled = true;
        if (tls.certfile.empty() != tls.keyfile.empty())
            diagnostics.add(yaml_error("robot.mqtt.bad-tls", file, link.Mark(),
                                       "link needs both mqtt_tls_certfile and mqtt_tls_keyfile, or neither"));
        if (settings.reconnect_max < settings.reconnect_min)
            diagnostics.add(yaml_error("robot.mqtt.bad-backoff", file, link.Mark(),
                                       "link.mqtt_reconnect_max_ms is smaller than mqtt_reconnect_min_ms"));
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
