#include "sim_run.h"

#include <sstream>
#include <stdexcept>

#include "executor/planner_source.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"
#include "support.h"

namespace optio::executor::testing {

SimRun run_on_sim(const Mission& mission, const std::string& scenario_file) {
    robot::sim::Scenario scenario;
    if (!scenario_file.empty()) {
        auto read = robot::sim::read_scenario_file(scenario_file);
        if (!read.ok()) throw std::runtime_error(format_diagnostics(read.diagnostics()));
        scenario = std::move(read).value();
    }
    robot::VirtualClock clock;
    std::ostringstream robot_out;
    robot::sim::SimulatedRobot robot(clock, std::move(scenario), &robot_out);
    robot::SimLink link(robot);
    auto source = ReplannerSource::create(mission);
    if (!source.ok()) throw std::runtime_error(format_diagnostics(source.diagnostics()));
    Execution execution(mission, **source, link, clock);
    SimRun run;
    execution.subscribe([&](const RunEvent& event) {
        run.events.push_back(event);
        if (event.kind == EventKind::facts_changed) {
            for (const auto& fact : event.added) robot.observe_fact(fact);
        }
        if (event.kind == EventKind::action_done) run.actions_done.push_back(event.action);
    });
    run.result = execution.run();
    run.commands = command_lines(run.events);
    run.robot_output = robot_out.str();
    return run;
}

}  // namespace optio::executor::testing
