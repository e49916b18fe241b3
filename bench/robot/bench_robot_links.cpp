// bench_robot_links: figures for docs/benchmarks-robot.md.
//  1. round trip: controller sends a command, the robot side answers done at
//     once; time from send() to the done event, through a real mosquitto on
//     loopback; p50/p99/max over N commands. Peer in the same run: the same
//     round trip through the process link (example JSON-lines bridge).
//  2. fleet: R simulated robots (SimulatedRobot behind a RobotEndpoint), each
//     driven by its own MqttLink in a loop of the announcer's low-level
//     commands (Figure 11); reports commands/s and the link overhead (round
//     trip minus simulated duration) p50/p99 for each fleet size.
// Usage: bench_robot_links [--commands N] [--fleet 10,50,100,200] [--seconds S]
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

#include "broker.h"
#include "robot/clock.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"
#include "robot/process/process_link.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"

namespace {

using namespace optio::robot;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct Stats {
    double p50 = 0, p99 = 0, max = 0;
};

Stats stats_of(std::vector<double> samples) {
    if (samples.empty()) return {};
    std::sort(samples.begin(), samples.end());
    auto at = [&](double q) {
        return samples[std::min(samples.size() - 1, static_cast<std::size_t>(q * samples.size()))];
    };
    return {at(0.50), at(0.99), samples.back()};
}

// Sends one command at a time and waits for its final result; returns ms per round trip.
std::vector<double> round_trips(RobotLink& link, int count) {
    std::mutex mutex;
    std::condition_variable done;
    std::string finished;
    link.set_event_handler([&](const RobotEvent& event) {
        if (const auto* result = std::get_if<CommandResult>(&event);
            result && result->outcome != CommandOutcome::accepted) {
            std::lock_guard lock(mutex);
            finished = result->id;
            done.notify_all();
        }
    });
    link.connect();
    std::vector<double> samples;
    for (int i = 0; i < count; ++i) {
        const std::string id = "rt" + std::to_string(i);
        const auto start = Clock::now();
        link.send(LowCommand{id, "say", {"x"}});
        std::unique_lock lock(mutex);
        if (!done.wait_for(lock, 10s, [&] { return finished == id; }))
            throw std::runtime_error("round trip timed out");
        samples.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
    }
    link.disconnect();
    return samples;
}

void bench_round_trip(int commands) {
    testing::Broker broker(false);
    testing::EchoRobot echo;
    mqtt::RobotEndpoint endpoint(mqtt::parse_mqtt_url(broker.url("bench")).value(), echo);
    endpoint.start();
    mqtt::MqttLink link(mqtt::parse_mqtt_url(broker.url("bench")).value());
    round_trips(link, 200);  // warm-up on a throwaway link would reconnect; measure on a fresh one
    mqtt::MqttLink measured(mqtt::parse_mqtt_url(broker.url("bench")).value());
    const Stats mqtt_stats = stats_of(round_trips(measured, commands));
    endpoint.stop();
    std::printf(
        "round trip over MQTT (mosquitto, loopback, QoS 1), %d commands: p50 %.3f ms, p99 %.3f ms, max %.3f "
        "ms\n",
        commands, mqtt_stats.p50, mqtt_stats.p99, mqtt_stats.max);

    process::ProcessOptions options;
    options.argv = {"python3", std::string(OPTIO_SOURCE_DIR) + "/examples/bridges/jsonl_bridge.py"};
    process::ProcessLink child(options);
    const Stats process_stats = stats_of(round_trips(child, commands));
    std::printf(
        "peer: round trip over the process link (python3 JSON-lines bridge), %d commands: p50 %.3f ms, p99 "
        "%.3f ms, max %.3f ms\n",
        commands, process_stats.p50, process_stats.p99, process_stats.max);
}

// One robot of the fleet: simulator + endpoint on one side, controller link on the other.
struct FleetRobot {
    std::string name;
    sim::SimulatedRobot simulated;
    SimLink sim_link;
    mqtt::RobotEndpoint endpoint;
    mqtt::MqttLink link;
    std::mutex mutex;
    std::condition_variable done;
    std::string finished;
    std::vector<double> overhead_ms;
    int commands = 0;
    std::thread driver;

