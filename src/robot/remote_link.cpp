#include "robot/remote_link.h"

#include <filesystem>
#include <iostream>

#include "robot/ice/ice_link.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/mqtt_settings.h"
#include "robot/process/process_link.h"

namespace optio::robot {
namespace {

bool starts_with(std::string_view text, std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix;
}

Diagnostic link_error(std::string code, std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.span.file = "<robot link>";
    diagnostic.message = std::move(message);
    return diagnostic;
}

}  // namespace

bool is_remote_link(std::string_view spec) {
    for (const char* scheme : {"mqtt://", "mqtts://", "tcp://", "ssl://", "process:", "ice:"})
        if (starts_with(spec, scheme)) return true;
    return false;
}

Result<std::unique_ptr<RobotLink>> make_remote_link(std::string_view spec, const std::string& profile_dir) {
    if (starts_with(spec, "process:")) {
        process::ProcessOptions options;
        options.argv = process::split_command_line(std::string(spec.substr(8)));
        if (options.argv.empty())
            return link_error("robot.link.empty-command",
                              "process: link needs a command, e.g. process:python3 bridge.py");
        options.stderr_out = &std::cerr;
        return std::unique_ptr<RobotLink>(std::make_unique<process::ProcessLink>(std::move(options)));
    }
    if (starts_with(spec, "ice:")) {
        auto settings = ice::parse_ice_spec(spec);
        if (!settings) return settings.diagnostics();
        return std::unique_ptr<RobotLink>(std::make_unique<ice::IceLink>(std::move(settings.value())));
    }
    if (!is_remote_link(spec))
        return link_error("robot.link.unknown",
                          "unknown robot link '" + std::string(spec) +
                              "' (expected sim, mqtt://host:port/robot, process:COMMAND or ice:HOST:PORT)");
    const bool has_profile =
        !profile_dir.empty() && std::filesystem::exists(std::filesystem::path(profile_dir) / "robot.yaml");
    auto settings = has_profile ? mqtt::load_mqtt_settings(profile_dir, spec) : mqtt::parse_mqtt_url(spec);
    if (!settings) return settings.diagnostics();
    if (settings->robot.empty())
        return link_error(
            "robot.link.no-robot-name",
            "MQTT link '" + std::string(spec) +
                "' names no robot: add it to the URL (mqtt://host:port/clarc1) or give a robot profile");
    return std::unique_ptr<RobotLink>(std::make_unique<mqtt::MqttLink>(std::move(settings.value())));
}

}  // namespace optio::robot
