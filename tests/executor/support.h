// Test support for the executor: a breadth-first PlanSource over the lifted
// model (a stand-in for the embedded planner in loop tests; tiny tasks only)
// and a Mission read from fixture files plus the CLARC robot profile.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "executor/executor.h"
#include "executor/mission.h"
#include "executor/plan_source.h"

namespace optio::executor::testing {

class BreadthFirstSource final : public PlanSource {
public:
    PlanAttempt plan(const Belief& belief, const GoalSet& goals) override;
    [[nodiscard]] std::string describe() const override { return "breadth-first test planner"; }
    int calls = 0;
};

struct Fixture {
    Mission mission;
};

// Reads `<name>_domain.pddl`, `<name>_problem.pddl` and `<name>.rules` from tests/executor/fixtures.
[[nodiscard]] Mission fixture_mission(const std::string& name);

[[nodiscard]] std::string clarc_dir();
[[nodiscard]] std::string fixtures_dir();

// "name(arg, arg)" per command the robot received, in order.
[[nodiscard]] std::vector<std::string> command_lines(const std::vector<RunEvent>& events);

}  // namespace optio::executor::testing
