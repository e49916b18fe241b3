// `optio serve PROJECT --robot NAME=LINK [--robot NAME=LINK ...] [--port 8080] [--host H] [--token T]
//               [--profile NAME=PROFILE] [--scenario NAME=FILE] [--mqtt URL] [--web-dir DIR]
//               [--virtual-clock START]`:
// the robot service (docs/service.md): missions on request (HTTP API,
// docs/api.md "Service") for one or more robots, arbitrated by service.yaml,
// kept in PROJECT/.optio/service.sqlite, with the studio (and its Agenda
// page) on the same server. A thin front-end over service::Service and the
// studio's HTTP server.
#include <csignal>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>
#include <pthread.h>

#include "cli/beside_binary.h"
#include "cli/commands.h"
#include "cli/sim_repertoire.h"
#include "core/diagnostic.h"
#include "core/json_text.h"
#include "robot/clock.h"
#include "robot/remote_link.h"
#include "robot/sim/scenario.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "server/server.h"
#include "service/arbiter.h"
#include "service/http_routes.h"
#include "service/mission_json.h"
#include "service/mqtt_requests.h"
#include "service/service.h"
#include "usecase/robot_profile.h"

namespace optio::cli {

namespace fs = std::filesystem;

namespace {

struct ServeArguments {
    std::string project;
    std::vector<std::string> robots;     // NAME=LINK
    std::vector<std::string> profiles;   // NAME=PROFILE (a folder of PROJECT/robots, or a path)
    std::vector<std::string> scenarios;  // NAME=FILE, for sim robots
    std::string host = "127.0.0.1";
    int port = 8080;
    std::string token;
    std::string mqtt;           // the request topics' broker
    std::string web_dir;        // the built web app; default web/dist beside the binary
    std::string virtual_clock;  // ISO 8601 start of a virtual day, driven by POST /api/service/clock
};

// "a=b" -> {a, b}; nullopt without '=' or with an empty side.
std::optional<std::pair<std::string, std::string>> split_assignment(const std::string& text) {
    const auto equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size()) return std::nullopt;
    return std::make_pair(text.substr(0, equals), text.substr(equals + 1));
}

bool read_assignments(const std::vector<std::string>& items, const char* option,
                      std::map<std::string, std::string>& out) {
    for (const auto& item : items) {
        const auto pair = split_assignment(item);
        if (!pair) {
            std::cerr << "optio serve: " << option << " '" << item << "': expected NAME=VALUE\n";
            return false;
        }
        out[pair->first] = pair->second;
    }
    return true;
}

// The robot's profile folder: --profile, else PROJECT/robots/<NAME>, else the only profile of the project.
std::string profile_of(const std::string& name, const std::map<std::string, std::string>& profiles,
                       const fs::path& project) {
    std::error_code error;
    if (const auto it = profiles.find(name); it != profiles.end()) {
        if (fs::is_directory(project / "robots" / it->second, error))
            return (project / "robots" / it->second).string();
        return it->second;
    }
    if (fs::is_directory(project / "robots" / name, error)) return (project / "robots" / name).string();
    std::vector<fs::path> found;
    for (const auto& entry : fs::directory_iterator(project / "robots", error))
        if (entry.is_directory()) found.push_back(entry.path());
    return found.size() == 1 ? found.front().string() : std::string();
}

struct ServedRobot {
    std::unique_ptr<robot::sim::SimulatedRobot> sim;
    std::unique_ptr<robot::RobotLink> link;
    std::string profile;
};

int run_serve(const ServeArguments& args) {
    const fs::path project = args.project;
    std::map<std::string, std::string> links, profiles, scenarios;
    if (!read_assignments(args.robots, "--robot", links) ||
        !read_assignments(args.profiles, "--profile", profiles) ||
        !read_assignments(args.scenarios, "--scenario", scenarios))
        return static_cast<int>(ExitCode::input_error);
    if (links.empty()) {
        std::cerr << "optio serve: give at least one --robot NAME=LINK (sim, mqtt://host[:port]/robot, "
                     "process:COMMAND, ice:HOST:PORT)\n";
        return static_cast<int>(ExitCode::input_error);
    }
    // Before any thread exists, so only the waiter below takes SIGINT/SIGTERM.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &signals, nullptr);

    // Virtual time: a compressed day, led here, followed by sim robots in this
    // process and by MQTT robots that keep virtual time (optio robot sim --virtual-clock).
    std::optional<service::Time> virtual_start;
    if (!args.virtual_clock.empty()) {
        virtual_start = service::parse_iso_time(args.virtual_clock);
        if (!virtual_start) {
            std::cerr << "optio serve: --virtual-clock '" << args.virtual_clock
                      << "': expected a time in ISO 8601, such as 2026-12-17T00:00:00Z\n";
            return static_cast<int>(ExitCode::input_error);
        }
    }
    robot::VirtualClock virtual_clock;
    robot::SystemClock wall_clock;
    robot::Clock& clock = virtual_start ? static_cast<robot::Clock&>(virtual_clock) : wall_clock;
    std::map<std::string, ServedRobot> robots;
    for (const auto& [name, link] : links) {
        ServedRobot served;
        served.profile = profile_of(name, profiles, project);
        if (link == "sim") {
            robot::sim::Scenario scenario;
            if (const auto it = scenarios.find(name); it != scenarios.end()) {
                auto read = robot::sim::read_scenario_file(it->second);
                if (!read.ok()) {
                    std::cerr << format_diagnostics(read.diagnostics());
                    return static_cast<int>(ExitCode::input_error);
                }
                scenario = std::move(read).value();
            }
            served.sim = std::make_unique<robot::sim::SimulatedRobot>(clock, std::move(scenario));
            if (!served.profile.empty()) {
                auto profile = usecase::read_robot_profile(served.profile);
                if (profile.ok()) served.sim->set_repertoire(sim_repertoire(profile->catalogue));
            }
            served.link = std::make_unique<robot::SimLink>(*served.sim);
        } else if (robot::is_remote_link(link)) {
            auto remote = robot::make_remote_link(link, served.profile);
            if (!remote.ok()) {
                std::cerr << format_diagnostics(remote.diagnostics());
                return static_cast<int>(ExitCode::input_error);
            }
            served.link = std::move(remote).value();
            if (virtual_start) {
                auto* follower = dynamic_cast<robot::ClockFollower*>(served.link.get());
                if (!follower) {
                    std::cerr << "optio serve: --robot " << name << "=" << link
                              << ": this link cannot follow a virtual clock (use sim or mqtt://)\n";
                    return static_cast<int>(ExitCode::input_error);
                }
                virtual_clock.add_follower(*follower);
            }
        } else {
            std::cerr << "optio serve: --robot " << name << "=" << link
                      << ": unknown link (sim, mqtt://host[:port]/robot, mqtts://..., process:COMMAND, "
                         "ice:HOST:PORT)\n";
            return static_cast<int>(ExitCode::input_error);
        }
        robots.emplace(name, std::move(served));
    }

    service::ServiceOptions options;
    options.project = project;
    options.epoch = virtual_start ? *virtual_start
                                  : std::chrono::duration_cast<std::chrono::milliseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                            .count() -
                                        clock.now().count();
    auto opened = service::Service::open(options, clock);
    if (!opened.ok()) {
        std::cerr << format_diagnostics(opened.diagnostics());
        return static_cast<int>(ExitCode::input_error);
    }
    auto& robot_service = **opened;
    for (auto& [name, served] : robots) {
        auto added = robot_service.add_robot({name, served.link.get(), served.profile});
        if (!added.ok()) {
            std::cerr << format_diagnostics(added.diagnostics());
            return static_cast<int>(ExitCode::input_error);
        }
    }

    server::ServerOptions server_options;
    server_options.project_dir = project;
    server_options.host = args.host;
    server_options.port = args.port;
    server_options.token = args.token;
    server_options.mounted = service::http_routes(robot_service);
    if (virtual_start)
        for (auto& route : service::virtual_clock_routes(robot_service))
            server_options.mounted.push_back(std::move(route));
    server_options.web_dir =
        args.web_dir.empty() ? find_beside(fs::path("web") / "dist", "index.html") : fs::path(args.web_dir);
    server::StudioServer http(server_options);
    auto bound = http.bind();
    if (!bound.ok()) {
        std::cerr << format_diagnostics(bound.diagnostics());
        return static_cast<int>(ExitCode::input_error);
    }
    std::unique_ptr<service::MqttRequests> mqtt;
    if (!args.mqtt.empty()) {
        auto settings = robot::mqtt::parse_mqtt_url(args.mqtt);
        if (!settings.ok()) {
            std::cerr << format_diagnostics(settings.diagnostics());
            return static_cast<int>(ExitCode::input_error);
        }
        try {
            mqtt = std::make_unique<service::MqttRequests>(robot_service, std::move(settings).value());
        } catch (const std::exception& error) {
            std::cerr << "optio serve: error: " << error.what() << "\n";
            return static_cast<int>(ExitCode::run_failed);
        }
    }
    robot_service.subscribe([&http, &mqtt](const service::ServiceEvent& event) {
        http.publish("service", dump_json_text(service::to_json(event)));
        if (mqtt) mqtt->publish(event);
        std::cerr << service::iso_text(event.at) << " " << event.kind << ": " << event.message << "\n";
    });
    http.start();
    if (!virtual_start) robot_service.start();
    std::cout << "Optio service: " << http.url() << "api/service/status\n";
    for (const auto& [name, served] : robots)
        std::cout << "  robot " << name << ": " << served.link->describe()
                  << (served.profile.empty() ? "" : " (profile " + served.profile + ")") << "\n";
    if (!http.token().empty()) std::cout << "  access token: " << http.token() << "\n";
    if (virtual_start)
        std::cout << "  virtual clock at " << service::iso_text(*virtual_start)
                  << ": it moves when asked (POST " << http.url() << "api/service/clock {\"until\": ...})\n";
    std::cout << "Press Ctrl+C to stop." << std::endl;

    int received = 0;
    sigwait(&signals, &received);
    std::cout << "Stopping the service." << std::endl;
    robot_service.stop();
    mqtt.reset();
    http.stop();
    for (auto& [name, served] : robots) served.link->disconnect();
    return static_cast<int>(ExitCode::ok);
}

}  // namespace