    FleetRobot(SystemClock& clock, const sim::Scenario& scenario, const testing::Broker& broker,
               std::string robot)
        : name(std::move(robot)),
          simulated(clock, scenario, nullptr),
          sim_link(simulated),
          endpoint(mqtt::parse_mqtt_url(broker.url(name)).value(), sim_link,
                   mqtt::EndpointOptions{1000ms, 100000, ""}),
          link(mqtt::parse_mqtt_url(broker.url(name)).value()) {}
};

// The announcer's low-level commands (Figure 11) with their simulated durations.
const std::vector<LowCommand> ANNOUNCER = {
    {"", "print", {"MOVE TO hall01"}}, {"", "move", {"hall01"}}, {"", "play_sound", {}},
    {"", "show_subtitles", {"menu"}},  {"", "say", {"menu"}},    {"", "print", {"MOVE TO charging_base"}},
    {"", "move", {"charging_base"}},   {"", "say", {"rest"}},
};

void bench_fleet(int robots, double seconds) {
    testing::Broker broker(false);
    SystemClock clock;
    sim::Scenario scenario;
    scenario.default_duration = 20ms;
    scenario.durations["move"] = 50ms;
    std::vector<std::unique_ptr<FleetRobot>> fleet;
    for (int i = 0; i < robots; ++i) {
        auto robot = std::make_unique<FleetRobot>(clock, scenario, broker, "robot" + std::to_string(i));
        robot->endpoint.start();
        FleetRobot* raw = robot.get();
        robot->link.set_event_handler([raw](const RobotEvent& event) {
            if (const auto* result = std::get_if<CommandResult>(&event);
                result && result->outcome != CommandOutcome::accepted) {
                std::lock_guard lock(raw->mutex);
                raw->finished = result->id;
                raw->done.notify_all();
            }
        });
        robot->link.connect();
        fleet.push_back(std::move(robot));
    }
    std::atomic<bool> stop{false};
    std::atomic<int> timeouts{0};
    const auto start = Clock::now();
    for (auto& robot : fleet) {
        FleetRobot* raw = robot.get();
        raw->driver = std::thread([raw, &stop, &timeouts, &scenario] {
            for (int n = 0; !stop; ++n) {
                LowCommand command = ANNOUNCER[n % ANNOUNCER.size()];
                command.id = raw->name + "-" + std::to_string(n);
                const auto sent = Clock::now();
                raw->link.send(command);
                std::unique_lock lock(raw->mutex);
                if (!raw->done.wait_for(lock, 5s, [&] { return raw->finished == command.id; })) {
                    ++timeouts;
                    return;
                }
                const double total = std::chrono::duration<double, std::milli>(Clock::now() - sent).count();
                raw->overhead_ms.push_back(total -
                                           static_cast<double>(scenario.duration_of(command.name).count()));
                ++raw->commands;
            }
        });
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));  // the measurement window itself
    stop = true;
    for (auto& robot : fleet) robot->driver.join();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    std::vector<double> overhead;
    long total = 0;
    std::size_t executed = 0;
    for (auto& robot : fleet) {
        overhead.insert(overhead.end(), robot->overhead_ms.begin(), robot->overhead_ms.end());
        total += robot->commands;
        executed += robot->endpoint.executed().size();
    }
    const Stats s = stats_of(overhead);
    std::printf(
        "fleet %4d robots: %6.0f commands/s, %5.1f announcer loops/s, link overhead p50 %.2f ms p99 %.2f ms "
        "max %.1f ms, "
        "timeouts %d, executed %zu for %ld sent\n",
        robots, static_cast<double>(total) / elapsed, static_cast<double>(total) / elapsed / ANNOUNCER.size(),
        s.p50, s.p99, s.max, timeouts.load(), executed, total);
    for (auto& robot : fleet) {
        robot->link.disconnect();
        robot->endpoint.stop();
    }
}

}  // namespace

int main(int argc, char** argv) {
    int commands = 5000;
    std::vector<int> fleet_sizes{10, 50, 100, 200};
    double seconds = 5;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        if (flag == "--commands") {
            commands = std::stoi(argv[i + 1]);
        } else if (flag == "--seconds") {
            seconds = std::stod(argv[i + 1]);
        } else if (flag == "--fleet") {
            fleet_sizes.clear();
            std::stringstream list(argv[i + 1]);
            for (std::string item; std::getline(list, item, ',');) fleet_sizes.push_back(std::stoi(item));
        } else {
            std::cerr << "usage: bench_robot_links [--commands N] [--fleet 10,50,100] [--seconds S]\n";
            return 2;
        }
    }
    try {
        bench_round_trip(commands);
        for (const int size : fleet_sizes) bench_fleet(size, seconds);
    } catch (const std::exception& error) {
        std::cerr << "bench_robot_links: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
