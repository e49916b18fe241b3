#include "planner/planner.h"

#include <algorithm>
#include <chrono>
#include <new>
#include <optional>

#include "planner/grounding.h"
#include "planner/landmarks.h"
#include "planner/mutexes.h"
#include "planner/plan_improvement.h"
#include "planner/solving.h"
#if OPTIO_HAVE_PDDL_VALIDATOR
#include "pddl/validator.h"
#endif

namespace optio::planner {

const char* to_string(PlanStatus status) {
    switch (status) {
        case PlanStatus::solved: return "solved";
        case PlanStatus::unsolvable: return "unsolvable";
        case PlanStatus::no_plan_found: return "no_plan_found";
        case PlanStatus::time_limit: return "time_limit";
        case PlanStatus::memory_limit: return "memory_limit";
        case PlanStatus::input_error: return "input_error";
        case PlanStatus::planner_error: return "planner_error";
    }
    return "planner_error";
}

pddl::Plan to_plan(const GroundTask& task, const std::vector<OperatorId>& operators) {
    pddl::Plan plan;
    const GroundAction* first = nullptr;  // a first half waiting for its second half
    for (OperatorId op : operators) {
        const GroundAction& a = task.actions[op.index()];
        if (a.artificial()) continue;
        if (a.part == ActionPart::first_half) {
            first = &a;
            continue;
        }
        pddl::PlanStep step{a.schema, a.args, {}};
        if (a.part == ActionPart::second_half && first != nullptr) {
            for (std::size_t i = 0; i < step.args.size() && i < first->args.size(); ++i)
                if (!step.args[i].valid()) step.args[i] = first->args[i];
            first = nullptr;
        }
        plan.steps.push_back(std::move(step));
    }
    return plan;
}

std::optional<Clock::time_point> deadline_of(const PlanOptions& options, Clock::time_point start) {
    if (!options.time_limit_seconds) return std::nullopt;
    return start + std::chrono::duration_cast<Clock::duration>(
                       std::chrono::duration<double>(*options.time_limit_seconds));
}

namespace {

// h_max costs one pass over the actions per evaluation, so the shortening
// budget shrinks with the task: 1,500 expansions at 32 actions (the paper's
// use cases need at most 31), 150 at 330, 25 at 2000. Counted in expansions,
// so the outcome stays deterministic. (At 1,000,000 it doubled to tripled the
// whole time of 20 ms benchmark tasks, against Metric-FF's median time.)
constexpr std::uint64_t SHORTEN_WORK = 50'000;  // expansions x ground actions

// What one h_max evaluation walks: the actions, and the axioms (relaxed units too).
std::size_t relaxed_size(const GroundTask& task) {
    return task.actions.size() + task.axioms.size();
}

std::uint64_t shortening_budget(const GroundTask& task) {
    const std::uint64_t actions = std::max<std::uint64_t>(1, relaxed_size(task));
    return std::min<std::uint64_t>(SHORTEN_MAX_EXPANSIONS, SHORTEN_WORK / actions);
}

PlanStatus status_of(SearchOutcome outcome) {
    switch (outcome) {
        case SearchOutcome::solved: return PlanStatus::solved;
        case SearchOutcome::unsolvable: return PlanStatus::unsolvable;
        case SearchOutcome::gave_up: return PlanStatus::no_plan_found;
        case SearchOutcome::time_limit: return PlanStatus::time_limit;
        case SearchOutcome::memory_limit: return PlanStatus::memory_limit;
    }
    return PlanStatus::planner_error;
}

double plan_cost(const GroundTask& task, const std::vector<OperatorId>& plan) {
    double cost = 0.0;
    for (OperatorId op : plan) {
        const GroundAction& a = task.actions[op.index()];
        cost += !a.is_step() ? 0.0 : (task.has_costs ? a.cost : 1.0);
    }
    return cost;
}

// Replays the plan on the ground task: a cheap self-check independent of the
// heuristics (the lifted validator is the real check, below).
bool replays(const GroundTask& task, const State& initial, const Condition& goal,
             const std::vector<OperatorId>& plan) {
    State s = initial;
    for (OperatorId op : plan) {
        if (!applicable(task.actions[op.index()], s)) return false;
        s = successor(task, task.actions[op.index()], s);
    }
    return holds(goal, s);
}

void validate(const pddl::Domain& domain, const pddl::Problem& problem, PlanResult& result) {
#if OPTIO_HAVE_PDDL_VALIDATOR
    const pddl::ValidationReport report = pddl::validate_plan(domain, problem, *result.plan);
    if (!report.valid) {
        result.status = PlanStatus::planner_error;
        result.diagnostics.error("planner.invalid-plan", SourceSpan{problem.file},
                                 "the plan found does not pass the validator: " + report.reason);
        result.diagnostics.append(report.diagnostics);
        result.plan.reset();
        return;
    }
    result.cost = report.cost;
    result.plan->cost = report.cost;
#else
    (void)domain;
    (void)problem;
    (void)result;
#endif
}

// Whether no plan is shorter than `found`, by h^2's layered bound: then the
// shortening A* could not find a strictly cheaper plan, and is not run (the
// plan returned is the same). Unit-cost tasks only: the bound counts steps.
bool provably_shortest(const GroundTask& task, const State& initial, const Condition& goal,
                       const SearchResult& found, const std::shared_ptr<PreparedSearch>& prepared) {
    // Halves (ActionPart) are two ground actions per step: the bound counts ground actions.
    if (task.has_costs || goal.positive.empty() || !task.pending_facts.empty()) return false;
    // A disjunctive goal adds an artificial step (cost 0) to every plan; a
    // shortest one needs only one of them.
    const bool artificial = std::any_of(task.actions.begin(), task.actions.end(),
                                        [](const GroundAction& a) { return a.artificial(); });
    const auto steps = static_cast<std::size_t>(found.cost) + (artificial ? 1 : 0);
    const std::vector<MutexUnit> own = prepared ? std::vector<MutexUnit>{} : mutex_units(task);
    const std::vector<MutexUnit>& units = prepared ? prepared_mutex_units(prepared->landmarks()) : own;
    const auto bound = plan_length_bound(task, units, initial, goal.positive, steps);
    return bound >= steps;
}

// Every search of one solve counts in the run's statistics.
void add_search_statistics(PlanStatistics& total, const SearchResult& search) {
    total.expansions += search.statistics.expansions;
    total.evaluations += search.statistics.evaluations;
    total.generated += search.statistics.generated;
    total.search_seconds += search.statistics.seconds;
}

// A later search (shortening, anytime restart) replaces the best plan only if strictly cheaper.
void keep_if_cheaper(const GroundTask& task, SearchResult candidate, SearchResult& best) {
    if (candidate.outcome != SearchOutcome::solved) return;
    candidate.cost = plan_cost(task, candidate.plan);
    if (candidate.cost < best.cost) best = std::move(candidate);
}

}  // namespace

// Search (with optional anytime improvement), self-check, validation.
void solve(const GroundTask& task, const State& initial, const Condition& goal, const PlanOptions& options,
           std::optional<Clock::time_point> deadline, const pddl::Domain& domain,
           const pddl::Problem& problem, PlanResult& result, std::shared_ptr<PreparedSearch> prepared) {
    SearchOptions so;
    so.prepared = std::move(prepared);
    so.algorithm = options.algorithm;
    so.weight = options.weight;
    so.deadline = deadline;
    so.memory_limit_mb = options.memory_limit_mb;
    SearchResult best = run_search(task, initial, goal, so);
    add_search_statistics(result.statistics, best);
    result.status = status_of(best.outcome);
    if (best.outcome != SearchOutcome::solved) return;
    best.cost = plan_cost(task, best.plan);

    if (options.shorten_small_tasks && options.algorithm != SearchAlgorithm::astar &&
        relaxed_size(task) <= SHORTEN_MAX_ACTIONS &&
        // The pair bound knows nothing of axioms: with them, always try to shorten.
        (!task.axioms.empty() || !provably_shortest(task, initial, goal, best, so.prepared))) {
        // Only strictly cheaper plans pass the bound; exhausting it proves the first plan optimal.
        SearchOptions shorter = so;
        shorter.algorithm = SearchAlgorithm::astar;
        shorter.cost_bound = best.cost;
        shorter.max_expansions = shortening_budget(task);
        SearchResult better = run_search(task, initial, goal, shorter);
        add_search_statistics(result.statistics, better);
        keep_if_cheaper(task, std::move(better), best);
    }
    if (options.anytime_seconds && *options.anytime_seconds > 0 &&
        options.algorithm != SearchAlgorithm::astar) {
        // LAMA-style restarts: weighted A* at falling weights, bounded by the best cost so far.
        auto stop = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(*options.anytime_seconds));
        if (deadline && *deadline < stop) stop = *deadline;
        for (double w : {5.0, 3.0, 2.0, 1.5, 1.0}) {
            if (Clock::now() >= stop) break;
            SearchOptions again = so;
            again.algorithm = SearchAlgorithm::wastar;
            again.weight = w;
            again.deadline = stop;
            again.cost_bound = best.cost;
            SearchResult better = run_search(task, initial, goal, again);
            add_search_statistics(result.statistics, better);
            keep_if_cheaper(task, std::move(better), best);
        }
    }
    if (options.improve_plans && options.algorithm != SearchAlgorithm::astar) {
        // The prepared successor generator if there is one (the replanner's), else one of its own.
        std::optional<SuccessorGenerator> own;
        const bool reuse = so.prepared && so.prepared->serves(task, goal);
        if (!reuse) own.emplace(task);
        const SuccessorGenerator& generator = reuse ? so.prepared->generator() : *own;
        best.plan = improve_plan(task, generator, initial, goal, std::move(best.plan));
        best.cost = plan_cost(task, best.plan);
    }
    if (!replays(task, initial, goal, best.plan)) {
        result.status = PlanStatus::planner_error;
        result.diagnostics.error("planner.internal", SourceSpan{problem.file},
                                 "search returned a plan that does not replay on the ground task");
        return;
    }
    result.plan = to_plan(task, best.plan);
    result.cost = best.cost;
    result.plan->cost = best.cost;
    if (options.validate) validate(domain, problem, result);
}

