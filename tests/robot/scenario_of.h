// A scenario from YAML text, for tests: a bad one throws with its diagnostics.
#pragma once

#include <stdexcept>
#include <string>

#include "robot/sim/scenario.h"

namespace optio::robot::sim::testing {

inline Scenario scenario_of(const std::string& yaml) {
    auto result = read_scenario(yaml);
    if (!result.ok()) throw std::runtime_error(format_diagnostics(result.diagnostics()));
    return std::move(result).value();
}

}  // namespace optio::robot::sim::testing