void register_serve_commands(CLI::App& app, Context& context) {
    auto args = std::make_shared<ServeArguments>();
    auto* serve =
        app.add_subcommand("serve", "Serve robots: missions on request, arbitrated, kept across restarts");
    serve->add_option("project", args->project, "Project folder (usecases/, robots/, service.yaml)")
        ->required();
    serve
        ->add_option(
            "--robot", args->robots,
            "A robot: NAME=LINK with LINK sim, mqtt://host[:port]/robot, mqtts://..., process:COMMAND or "
            "ice:HOST:PORT; repeatable")
        ->required();
    serve->add_option("--profile", args->profiles,
                      "NAME=PROFILE: the robot's profile (a folder of PROJECT/robots, or a path); default "
                      "PROJECT/robots/NAME, else the project's only profile");
    serve->add_option("--scenario", args->scenarios, "NAME=FILE: a scenario for a simulated robot");
    serve->add_option("--port", args->port, "Port of the HTTP API (0: any free port)")
        ->check(CLI::Range(0, 65535))
        ->capture_default_str();
    serve->add_option("--host", args->host, "Address to bind; anything but loopback requires a token")
        ->capture_default_str();
    serve->add_option("--token", args->token,
                      "Access token for the API (generated when bound beyond loopback)");
    serve->add_option(
        "--mqtt", args->mqtt,
        "Also take requests over MQTT on this broker (mqtt://host[:port]): topics optio/service/*");
    serve->add_option(
        "--web-dir", args->web_dir,
        "The built web app (the studio and its Agenda page); default web/dist beside the binary");
    serve->add_option("--virtual-clock", args->virtual_clock,
                      "Run a compressed day: virtual time from this ISO 8601 instant, moved by POST "
                      "/api/service/clock; robots: sim, or mqtt:// ones started with --virtual-clock");
    serve->callback([args, &context] { context.set(static_cast<ExitCode>(run_serve(*args))); });
}

}  // namespace optio::cli
