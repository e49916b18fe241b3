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

namespace optio::executor {

[[nodiscard]] std::map<std::string, std::set<std::string>> default_sim_world(const Mission& mission);

}  // namespace optio::executor
