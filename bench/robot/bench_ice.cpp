// Ice link: command round trip on loopback, p50/p99. An IceAgent serves a
// robot that answers at once (the test suite's EchoRobot); an IceLink sends
// one command at a time and waits for its `done` through the callback, so each
// figure is planner -> agent -> robot -> agent -> planner over real Ice TCP.
//   bench_ice [COMMANDS=5000]
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <vector>

#include "broker.h"
#include "robot/ice/ice_agent.h"
#include "robot/ice/ice_link.h"

using namespace optio::robot;
using WallClock = std::chrono::steady_clock;

namespace {

double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    const auto index = static_cast<std::size_t>(p * static_cast<double>(values.size() - 1));
    return values[index];
}

}  // namespace

int main(int argc, char** argv) {
    const int commands = argc > 1 ? std::atoi(argv[1]) : 5000;
    const int warmup = std::max(commands / 10, 10);
    const int port = testing::free_port();

    testing::EchoRobot robot;
    ice::AgentOptions options;
    options.endpoints = "tcp -h 127.0.0.1 -p " + std::to_string(port);
    options.robot = "bench";
    ice::IceAgent agent(options, robot);
    agent.start();

    std::mutex mutex;
    std::condition_variable answered;
    std::string last_done;
    ice::IceLink link(ice::parse_ice_spec("ice:127.0.0.1:" + std::to_string(port)).value());
    link.set_event_handler([&](const RobotEvent& event) {
        if (const auto* result = std::get_if<CommandResult>(&event);
            result && result->outcome != CommandOutcome::accepted) {
            std::lock_guard lock(mutex);
            last_done = result->id;
            answered.notify_all();
        }
    });
    link.connect();

    std::vector<double> micros;
    micros.reserve(static_cast<std::size_t>(commands));
    for (int i = 0; i < warmup + commands; ++i) {
        const std::string id = "b" + std::to_string(i);
        const auto start = WallClock::now();
        link.send(LowCommand{id, "move", {"hall01"}});
        std::unique_lock lock(mutex);
        if (!answered.wait_for(lock, std::chrono::seconds(5), [&] { return last_done == id; })) {
            std::fprintf(stderr, "bench_ice: no answer for %s\n", id.c_str());
            return 1;
        }
        if (i >= warmup)
            micros.push_back(std::chrono::duration<double, std::micro>(WallClock::now() - start).count());
    }
    link.disconnect();
    agent.stop();

    double sum = 0;
    for (double value : micros) sum += value;
    std::printf("Ice command round trip on loopback (%d commands after %d warm-up, one at a time)\n",
                commands, warmup);
    std::printf("  p50 %.3f ms  p90 %.3f ms  p99 %.3f ms  max %.3f ms  mean %.3f ms\n",
                percentile(micros, 0.50) / 1000, percentile(micros, 0.90) / 1000,
                percentile(micros, 0.99) / 1000, *std::max_element(micros.begin(), micros.end()) / 1000,
                sum / static_cast<double>(micros.size()) / 1000);
    std::printf("  executed by the agent: %zu, duplicates: %zu\n", agent.executed().size(),
                agent.duplicates());
    return 0;
}
