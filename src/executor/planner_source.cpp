#include "executor/planner_source.h"

#include <algorithm>
#include <chrono>

namespace optio::executor {

namespace {

PlanAttempt attempt_of(const planner::PlanResult& result, double seconds) {
    PlanAttempt attempt;
    attempt.status = from_planner(result.status);
    attempt.seconds = seconds;
    if (result.plan) attempt.plan = *result.plan;
    if (attempt.status == PlanStatus::found && !result.plan) attempt.status = PlanStatus::error;
    if (!result.diagnostics.empty()) attempt.message = result.diagnostics.items().front().message;
    if (attempt.message.empty() && attempt.status == PlanStatus::unsolvable) {
        attempt.message = "the goals cannot be reached from the current state";
    }
    return attempt;
}

double since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

PlanStatus from_planner(planner::PlanStatus status) {
    switch (status) {
        case planner::PlanStatus::solved: return PlanStatus::found;
        case planner::PlanStatus::unsolvable: return PlanStatus::unsolvable;
        case planner::PlanStatus::no_plan_found: return PlanStatus::no_plan_found;
        case planner::PlanStatus::time_limit: return PlanStatus::time_limit;
        case planner::PlanStatus::memory_limit: return PlanStatus::memory_limit;
        case planner::PlanStatus::input_error:
        case planner::PlanStatus::planner_error: return PlanStatus::error;
    }
    return PlanStatus::error;
}

namespace {

// The predicates the mission's low-to-high rules add or delete in the belief.
std::vector<pddl::PredicateId> observed_predicates(const Mission& mission) {
    std::vector<pddl::PredicateId> out;
    for (const rules::LowToHighRule& rule : mission.rules.low_to_high)
        for (const rules::Effect& effect : rule.effects) {
            if (effect.numeric() || effect.effective_target() != rules::Target::state) continue;
            const auto predicate = mission.domain->find_predicate(effect.name);
            if (predicate && std::find(out.begin(), out.end(), *predicate) == out.end())
                out.push_back(*predicate);
        }
    return out;
}

}  // namespace

Result<std::unique_ptr<ReplannerSource>> ReplannerSource::create(const Mission& mission,
                                                                 planner::PlanOptions options) {
    auto observed = observed_predicates(mission);
    auto replanner = planner::Replanner::create(*mission.domain, *mission.problem, options, observed);
    if (!replanner.ok()) return replanner.diagnostics();
    return std::unique_ptr<ReplannerSource>(
        new ReplannerSource(mission, std::move(replanner).value(), options, std::move(observed)));
}

bool ReplannerSource::exclude(const pddl::PlanStep& step) {
    if (std::find(excluded_.begin(), excluded_.end(), step) != excluded_.end()) return true;
    auto excluded = excluded_;
    excluded.push_back(step);
    ExcludedTask task = exclude_ground_actions(*domain_, excluded);
    pddl::Problem problem = *problem_;
    problem.init.insert(problem.init.end(), task.atoms.begin(), task.atoms.end());
    auto replanner = planner::Replanner::create(*task.domain, problem, options_, observed_);
    if (!replanner.ok()) return false;
    excluded_ = std::move(excluded);
    replanner_ = std::move(replanner).value();
    excluded_task_ =
        std::move(task);  // after the replanner: the old domain lives as long as the old replanner
    return true;
}

PlanAttempt ReplannerSource::plan(const Belief& belief, const GoalSet& goals) {
    const auto start = std::chrono::steady_clock::now();
    std::optional<planner::GoalSpec> goal;
    if (!goals.use_problem_goal || !goals.positive.empty() || !goals.negative.empty() ||
        !goals.numeric.empty()) {
        planner::GoalSpec spec;
        spec.atoms = goals.positive;
        spec.negated = goals.negative;
        spec.numeric = goals.numeric;
        goal = std::move(spec);
    }
    // The belief is the whole truth: a static atom it no longer holds is false
    // (the replanner re-grounds), it does not keep its initial truth.
    // The plan is made first, then timed: as arguments of one call the two would be unordered.
    auto facts = belief.facts();
    facts.insert(facts.end(), excluded_task_.atoms.begin(), excluded_task_.atoms.end());
    const auto result = replanner_.plan_from(facts, belief.fluents(), goal, planner::StateAtoms::complete);
    return attempt_of(result, since(start));
}

ExternalSource::ExternalSource(const Mission& mission, planner::ExternalPlannerConfig config,
                               planner::PlanOptions options)
    : mission_(mission), planner_(config), command_(config.command), options_(options) {}

std::string ExternalSource::describe() const {
    return "external planner `" + command_ + "`";
}

PlanAttempt ExternalSource::plan(const Belief& belief, const GoalSet& goals) {
    const auto start = std::chrono::steady_clock::now();
    auto problem = problem_from(belief, goals);
    problem.init.insert(problem.init.end(), excluded_task_.atoms.begin(), excluded_task_.atoms.end());
    const auto result =
        planner_.plan(excluded_.empty() ? *mission_.domain : *excluded_task_.domain, problem, options_);
    return attempt_of(result, since(start));
}

bool ExternalSource::exclude(const pddl::PlanStep& step) {
    if (std::find(excluded_.begin(), excluded_.end(), step) == excluded_.end()) excluded_.push_back(step);
    excluded_task_ = exclude_ground_actions(*mission_.domain, excluded_);
    return true;
}

pddl::Problem problem_from(const Belief& belief, const GoalSet& goals) {
    pddl::Problem problem = belief.problem();
    problem.init = belief.facts();
    problem.init_fluents = belief.fluents();
    if (goals.use_problem_goal && goals.positive.empty() && goals.negative.empty() && goals.numeric.empty())
        return problem;
    const planner::GoalSpec added{goals.positive, goals.negative, goals.numeric};
    problem.goal = planner::add_goal_conjunction(problem, added,
                                                 goals.use_problem_goal ? problem.goal : pddl::ConditionId{});
    return problem;
}

}  // namespace optio::executor