void fill_task_statistics(const GroundTask& task, PlanStatistics& s) {
    s.facts = task.fact_count();
    s.actions = task.actions.size();
    s.numeric_variables = task.numeric_count();
    s.axioms = task.axioms.size();
}

PlanResult grounding_failure(const Result<GroundTask>& grounded) {
    PlanResult result;
    result.diagnostics = grounded.diagnostics();
    const bool timeout = std::any_of(grounded.diagnostics().begin(), grounded.diagnostics().end(),
                                     [](const Diagnostic& d) { return d.code == "planner.time-limit"; });
    result.status = timeout ? PlanStatus::time_limit : PlanStatus::input_error;
    return result;
}

PlanResult EmbeddedPlanner::plan(const pddl::Domain& domain, const pddl::Problem& problem,
                                 const PlanOptions& options) {
    const auto start = Clock::now();
    const auto deadline = deadline_of(options, start);
    PlanResult result;
    try {
        GroundingOptions go;
        go.deadline = deadline;
        Result<GroundTask> grounded = ground(domain, problem, go);
        const double grounding = std::chrono::duration<double>(Clock::now() - start).count();
        if (!grounded.ok()) {
            result = grounding_failure(grounded);
        } else {
            const GroundTask& task = grounded.value();
            fill_task_statistics(task, result.statistics);
            if (task.goal_impossible) {
                result.status = PlanStatus::unsolvable;
            } else {
                solve(task, initial_state(task), task.goal, options, deadline, domain, problem, result);
            }
        }
        result.statistics.grounding_seconds = grounding;
    } catch (const std::bad_alloc&) {
        result = PlanResult{};
        result.status = PlanStatus::memory_limit;
        result.diagnostics.error("planner.memory-limit", SourceSpan{problem.file}, "out of memory");
    }
    result.statistics.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.statistics.peak_memory_mb = peak_memory_mb();
    return result;
}

