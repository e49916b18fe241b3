#include "executor/plan_source.h"

namespace optio::executor {

bool goal_set_holds(const GoalSet& goals, const Belief& belief) {
    return goal_set_explain(goals, belief).empty();
}

std::string goal_set_explain(const GoalSet& goals, const Belief& belief) {
    if (goals.use_problem_goal) {
        auto text = belief.explain_goal();
        if (!text.empty()) return text;
    }
    for (const auto& atom : goals.positive) {
        if (!belief.holds(atom)) return belief.to_string(atom);
    }
    for (const auto& atom : goals.negative) {
        if (belief.holds(atom)) return "(not " + belief.to_string(atom) + ")";
    }
    for (const auto& goal : goals.numeric) {
        auto text = belief.explain_numeric_goal(goal.function, goal.args, goal.comparator, goal.value);
        if (!text.empty()) return text;
    }
    return {};
}

const char* to_string(PlanStatus status) {
    switch (status) {
        case PlanStatus::found: return "found";
        case PlanStatus::unsolvable: return "unsolvable";
        case PlanStatus::no_plan_found: return "no-plan-found";
        case PlanStatus::time_limit: return "time-limit";
        case PlanStatus::memory_limit: return "memory-limit";
        case PlanStatus::error: return "error";
    }
    return "error";
}

}  // namespace optio::executor
