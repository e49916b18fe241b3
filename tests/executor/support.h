// Test support for the executor: a breadth-first PlanSource over the lifted
// model (a stand-in for the embedded planner in loop tests; tiny tasks only)
// and a Mission read from fixture files plus the CLARC robot profile.
#pragma once

#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "executor/executor.h"
#include "executor/mission.h"
#include "executor/plan_source.h"
#include "robot/clock.h"
#include "robot/sim/simulated_robot.h"
#include "robot/sim_link.h"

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

// The run step by step, for asserting traces: the action of every action_done,
// "observed +(fact)" / "observed -(fact)" / "observed (f) = v" for what the
// low-to-high rules changed, "divergence: <reason>", "replan", "fallback".
[[nodiscard]] std::vector<std::string> step_trace(const std::vector<RunEvent>& events);

// (predicate args...) over the mission's objects.
[[nodiscard]] pddl::GroundAtom atom_of(const Mission& mission, const std::string& predicate,
                                       const std::vector<std::string>& args);

inline const std::string EXAMPLES = std::string(OPTIO_SOURCE_DIR) + "/examples/";

// An example use case (examples/usecases/<use_case>.yaml) planned by the
// embedded planner and run on the simulated robot in virtual time with a
// scenario of examples/scenarios ("" for none). Every event is kept.
struct UseCaseRun {
    UseCaseRun(const std::string& use_case, const std::string& scenario_file, const std::string& problem = {},
               RunOptions options = {});
    [[nodiscard]] std::vector<std::string> commands() const { return command_lines(events); }
    [[nodiscard]] const RunEvent* first(EventKind kind) const;
    [[nodiscard]] std::vector<const RunEvent*> all(EventKind kind) const;
    [[nodiscard]] bool holds(const std::string& predicate, const std::vector<std::string>& args) const;
    Mission mission;
    robot::VirtualClock clock;
    std::ostringstream robot_out;
    std::unique_ptr<robot::sim::SimulatedRobot> robot;
    std::unique_ptr<robot::SimLink> link;
    std::unique_ptr<PlanSource> planner;
    std::unique_ptr<Execution> execution;
    std::vector<RunEvent> events;
};

}  // namespace optio::executor::testing
