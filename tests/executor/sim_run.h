// A mission run to its end on the simulated robot in virtual time, with the
// embedded planner, for tests that assert on what happened.
#pragma once

#include <string>
#include <vector>

#include "executor/executor.h"
#include "executor/mission.h"

namespace optio::executor::testing {

struct SimRun {
    RunResult result;
    std::vector<RunEvent> events;
    std::vector<std::string> commands;      // "name(arg, ...)" as the robot received them
    std::vector<std::string> actions_done;  // "(action args)" per action_done, in order
    std::string robot_output;               // what the simulated robot printed
};

// `scenario_file` empty: a world that does whatever it is told.
[[nodiscard]] SimRun run_on_sim(const Mission& mission, const std::string& scenario_file = {});

}  // namespace optio::executor::testing
