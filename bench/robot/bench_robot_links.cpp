// bench_robot_links: figures for docs/benchmarks-robot.md.
//  1. round trip: controller sends a command, the robot side answers done at
//     once; time from send() to the done event, through a real mosquitto on
//     loopback; p50/p99/max over N commands. Peer in the same run: the same
//     round trip through the process link (example JSON-lines bridge).
//  2. fleet: N robots on one mosquitto that this program starts on a free
//     loopback port. Each robot = a SimulatedRobot served over MQTT by a
//     RobotEndpoint (the robot side, with its own command log on disk) + its
//     own executor (executor::Execution with the embedded planner) driving it
//     through an MqttLink, running the paper's announcer and videocall use
//     cases in turn, in a loop, for a window of S seconds. Per N: use-case
//     runs completed per second, command round trip p50/p99 (and the link's
//     share of it: round trip minus the time the robot spent on the command),
//     commands lost or executed twice according to the robots' own logs,
//     CPU (this process and the broker) and memory, and whether N is
//     sustained (definition in docs/benchmarks-robot.md, printed below).
// Usage: bench_robot_links [--commands N] [--fleet 1,10,50,100,200] [--seconds S]
//                          [--command-ms MS] [--move-ms MS] [--no-round-trip]
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <unistd.h>

#include "broker.h"
#include "executor/executor.h"
#include "executor/mission_loader.h"
#include "executor/planner_source.h"
#include "robot/clock.h"
#include "robot/mqtt/mqtt_link.h"
#include "robot/mqtt/robot_endpoint.h"
#include "robot/process/process_link.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"

namespace {

using namespace optio;
using namespace optio::robot;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

// What "sustained" means for one fleet size (see docs/benchmarks-robot.md).
constexpr double SUSTAIN_LINK_P99_MS = 100.0;  // link share of a command's round trip
constexpr double SUSTAIN_SLOWDOWN = 1.25;      // mean run time against one robot alone

struct Stats {
    double p50 = 0, p99 = 0, max = 0;
};

Stats stats_of(std::vector<double> samples) {
    if (samples.empty()) return {};
    std::sort(samples.begin(), samples.end());
    auto at = [&](double q) {
        return samples[std::min(samples.size() - 1,
                                static_cast<std::size_t>(q * static_cast<double>(samples.size())))];
    };
    return {at(0.50), at(0.99), samples.back()};
}

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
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
        samples.push_back(ms_since(start));
    }
    link.disconnect();
    return samples;
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string one, five, fifteen;
    in >> one >> five >> fifteen;
    return one + " " + five + " " + fifteen;
}

