// PlanSource: where the executor gets plans from. The task is grounded once
// when the source is made; every call plans from the executor's belief (facts
// and fluent values) towards a goal set, which may be the problem's own goal,
// goals changed by the low-to-high rules, or the use case's fallback. The
// embedded planner's adapter is executor/planner_source.h.
#pragma once

#include <string>
#include <vector>

#include "executor/belief.h"
#include "pddl/ast.h"
#include "pddl/plan.h"
#include "planner/planner.h"

namespace optio::executor {

// A conjunction of literals and numeric goals (a function against a number)
// the run must reach. When `use_problem_goal` is set the problem's goal
// formula is used as written (any PDDL goal); the lists then only hold goals
// added at run time.
struct GoalSet {
    bool use_problem_goal = false;
    std::vector<pddl::GroundAtom> positive;
    std::vector<pddl::GroundAtom> negative;
    std::string label = "goals";  // "goals" or "fallback", for traces
    std::vector<planner::NumericGoal> numeric;
};

[[nodiscard]] bool goal_set_holds(const GoalSet& goals, const Belief& belief);
// The first goal literal that does not hold, as PDDL text, or "" when all hold.
[[nodiscard]] std::string goal_set_explain(const GoalSet& goals, const Belief& belief);

enum class PlanStatus { found, unsolvable, no_plan_found, time_limit, memory_limit, error };

[[nodiscard]] const char* to_string(PlanStatus status);

struct PlanAttempt {
    PlanStatus status = PlanStatus::error;
    pddl::Plan plan;
    std::string message;  // why no plan, in a sentence
    double seconds = 0.0;
};

class PlanSource {
public:
    virtual ~PlanSource() = default;
    [[nodiscard]] virtual PlanAttempt plan(const Belief& belief, const GoalSet& goals) = 0;
    [[nodiscard]] virtual std::string describe() const = 0;
    // Keeps this ground action out of every later plan (executor/exclusion.h);
    // false when this source cannot (the failure policy then goes to the fallback).
    virtual bool exclude(const pddl::PlanStep& step) {
        (void)step;
        return false;
    }
};

}  // namespace optio::executor
