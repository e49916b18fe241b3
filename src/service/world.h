// Facts carried between missions on one robot.
//
// Each run starts from its problem's initial state. On a robot that has
// already done things, that state is stale: the robot is not at its base any
// more. So a run starts from:
//   1. the mission's own last belief when it is resumed (it was preempted or
//      paused), else the problem's initial state;
//   2. with the facts of the *world predicates* (service.yaml `world:`,
//      default robot_at) replaced by those the robot's last run believed,
//      when every one of them names objects this problem has.
// Facts are text as the belief writes them: "(robot_at hall_call)" and
// "(battery_level) = 15".
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "executor/belief.h"
#include "executor/mission.h"

namespace optio::service {

[[nodiscard]] std::vector<std::string> belief_facts(const executor::Belief& belief);

struct StartingState {
    std::vector<std::string> base;   // replaces the whole initial state when not empty
    std::vector<std::string> world;  // the robot's world facts
    std::set<std::string> world_predicates;
};

// A copy of `mission` whose problem starts from `state`. `notes` gets a line
// for each world predicate that could not be carried over, and why.
[[nodiscard]] executor::Mission starting_from(const executor::Mission& mission, const StartingState& state,
                                              std::vector<std::string>& notes);

// The facts of the world predicates among `facts`.
[[nodiscard]] std::vector<std::string> world_facts(const std::vector<std::string>& facts,
                                                   const std::set<std::string>& world_predicates);

}  // namespace optio::service