void bench_round_trip(int commands) {
    std::printf("load average before the round trip: %s\n", load_average().c_str());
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

// ---------------------------------------------------------------------------
// Fleet

// Robot side: between the endpoint and the simulator, times each command
// from its arrival to its final result (the robot's own share of a round trip).
class TimedRobot final : public RobotLink {
public:
    explicit TimedRobot(RobotLink& inner) : inner_(inner) {}
    void set_event_handler(std::function<void(const RobotEvent&)> handler) override {
        inner_.set_event_handler([this, handler = std::move(handler)](const RobotEvent& event) {
            if (const auto* result = std::get_if<CommandResult>(&event);
                result && result->outcome != CommandOutcome::accepted) {
                std::lock_guard lock(mutex_);
                if (const auto it = started_.find(result->id); it != started_.end()) {
                    busy_ms_[result->id] = ms_since(it->second);
                    started_.erase(it);
                }
            }
            handler(event);
        });
    }
    void connect() override { inner_.connect(); }
    void send(const LowCommand& command) override {
        {
            std::lock_guard lock(mutex_);
            started_[command.id] = Clock::now();
        }
        inner_.send(command);
    }
    void stop() override { inner_.stop(); }
    void disconnect() override { inner_.disconnect(); }
    [[nodiscard]] std::string describe() const override { return inner_.describe(); }
    // How long the robot worked on `id`, once it has finished it.
    std::optional<double> busy_ms(const std::string& id) {
        std::lock_guard lock(mutex_);
        const auto it = busy_ms_.find(id);
        if (it == busy_ms_.end()) return std::nullopt;
        const double ms = it->second;
        busy_ms_.erase(it);
        return ms;
    }

private:
    RobotLink& inner_;
    std::mutex mutex_;
    std::map<std::string, Clock::time_point> started_;
    std::map<std::string, double> busy_ms_;
};

// Controller side: the executor's link. Stays connected across runs (one
// executor per robot, many runs), times each command's round trip and keeps
// the ids sent and the final results received, for the loss/duplicate check.
class TimedController final : public RobotLink {
public:
    TimedController(RobotLink& inner, TimedRobot& robot) : inner_(inner), robot_(robot) {
        inner_.set_event_handler([this](const RobotEvent& event) { deliver(event); });
    }
    void set_event_handler(std::function<void(const RobotEvent&)> handler) override {
        // Under the lock: after this returns, an old handler (a finished run's) is never called.
        std::lock_guard lock(mutex_);
        handler_ = std::move(handler);
    }
    void connect() override {
        if (!connected_) inner_.connect();
        connected_ = true;
    }
    void send(const LowCommand& command) override {
        {
            std::lock_guard lock(mutex_);
            sent_at_[command.id] = Clock::now();
            sent_.push_back(command.id);
        }
        inner_.send(command);
    }
    void stop() override { inner_.stop(); }
    void disconnect() override {
        inner_.disconnect();
        connected_ = false;
    }
    [[nodiscard]] std::string describe() const override { return inner_.describe(); }

    struct Figures {
        std::vector<double> round_trip_ms, link_ms;
        std::vector<std::string> sent;
        std::map<std::string, int> finals;  // id -> final results received
    };
    Figures figures() {
        std::lock_guard lock(mutex_);
        return {round_trip_ms_, link_ms_, sent_, finals_};
    }

private:
    void deliver(const RobotEvent& event) {
        std::lock_guard lock(mutex_);
        if (const auto* result = std::get_if<CommandResult>(&event);
            result && result->outcome != CommandOutcome::accepted) {
            ++finals_[result->id];
            if (const auto it = sent_at_.find(result->id); it != sent_at_.end()) {
                const double total = ms_since(it->second);
                round_trip_ms_.push_back(total);
                if (const auto busy = robot_.busy_ms(result->id))
                    link_ms_.push_back(std::max(0.0, total - *busy));
                sent_at_.erase(it);
            }
        }
        if (handler_) handler_(event);
    }

    RobotLink& inner_;
    TimedRobot& robot_;
    bool connected_ = false;
    std::mutex mutex_;
    std::function<void(const RobotEvent&)> handler_;
    std::map<std::string, Clock::time_point> sent_at_;
    std::vector<std::string> sent_;
    std::vector<double> round_trip_ms_, link_ms_;
    std::map<std::string, int> finals_;
};

struct UseCase {
    std::string name;
    executor::LoadedMission loaded;
};

// One robot of the fleet: the robot side (simulator + endpoint) and its own
// executor's side (MqttLink + one embedded planner per use case).
struct FleetRobot {
    std::string name;
    std::filesystem::path log_file;
    sim::SimulatedRobot simulated;
    SimLink sim_link;
    TimedRobot timed_robot;
    mqtt::RobotEndpoint endpoint;
    mqtt::MqttLink mqtt_link;
    TimedController controller;
    std::vector<std::unique_ptr<executor::ReplannerSource>> planners;  // one per use case
    std::thread driver;
    int runs_done = 0;
    int runs_failed = 0;
    std::string failure;
    std::map<std::size_t, std::vector<double>> run_ms;  // by use case

    FleetRobot(SystemClock& clock, const sim::Scenario& scenario, const testing::Broker& broker,
               std::string robot, std::filesystem::path log)
        : name(std::move(robot)),
          log_file(std::move(log)),
          simulated(clock, scenario, nullptr),
          sim_link(simulated),
          timed_robot(sim_link),
          endpoint(mqtt::parse_mqtt_url(broker.url(name)).value(), timed_robot,
                   mqtt::EndpointOptions{5000ms, 100000, log_file.string()}),
          mqtt_link(mqtt::parse_mqtt_url(broker.url(name)).value()),
          controller(mqtt_link, timed_robot) {}
};

// From /proc/<pid>/stat: user + system CPU seconds.
double cpu_seconds_of(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string content((std::istreambuf_iterator<char>(in)), {});
    const auto close = content.rfind(')');
    if (close == std::string::npos) return 0;
    std::istringstream fields(content.substr(close + 2));
    std::string field;
    double utime = 0, stime = 0;
    for (int i = 3; fields >> field; ++i) {
        if (i == 14) utime = std::stod(field);
        if (i == 15) {
            stime = std::stod(field);
            break;
        }
    }
    return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

double self_cpu_seconds() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    auto seconds = [](const timeval& t) {
        return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6;
    };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

// VmRSS or VmHWM of a process, in MB.
double memory_mb(pid_t pid, const std::string& key) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) / 1024.0;
    }
    return 0;
}

