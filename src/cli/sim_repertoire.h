// The simulated robot's repertoire from a robot profile's LowActions
// catalogue, so `optio run --robot sim` and `optio robot sim` refuse a
// command the robot does not have, as a real robot would.
#pragma once

#include <vector>

#include "robot/sim/simulated_robot.h"
#include "rules/catalogue.h"

namespace optio::cli {

inline std::vector<robot::sim::ActionSignature> sim_repertoire(const rules::Catalogue& catalogue) {
    std::vector<robot::sim::ActionSignature> actions;
    actions.reserve(catalogue.low_actions.size());
    for (const auto& action : catalogue.low_actions) {
        robot::sim::ActionSignature signature{action.name, {}};
        for (const auto& parameter : action.parameters) signature.parameters.push_back(parameter.name);
        actions.push_back(std::move(signature));
    }
    return actions;
}

}  // namespace optio::cli
