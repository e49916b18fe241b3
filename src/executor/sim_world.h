// What the simulated robot's world knows when the scenario does not say
// (`world:`, docs/scenario-format.md): for each low-level action parameter
// named like a type of the use case, the objects of that type, plus every
// literal the rules pass in that place. So `optio run --robot sim` refuses
// move("no_such_place") as a robot with a map would, and still moves to a
// point the rules name without declaring it.
#pragma once

#include <map>
#include <set>
#include <string>

#include "executor/mission.h"
#include "robot/sim/simulated_robot.h"

namespace optio::executor {

[[nodiscard]] std::map<std::string, std::set<std::string>> default_sim_world(const Mission& mission);

// The simulated robot's repertoire from a robot profile's LowActions
// catalogue, so the simulator (`optio run --robot sim`, `optio robot sim`, the
// studio) refuses a command the robot does not have, as a real robot would.
[[nodiscard]] std::vector<robot::sim::ActionSignature> sim_repertoire(const rules::Catalogue& catalogue);

}  // namespace optio::executor