struct LogCheck {
    std::size_t lines = 0, lost = 0, duplicated = 0, unknown = 0;
};

// The robot's own log against what its executor sent: every id once.
LogCheck check_log(const FleetRobot& robot, const std::vector<std::string>& sent) {
    LogCheck check;
    std::map<std::string, int> logged;
    std::ifstream in(robot.log_file);
    for (std::string line; std::getline(in, line);) {
        ++check.lines;
        ++logged[nlohmann::json::parse(line).at("id").get<std::string>()];
    }
    const std::set<std::string> sent_ids(sent.begin(), sent.end());
    for (const auto& id : sent_ids)
        if (!logged.count(id)) ++check.lost;
    for (const auto& [id, count] : logged) {
        if (count > 1) check.duplicated += static_cast<std::size_t>(count - 1);
        if (!sent_ids.count(id)) ++check.unknown;
    }
    return check;
}

struct FleetFigures {
    int robots = 0;
    std::map<std::size_t, double> mean_run_ms;  // by use case
    bool sustained = false;
};

FleetFigures bench_fleet(int robots, double seconds, const std::vector<UseCase>& use_cases,
                         const sim::Scenario& scenario,
                         const std::map<std::size_t, double>& baseline_run_ms) {
    const std::string load_before = load_average();
    testing::Broker broker(false);
    SystemClock clock;
    const auto logs = testing::make_temp_dir("optio-fleet-logs");
    std::vector<std::unique_ptr<FleetRobot>> fleet;
    for (int i = 0; i < robots; ++i) {
        const std::string name = "robot" + std::to_string(i);
        auto robot = std::make_unique<FleetRobot>(clock, scenario, broker, name, logs / (name + ".jsonl"));
        robot->endpoint.start();
        robot->controller.connect();
        for (const auto& use_case : use_cases) {
            auto planner = executor::ReplannerSource::create(use_case.loaded.mission);
            if (!planner.ok()) throw std::runtime_error("cannot ground " + use_case.name);
            robot->planners.push_back(std::move(planner.value()));
        }
        fleet.push_back(std::move(robot));
    }
    std::atomic<bool> stop{false};
    const double cpu_before = self_cpu_seconds();
    const double broker_cpu_before = cpu_seconds_of(broker.pid());
    const auto start = Clock::now();
    for (std::size_t index = 0; index < fleet.size(); ++index) {
        FleetRobot* raw = fleet[index].get();
        // Robots do not start in step (real ones never do): their first runs are
        // spread over one command's duration, and start at different use cases.
        const auto offset = scenario.default_duration * static_cast<long>(index) / robots;
        raw->driver = std::thread([raw, &stop, &use_cases, &clock, offset] {
            std::this_thread::sleep_for(offset);
            const std::size_t first = std::hash<std::string>{}(raw->name) % use_cases.size();
            for (int n = 0; !stop; ++n) {
                const std::size_t which = (first + static_cast<std::size_t>(n)) % use_cases.size();
                executor::RunOptions options;
                options.run_id = raw->name + "-r" + std::to_string(n);  // command ids unique across runs
                const auto began = Clock::now();
                executor::RunResult result;
                {
                    executor::Execution execution(use_cases[which].loaded.mission, *raw->planners[which],
                                                  raw->controller, clock, options);
                    result = execution.run();
                    raw->controller.set_event_handler(nullptr);  // before the execution goes away
                }
                if (result.status == executor::RunStatus::goals_reached) {
                    ++raw->runs_done;
                    raw->run_ms[which].push_back(ms_since(began));
                } else {
                    ++raw->runs_failed;
                    raw->failure = std::string(executor::to_string(result.status)) + ": " + result.reason;
                }
            }
        });
    }
    // The measurement window itself; the runs under way then finish and count.
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    const double rss_mb = memory_mb(::getpid(), "VmRSS");
    const double broker_rss_mb = memory_mb(broker.pid(), "VmRSS");
    stop = true;
    for (auto& robot : fleet) robot->driver.join();
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const double cpu = self_cpu_seconds() - cpu_before;
    const double broker_cpu = cpu_seconds_of(broker.pid()) - broker_cpu_before;
    const std::string load_after = load_average();

    std::vector<double> round_trip, link;
    std::map<std::size_t, std::vector<double>> run_ms;
    long runs_done = 0, runs_failed = 0;
    std::size_t sent = 0, executed = 0, lost = 0, duplicated = 0, unknown = 0, finals_missing = 0,
                finals_twice = 0, endpoint_duplicates = 0, history_mismatch = 0;
    std::string failure;
    for (auto& robot : fleet) {
        const auto figures = robot->controller.figures();
        round_trip.insert(round_trip.end(), figures.round_trip_ms.begin(), figures.round_trip_ms.end());
        link.insert(link.end(), figures.link_ms.begin(), figures.link_ms.end());
        for (const auto& [which, times] : robot->run_ms)
            run_ms[which].insert(run_ms[which].end(), times.begin(), times.end());
        runs_done += robot->runs_done;
        runs_failed += robot->runs_failed;
        if (!robot->failure.empty()) failure = robot->name + " " + robot->failure;
        sent += figures.sent.size();
        for (const auto& id : figures.sent) {
            const auto it = figures.finals.find(id);
            if (it == figures.finals.end())
                ++finals_missing;
            else if (it->second > 1)
                ++finals_twice;
        }
        const LogCheck check = check_log(*robot, figures.sent);
        executed += check.lines;
        lost += check.lost;
        duplicated += check.duplicated;
        unknown += check.unknown;
        endpoint_duplicates += robot->endpoint.duplicates();
        // The simulator's own history says the same as the endpoint's log.
        if (robot->simulated.history().size() != check.lines) ++history_mismatch;
    }
    for (auto& robot : fleet) {
        robot->controller.disconnect();
        robot->endpoint.stop();
        robot->simulated.shutdown();
    }
    std::filesystem::remove_all(logs);

    const Stats rt = stats_of(round_trip);
    const Stats ls = stats_of(link);
    // Each use case's mean run time, against the same use case with the first fleet size.
    std::map<std::size_t, double> mean_run;
    double slowdown = 1.0;
    std::string run_times;
    for (const auto& [which, times] : run_ms) {
        double sum = 0;
        for (const double ms : times) sum += ms;
        mean_run[which] = sum / static_cast<double>(times.size());
        if (const auto it = baseline_run_ms.find(which); it != baseline_run_ms.end())
            slowdown = std::max(slowdown, mean_run[which] / it->second);
        run_times += (run_times.empty() ? "" : ", ") + use_cases[which].name + " " +
                     std::to_string(static_cast<int>(mean_run[which])) + " ms";
    }
    const bool exact = lost == 0 && duplicated == 0 && unknown == 0 && finals_missing == 0 &&
                       finals_twice == 0 && history_mismatch == 0;
    const bool paced = slowdown <= SUSTAIN_SLOWDOWN;
    const bool sustained =
        runs_failed == 0 && exact && ls.p99 <= SUSTAIN_LINK_P99_MS && paced && runs_done > 0;
    std::printf(
        "fleet %4d robots: %6.1f runs/s (%ld done, %ld failed), mean run %s (slowdown x%.2f), %6.0f "
        "commands/s, "
        "round trip p50 %.1f ms p99 %.1f ms, link share p50 %.2f ms p99 %.2f ms max %.1f ms; "
        "robots' logs: %zu executed for %zu sent, lost %zu, duplicated %zu, unknown %zu, results missing "
        "%zu, "
        "results twice %zu, simulator history differs on %zu robots (redeliveries dropped by the robots "
        "%zu); "
        "CPU %.2f cores (broker %.2f), RSS %.0f MB (broker %.1f MB); load %s -> %s; %s\n",
        robots, static_cast<double>(runs_done) / elapsed, runs_done, runs_failed, run_times.c_str(), slowdown,
        static_cast<double>(sent) / elapsed, rt.p50, rt.p99, ls.p50, ls.p99, ls.max, executed, sent, lost,
        duplicated, unknown, finals_missing, finals_twice, history_mismatch, endpoint_duplicates,
        (cpu + broker_cpu) / elapsed, broker_cpu / elapsed, rss_mb, broker_rss_mb, load_before.c_str(),
        load_after.c_str(), sustained ? "SUSTAINED" : "NOT sustained");
    if (!failure.empty()) std::printf("  last failed run: %s\n", failure.c_str());
    std::fflush(stdout);
    return {robots, mean_run, sustained};
}

