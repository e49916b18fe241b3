// A run of the announcer fixture on the simulated robot in virtual time,
// with every event kept and the stop requests that reach the robot counted
// (for the executor tests of issue 17's hardening).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "executor/executor.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "support.h"

namespace optio::executor::testing {

// The simulator's link, counting the stop requests that reach it.
class CountingLink final : public robot::RobotLink {
public:
    explicit CountingLink(robot::sim::SimulatedRobot& robot) : inner_(robot) {}
    void set_event_handler(std::function<void(const robot::RobotEvent&)> handler) override {
        inner_.set_event_handler(std::move(handler));
    }
    void connect() override { inner_.connect(); }
    void send(const robot::LowCommand& command) override { inner_.send(command); }
    void stop() override {
        ++stops;
        inner_.stop();
    }
    void disconnect() override { inner_.disconnect(); }
    [[nodiscard]] std::string describe() const override { return "counting simulator"; }
    int stops = 0;

private:
    robot::SimLink inner_;
};

struct FixtureRun {
    explicit FixtureRun(const std::string& scenario_yaml)
        : mission(fixture_mission("announcer")),
          robot(clock, scenario(scenario_yaml), &robot_out),
          link(robot),
          execution(mission, planner, link, clock) {
        execution.subscribe([this](const RunEvent& event) { events.push_back(event); });
    }
    static robot::sim::Scenario scenario(const std::string& yaml) {
        auto read = robot::sim::read_scenario(yaml, "<test scenario>");
        if (!read.ok()) throw std::runtime_error(format_diagnostics(read.diagnostics()));
        return std::move(read).value();
    }
    [[nodiscard]] std::vector<const RunEvent*> of(EventKind kind) const {
        std::vector<const RunEvent*> out;
        for (const auto& event : events)
            if (event.kind == kind) out.push_back(&event);
        return out;
    }
    Mission mission;
    robot::VirtualClock clock;
    std::ostringstream robot_out;
    robot::sim::SimulatedRobot robot;
    CountingLink link;
    BreadthFirstSource planner;
    Execution execution;
    std::vector<RunEvent> events;
};

}  // namespace optio::executor::testing
