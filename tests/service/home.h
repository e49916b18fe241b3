// Test support for the service: a project folder made of the examples' use
// cases and the CLARC profile (copied, real files), a service.yaml, and the
// simulated robot in virtual time.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "robot/clock.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "service/mission.h"
#include "service/service.h"

namespace optio::service::testing {

// 2026-12-17T00:00:00Z: the compressed days start at midnight.
inline constexpr Time DAY = 1'797'465'600'000;
[[nodiscard]] constexpr Time at(int hour, int minute) {
    return DAY + (hour * 60LL + minute) * 60'000;
}

// The compressed days' service.yaml: the announcer preempts, the call queues, charging when idle
// and first when the battery is below 20.
inline constexpr const char* HOME_DAY_SERVICE = R"(usecases:
  announcer: {priority: 5, policy: preempt, estimate: 10m}
  videocall: {priority: 3, policy: queue, estimate: 15m}
  reminder: {priority: 2, policy: queue, estimate: 10m, label: medication round}
  charge: {estimate: 5m}
idle:
  usecase: charge
  when: battery_level < 20
)";

// Their robot: moves take 2 min, the battery drops to 15 at 15:00.
inline constexpr const char* HOME_DAY_SCENARIO = R"(durations:
  default: 10s
  print: 1s
  move: 2m
  say: 50s
variables:
  battery_level: 80
events:
  - when: {at: 54000s}
    set: {battery_level: 15}
)";

// A fresh folder with usecases/{announcer,videocall,reminder,charge}.yaml,
// robots/clarc and the given service.yaml text.
[[nodiscard]] std::filesystem::path make_home(const std::string& name, const std::string& service_yaml);
[[nodiscard]] std::string source_dir();
// A second profile in `home`: robots/talker, a copy of clarc that talks but cannot move.
void add_talker_profile(const std::filesystem::path& home);

// A simulated robot on the virtual clock, with a scenario text.
struct SimRobot {
    SimRobot(robot::Clock& clock, const std::string& scenario_yaml);
    std::unique_ptr<robot::sim::SimulatedRobot> sim;
    std::unique_ptr<robot::SimLink> link;
};

// The events of `service`, collected by a subscriber.
struct EventLog {
    std::vector<ServiceEvent> events;
    void attach(Service& service);
    [[nodiscard]] std::vector<std::string> of(const std::string& kind) const;  // messages
    [[nodiscard]] std::string text() const;                                    // every line, for failures
    // Index of the first event of `kind` whose message contains `part`, or -1.
    [[nodiscard]] int find(const std::string& kind, const std::string& part) const;
};

// A service for the project at `home` on `clock` (its epoch DAY), its events
// collected in `log` when given; null (and the reason on stderr) if it cannot open.
[[nodiscard]] std::unique_ptr<Service> open_service(const std::filesystem::path& home, robot::Clock& clock,
                                                    EventLog* log = nullptr);
// The home's robot profile `profile` for a robot: true when the service takes it.
[[nodiscard]] bool add_robot(Service& service, const std::string& name, robot::RobotLink& link,
                             const std::filesystem::path& home, const std::string& profile = "clarc");

}  // namespace optio::service::testing