std::vector<int> parse_list(const std::string& text) {
    std::vector<int> out;
    std::stringstream list(text);
    for (std::string item; std::getline(list, item, ',');) out.push_back(std::stoi(item));
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    int commands = 5000;
    std::vector<int> fleet_sizes{1, 10, 50, 100, 200};
    double seconds = 10;
    int command_ms = 100;
    int move_ms = 300;
    bool round_trip = true;
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        const bool has_value = i + 1 < argc;
        if (flag == "--no-round-trip") {
            round_trip = false;
        } else if (flag == "--commands" && has_value) {
            commands = std::stoi(argv[++i]);
        } else if (flag == "--seconds" && has_value) {
            seconds = std::stod(argv[++i]);
        } else if (flag == "--fleet" && has_value) {
            fleet_sizes = parse_list(argv[++i]);
        } else if (flag == "--command-ms" && has_value) {
            command_ms = std::stoi(argv[++i]);
        } else if (flag == "--move-ms" && has_value) {
            move_ms = std::stoi(argv[++i]);
        } else {
            std::cerr << "usage: bench_robot_links [--commands N] [--fleet 1,10,50,100] [--seconds S] "
                         "[--command-ms MS] [--move-ms MS] [--no-round-trip]\n";
            return 2;
        }
    }
    try {
        if (round_trip) bench_round_trip(commands);
        if (fleet_sizes.empty()) return 0;
        std::vector<UseCase> use_cases;
        for (const std::string name : {"announcer", "videocall"}) {
            auto loaded = executor::load_mission(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/" +
                                                 name + ".yaml");
            if (!loaded.ok()) throw std::runtime_error("cannot load the " + name + " use case");
            use_cases.push_back({name, std::move(loaded.value())});
        }
        sim::Scenario scenario;
        scenario.default_duration = Millis(command_ms);
        scenario.durations["move"] = Millis(move_ms);
        std::printf(
            "fleet: use cases announcer + videocall in turn, simulated command %d ms, move %d ms, window "
            "%.0f s; "
            "sustained = every run reaches its goals, the robots' logs show every command exactly once, link "
            "share p99 <= %.0f ms, mean run time <= %.2f x one robot alone\n",
            command_ms, move_ms, seconds, SUSTAIN_LINK_P99_MS, SUSTAIN_SLOWDOWN);
        std::map<std::size_t, double> baseline;
        for (const int size : fleet_sizes) {
            const FleetFigures figures = bench_fleet(size, seconds, use_cases, scenario, baseline);
            if (baseline.empty()) baseline = figures.mean_run_ms;  // the first (smallest) size sets the pace
        }
    } catch (const std::exception& error) {
        std::cerr << "bench_robot_links: " << error.what() << "\n";
        return 1;
    }
    return 0;
}
