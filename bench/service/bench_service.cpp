// bench_service [--robots N] [--missions M] [--latency-runs K] [--days D]
//
// 1. Throughput: N simulated robots (virtual clock), M mission requests
//    (announcer and parameterised video calls); missions accepted per second
//    (each checked against its use case), then scheduled and run to their end
//    per second of wall time.
// 2. Latency: one robot on the wall clock whose commands take no time; from
//    request() to the robot's first command, K times: p50, p99.
// 3. Memory: one robot, a simulated week (virtual clock) of 20 missions a
//    day requested and 3 from its schedule.yaml; the resident set size at
//    the end of each day.
// Prints figures; asserts nothing (docs/benchmarks-service.md).
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <unistd.h>

#include "bench_stats.h"
#include "robot/clock.h"
#include "robot/sim/scenario.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "service/service.h"

namespace fs = std::filesystem;
using namespace optio;
using service::Time;

namespace {

constexpr Time DAY = 1'797'465'600'000;  // 2026-12-17T00:00:00Z

fs::path make_project(const std::string& name) {
    const auto root =
        fs::temp_directory_path() / ("optio-bench-service-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "usecases");
    const fs::path examples = fs::path(OPTIO_SOURCE_DIR) / "examples";
    for (const auto* id : {"announcer", "videocall", "charge"})
        fs::copy_file(examples / "usecases" / (std::string(id) + ".yaml"),
                      root / "usecases" / (std::string(id) + ".yaml"));
    fs::copy(examples / "robots", root / "robots", fs::copy_options::recursive);
    std::ofstream(root / "service.yaml")
        << "usecases:\n  announcer: {priority: 5, policy: preempt, estimate: 10m}\n"
           "  videocall: {priority: 3, estimate: 15m}\n";
    return root;
}

struct Robot {
    std::unique_ptr<robot::sim::SimulatedRobot> sim;
    std::unique_ptr<robot::SimLink> link;
};

Robot make_robot(robot::Clock& clock, const std::string& scenario_text) {
    auto scenario = robot::sim::read_scenario(scenario_text, "bench");
    Robot robot;
    robot.sim = std::make_unique<robot::sim::SimulatedRobot>(clock, std::move(scenario).value());
    robot.link = std::make_unique<robot::SimLink>(*robot.sim);
    return robot;
}

service::MissionRequest request_number(int i, Time start) {
    service::MissionRequest request;
    request.earliest_start = start;
    if (i % 2 == 0) {
        request.use_case = "announcer";
    } else {
        const std::string patient = "p" + std::to_string(i % 40);
        request.use_case = "videocall";
        request.objects = {patient + ":patient"};
        request.init = {"(in_hall " + patient + " hall_tv)", "(current_patient " + patient + ")"};
        request.goals = {"(attended " + patient + ")"};
    }
    return request;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

long rss_kib() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return 0;
}

void throughput(int robots, int missions) {
    const auto project = make_project("throughput");
    robot::VirtualClock clock;
    service::ServiceOptions options;
    options.project = project;
    options.epoch = DAY;
    options.history_path = "-";
    auto service = std::move(service::Service::open(options, clock)).value();
    std::vector<Robot> fleet;
    for (int i = 0; i < robots; ++i)
        fleet.push_back(make_robot(clock, "durations: {default: 1s, move: 30s}\n"));
    for (int i = 0; i < robots; ++i)
        (void)service->add_robot({"r" + std::to_string(i), fleet[static_cast<std::size_t>(i)].link.get(),
                                  (project / "robots" / "clarc").string()});
    const auto accept_start = std::chrono::steady_clock::now();
    int accepted = 0;
    for (int i = 0; i < missions; ++i) accepted += service->request(request_number(i, DAY + 3'600'000)).ok();
    const double accept_s = seconds_since(accept_start);
    const auto run_start = std::chrono::steady_clock::now();
    service->run_until(DAY + 7LL * 24 * 3'600'000);
    const double run_s = seconds_since(run_start);
    int done = 0;
    for (const auto& mission : service->missions()) done += mission.state == service::MissionState::done;
    std::printf(
        "throughput: %d robots, %d requests: %d accepted in %.3f s = %.0f missions/s accepted; "
        "%d done in %.3f s = %.0f missions/s scheduled and run (virtual time)\n",
        robots, missions, accepted, accept_s, accepted / accept_s, done, run_s, done / run_s);
    service.reset();
    fs::remove_all(project);
}

// A link that notes when each command is sent.
class TimedLink final : public robot::RobotLink {
public:
    explicit TimedLink(robot::RobotLink& inner) : inner_(inner) {}
    void set_event_handler(std::function<void(const robot::RobotEvent&)> handler) override {
        inner_.set_event_handler(std::move(handler));
    }
    void connect() override { inner_.connect(); }
    void send(const robot::LowCommand& command) override {
        {
            std::lock_guard lock(mutex_);
            if (!first_) first_ = std::chrono::steady_clock::now();
        }
        changed_.notify_all();
        inner_.send(command);
    }
    void stop() override { inner_.stop(); }
    void disconnect() override { inner_.disconnect(); }
    [[nodiscard]] std::string describe() const override { return inner_.describe(); }
    void arm() {
        std::lock_guard lock(mutex_);
        first_.reset();
    }
    std::chrono::steady_clock::time_point wait_first() {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, std::chrono::seconds(30), [&] { return first_.has_value(); });
        return first_.value_or(std::chrono::steady_clock::now());
    }

private:
    robot::RobotLink& inner_;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::optional<std::chrono::steady_clock::time_point> first_;
};

void latency(int runs) {
    const auto project = make_project("latency");
    robot::SystemClock clock;
    service::ServiceOptions options;
    options.project = project;
    options.epoch = DAY;
    options.history_path = "-";
    auto service = std::move(service::Service::open(options, clock)).value();
    auto robot = make_robot(clock, "durations: {default: 0ms}\n");
    TimedLink timed(*robot.link);
    (void)service->add_robot({"r0", &timed, (project / "robots" / "clarc").string()});
    std::mutex mutex;
    std::condition_variable finished;
    std::int64_t last_finished = 0;
    service->subscribe([&](const service::ServiceEvent& event) {
        if (event.kind != "finished") return;
        {
            std::lock_guard lock(mutex);
            last_finished = event.mission;
        }
        finished.notify_all();
    });
    service->start();
    std::vector<double> micros;
    for (int i = 0; i < runs; ++i) {
        timed.arm();
        const auto asked = std::chrono::steady_clock::now();
        const auto accepted = service->request(request_number(i, DAY));
        if (!accepted.ok()) continue;
        const auto first = timed.wait_first();
        micros.push_back(bench::micros(first - asked));
        std::unique_lock lock(mutex);
        finished.wait_for(lock, std::chrono::seconds(30), [&] { return last_finished == accepted->id; });
    }
    service->stop();
    std::printf("latency: request -> first command, %zu runs: p50 %.0f us, p99 %.0f us, max %.0f us\n",
                micros.size(), bench::percentile(micros, 0.5), bench::percentile(micros, 0.99),
                bench::max_of(micros));
    service.reset();
    fs::remove_all(project);
}

void week(int days) {
    const auto project = make_project("week");
    // Three occurrences a day come from the schedule, besides the requests.
    std::ofstream(project / "schedule.yaml")
        << "timezone: Europe/Madrid\nentries:\n"
           "  - {id: menu, usecase: announcer, at: \"12:45\"}\n"
           "  - {id: morning, usecase: announcer, at: \"09:00\", deadline: 60m}\n"
           "  - {id: evening, usecase: announcer, at: \"21:00\", deadline: 60m}\n";
    robot::VirtualClock clock;
    service::ServiceOptions options;
    options.project = project;
    options.epoch = DAY;
    auto service = std::move(service::Service::open(options, clock)).value();
    auto robot = make_robot(clock, "durations: {default: 1s, move: 30s}\n");
    (void)service->add_robot({"r0", robot.link.get(), (project / "robots" / "clarc").string()});
    std::printf(
        "memory: one robot, 20 missions a day and 3 from schedule.yaml, run history and store on disk\n");
    for (int day = 0; day < days; ++day) {
        const Time start = DAY + day * 24LL * 3'600'000;
        for (int i = 0; i < 20; ++i)
            (void)service->request(request_number(i, start + (8 + i / 2) * 3'600'000LL));
        service->run_until(start + 24LL * 3'600'000);
        std::printf("  day %d: %zu missions known, RSS %ld KiB\n", day + 1, service->missions().size(),
                    rss_kib());
    }
    service.reset();
    fs::remove_all(project);
}

}  // namespace

int main(int argc, char** argv) {
    int robots = 100, missions = 2000, runs = 200, days = 7;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string flag = argv[i];
        const int value = std::atoi(argv[i + 1]);
        if (flag == "--robots") robots = value;
        if (flag == "--missions") missions = value;
        if (flag == "--latency-runs") runs = value;
        if (flag == "--days") days = value;
    }
    throughput(robots, missions);
    latency(runs);
    week(days);
    return 0;
}
