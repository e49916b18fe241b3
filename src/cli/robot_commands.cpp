// `optio robot sim`: the simulated robot served over MQTT or Ice (RoboComp
// style), so a deployment can be tried without hardware; `optio robots`: the
// robots online on a broker.
#include <ctime>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>
#include <signal.h>

#include "cli/commands.h"
#include "cli/sim_repertoire.h"
#include "core/diagnostic.h"
#include "robot/clock.h"
#include "robot/ice/ice_agent.h"
#include "robot/ice/ice_link.h"
#include "robot/mqtt/fleet.h"
#include "robot/mqtt/mqtt_settings.h"
#include "robot/mqtt/robot_endpoint.h"
#include "robot/sim/scenario.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "robot/wire/protocol.h"
#include "usecase/robot_profile.h"

namespace optio::cli {
namespace {

struct SimOptions {
    std::string mqtt_url;
    std::string ice_endpoint;
    std::string profile_dir;
    std::string name;
    std::string scenario_file;
    std::string log_file;
    int heartbeat_ms = 5000;
    bool quiet = false;
    bool virtual_clock = false;  // follow the controller's virtual time (MQTT only)
};

struct RobotsOptions {
    std::string mqtt_url = "mqtt://127.0.0.1:1883";
    std::string profile_dir;
    int wait_ms = 3000;
    bool json = false;
};

void print_diagnostics(const DiagnosticList& diagnostics) {
    std::cerr << format_diagnostics(diagnostics);
}

std::string command_text(const robot::LowCommand& command) {
    std::string text = command.name + "(";
    for (std::size_t i = 0; i < command.args.size(); ++i) text += (i ? ", " : "") + command.args[i];
    return text + ")";
}

sigset_t block_stop_signals() {
    // Block the stop signals before any thread starts, then wait for them with sigwait.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    return stop_signals;
}

ExitCode run_sim_over_ice(const SimOptions& options, const usecase::RobotProfile& profile,
                          robot::sim::Scenario scenario) {
    auto endpoints = robot::ice::parse_ice_endpoint(options.ice_endpoint);
    if (!endpoints) {
        print_diagnostics(endpoints.diagnostics());
        return ExitCode::input_error;
    }
    if (!robot::ice::ice_available()) {
        std::cerr << "optio: error: this Optio was built without ZeroC Ice; install libzeroc-ice-dev and "
                     "zeroc-ice-compilers, then rebuild\n";
        return ExitCode::input_error;
    }
    sigset_t stop_signals = block_stop_signals();
    robot::SystemClock clock;
    robot::sim::SimulatedRobot simulated(clock, std::move(scenario), options.quiet ? nullptr : &std::cout);
    simulated.set_repertoire(sim_repertoire(profile.catalogue));
    robot::SimLink sim_link(simulated);
    robot::ice::AgentOptions agent_options;
    agent_options.endpoints = endpoints.value();
    agent_options.robot = options.name.empty() ? profile.name : options.name;
    agent_options.heartbeat = robot::Millis(options.heartbeat_ms);
    agent_options.log_file = options.log_file;
    agent_options.check = [&simulated](const robot::LowCommand& command) {
        return simulated.refusal(command);
    };
    std::unique_ptr<robot::ice::IceAgent> agent;
    try {
        agent = std::make_unique<robot::ice::IceAgent>(agent_options, sim_link);
        agent->set_log([](const std::string& line) { std::cerr << "optio robot sim: " << line << "\n"; });
        agent->start();
    } catch (const std::runtime_error& error) {
        std::cerr << "optio: error: " << error.what() << "\n";
        return ExitCode::run_failed;
    }
    int signal = 0;
    sigwait(&stop_signals, &signal);
    agent->stop();
    std::cerr << "optio robot sim: stopped after " << agent->executed().size() << " commands\n";
    return ExitCode::ok;
}

ExitCode run_sim(const SimOptions& options) {
    if (!options.mqtt_url.empty() && !options.ice_endpoint.empty()) {
        std::cerr << "optio robot sim: give --mqtt or --ice, not both\n";
        return ExitCode::input_error;
    }
    auto profile = usecase::read_robot_profile(options.profile_dir);
    if (!profile) {
        print_diagnostics(profile.diagnostics());
        return ExitCode::input_error;
    }
    robot::sim::Scenario scenario;
    if (!options.scenario_file.empty()) {
        auto read = robot::sim::read_scenario_file(options.scenario_file);
        if (!read) {
            print_diagnostics(read.diagnostics());
            return ExitCode::input_error;
        }
        scenario = std::move(read.value());
    }
    if (!options.ice_endpoint.empty()) {
        if (options.virtual_clock) {
            std::cerr << "optio robot sim: --virtual-clock works over MQTT only (docs/robot-protocol.md)\n";
            return ExitCode::input_error;
        }
        return run_sim_over_ice(options, profile.value(), std::move(scenario));
    }
    auto settings = robot::mqtt::load_mqtt_settings(options.profile_dir, options.mqtt_url);
    if (!settings) {
        print_diagnostics(settings.diagnostics());
        return ExitCode::input_error;
    }
    if (!options.name.empty()) settings->robot = options.name;
    if (settings->robot.empty()) settings->robot = profile->name;

    sigset_t stop_signals = block_stop_signals();

    // In virtual time the robot's clock moves only when the controller's clock requests say so.
    robot::VirtualClock virtual_clock;
    robot::SystemClock wall_clock;
    robot::Clock& clock = options.virtual_clock ? static_cast<robot::Clock&>(virtual_clock) : wall_clock;
    robot::sim::SimulatedRobot simulated(clock, scenario, options.quiet ? nullptr : &std::cout);
    simulated.set_repertoire(sim_repertoire(profile->catalogue));
    robot::SimLink sim_link(simulated);
    robot::mqtt::EndpointOptions endpoint_options;
    endpoint_options.heartbeat = robot::mqtt::Millis(options.heartbeat_ms);
    endpoint_options.log_file = options.log_file;
    if (options.virtual_clock) endpoint_options.virtual_clock = &virtual_clock;
    std::unique_ptr<robot::mqtt::RobotEndpoint> endpoint;
    try {
        endpoint = std::make_unique<robot::mqtt::RobotEndpoint>(settings.value(), sim_link, endpoint_options);
        endpoint->set_log([](const std::string& line) { std::cerr << "optio robot sim: " << line << "\n"; });
        endpoint->start();
    } catch (const std::runtime_error& error) {
        std::cerr << "optio: error: " << error.what() << "\n";
        return ExitCode::run_failed;
    }
    int signal = 0;
    sigwait(&stop_signals, &signal);
    endpoint->stop();
    std::cerr << "optio robot sim: stopped after " << endpoint->executed().size() << " commands\n";
    return ExitCode::ok;
}

std::string age(std::int64_t timestamp_ms) {
    if (timestamp_ms <= 0) return "-";
    const std::int64_t seconds = (robot::wire::now_ms() - timestamp_ms) / 1000;
    return std::to_string(std::max<std::int64_t>(seconds, 0)) + "s ago";
}

ExitCode run_robots(const RobotsOptions& options) {
    auto settings = options.profile_dir.empty()
                        ? robot::mqtt::parse_mqtt_url(options.mqtt_url)
                        : robot::mqtt::load_mqtt_settings(options.profile_dir, options.mqtt_url);
    if (!settings) {
        print_diagnostics(settings.diagnostics());
        return ExitCode::input_error;
    }
    std::vector<robot::mqtt::FleetEntry> fleet;
    try {
        fleet = robot::mqtt::list_robots(settings.value(), robot::mqtt::Millis(300),
                                         robot::mqtt::Millis(options.wait_ms));
    } catch (const std::runtime_error& error) {
        std::cerr << "optio: error: " << error.what() << "\n";
        return ExitCode::run_failed;
    }
    if (options.json) {
        nlohmann::json out = nlohmann::json::array();
        for (const auto& entry : fleet) {
            nlohmann::json item{{"robot", entry.status.robot},
                                {"state", robot::wire::to_string(entry.status.state)},
                                {"detail", entry.status.detail},
                                {"timestamp_ms", entry.status.timestamp_ms}};
            item["current"] = entry.status.current ? nlohmann::json(command_text(*entry.status.current))
                                                   : nlohmann::json(nullptr);
            if (!entry.malformed.empty()) item["malformed"] = entry.malformed;
            out.push_back(item);
        }
        std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
        return ExitCode::ok;
    }
    std::size_t online = 0;
    for (const auto& entry : fleet) online += entry.status.state != robot::RobotState::offline;
    std::cout << online << " of " << fleet.size() << " robots online on " << settings->broker() << "\n";
    if (fleet.empty()) return ExitCode::ok;
    std::cout << std::left << std::setw(20) << "ROBOT" << std::setw(9) << "STATE" << std::setw(32)
              << "CURRENT ACTION" << std::setw(11) << "SEEN"
              << "DETAIL\n";
    for (const auto& entry : fleet) {
        const auto& status = entry.status;
        std::cout << std::left << std::setw(20) << status.robot << std::setw(9)
                  << robot::wire::to_string(status.state) << std::setw(32)
                  << (status.current ? command_text(*status.current) : "-") << std::setw(11)
                  << age(status.timestamp_ms) << (entry.malformed.empty() ? status.detail : entry.malformed)
                  << "\n";
    }
    return ExitCode::ok;
}

}  // namespace

void register_robot_commands(CLI::App& app, Context& context) {
    auto* robot = app.add_subcommand("robot", "Robots: serve the simulated robot over MQTT or Ice");
    robot->require_subcommand(1);

    auto sim_options = std::make_shared<SimOptions>();
    auto* sim =
        robot->add_subcommand("sim", "Serve the simulated robot over MQTT or Ice until SIGINT/SIGTERM");
    sim->add_option(
        "--mqtt", sim_options->mqtt_url,
        "Broker URL: mqtt://[user:pass@]host[:port][/robot] (default: the profile's link.mqtt_url)");
    sim->add_option("--ice", sim_options->ice_endpoint,
                    "Serve it as a RoboComp-style Ice agent on HOST:PORT or Ice endpoints "
                    "(\"tcp -h 0.0.0.0 -p 10000\"); docs/robot-ice.md");
    sim->add_option("--robot-profile", sim_options->profile_dir,
                    "Robot profile folder (robot.yaml, catalogues)")
        ->required();
    sim->add_option("--name", sim_options->name,
                    "Robot name on the broker (default: URL path or profile name)");
    sim->add_option("--scenario", sim_options->scenario_file, "Scenario file scripting the simulated world");
    sim->add_option("--log", sim_options->log_file, "Append every executed command to this JSON lines file");
    sim->add_option("--heartbeat-ms", sim_options->heartbeat_ms, "Status heartbeat period")
        ->check(CLI::Range(100, 3600000));
    sim->add_flag("--quiet", sim_options->quiet, "Do not print what the robot does");
    sim->add_flag("--virtual-clock", sim_options->virtual_clock,
                  "Keep virtual time, led by the controller (optio serve --virtual-clock): a compressed day");
    sim->callback([sim_options, &context] { context.set(run_sim(*sim_options)); });

    auto robots_options = std::make_shared<RobotsOptions>();
    auto* robots =
        app.add_subcommand("robots", "List the robots on an MQTT broker with status and current action");
    robots->add_option("--mqtt", robots_options->mqtt_url, "Broker URL")->capture_default_str();
    robots->add_option("--robot-profile", robots_options->profile_dir,
                       "Take credentials and TLS from this profile");
    robots->add_option("--wait-ms", robots_options->wait_ms, "Longest time to collect statuses")
        ->check(CLI::Range(100, 60000));
    robots->add_flag("--json", robots_options->json, "Print JSON");
    robots->callback([robots_options, &context] { context.set(run_robots(*robots_options)); });
}

}  // namespace optio::cli