pddl::ConditionId add_goal_conjunction(pddl::Problem& problem, const GoalSpec& goal,
                                       pddl::ConditionId first) {
    pddl::ConditionNode conjunction;
    conjunction.kind = pddl::ConditionKind::conjunction;
    if (first.valid()) conjunction.children.push_back(first);
    const auto atom_node = [&problem](const pddl::GroundAtom& atom) {
        pddl::ConditionNode node;
        node.kind = pddl::ConditionKind::atom;
        node.predicate = atom.predicate;
        for (const pddl::ObjectId arg : atom.args) node.args.push_back(pddl::Term::object(arg));
        return problem.formulas.add(std::move(node));
    };
    for (const pddl::GroundAtom& atom : goal.atoms) conjunction.children.push_back(atom_node(atom));
    for (const pddl::GroundAtom& atom : goal.negated) {
        pddl::ConditionNode negation;
        negation.kind = pddl::ConditionKind::negation;
        negation.children.push_back(atom_node(atom));
        conjunction.children.push_back(problem.formulas.add(std::move(negation)));
    }
    for (const NumericGoal& numeric : goal.numeric) {
        pddl::ExpressionNode fluent;
        fluent.kind = pddl::ExpressionKind::fluent;
        fluent.function = numeric.function;
        for (const pddl::ObjectId arg : numeric.args) fluent.args.push_back(pddl::Term::object(arg));
        pddl::ExpressionNode number;
        number.kind = pddl::ExpressionKind::number;
        number.value = numeric.value;
        pddl::ConditionNode compare;
        compare.kind = pddl::ConditionKind::compare;
        compare.comparator = numeric.comparator;
        compare.lhs = problem.formulas.add(std::move(fluent));
        compare.rhs = problem.formulas.add(std::move(number));
        conjunction.children.push_back(problem.formulas.add(std::move(compare)));
    }
    return problem.formulas.add(std::move(conjunction));
}

}  // namespace optio::planner
