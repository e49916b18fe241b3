// Replanner: one grounding, plans from any state and goal (see planner.h).
#include <unordered_map>
#include <unordered_set>

#include "planner/grounding.h"
#include "planner/planner.h"
#include "planner/solving.h"

namespace optio::planner {

// ---------------------------------------------------------------- replanning

Result<Replanner> Replanner::create(const pddl::Domain& domain, const pddl::Problem& problem,
                                    PlanOptions options) {
    Replanner replanner(domain, problem, options);
    GroundingOptions go;
    if (options.time_limit_seconds) go.deadline = deadline_of(options, Clock::now());
    Result<GroundTask> grounded = ground(domain, problem, go);
    if (!grounded.ok()) return Result<Replanner>(grounded.diagnostics());
    replanner.task_ = std::make_unique<GroundTask>(std::move(grounded).value());
    return replanner;
}

namespace {

// The problem with `atoms`/`fluents` as its initial state and `goal` (if any) as its goal.
pddl::Problem restate(const pddl::Problem& base, const GroundingIndex& index,
                      const std::vector<pddl::GroundAtom>& atoms,
                      const std::vector<pddl::FluentValue>& fluents, const std::optional<GoalSpec>& goal) {
    pddl::Problem p = base;
    std::vector<pddl::GroundAtom> init;
    // Static atoms the caller did not list keep their initial truth.
    std::unordered_set<std::string> given;
    for (const pddl::GroundAtom& a : atoms) given.insert(symbol_key(a.predicate.value(), a.args));
    for (const pddl::GroundAtom& a : base.init)
        if (index.static_predicate[a.predicate.index()] &&
            !given.count(symbol_key(a.predicate.value(), a.args)))
            init.push_back(a);
    init.insert(init.end(), atoms.begin(), atoms.end());
    p.init = std::move(init);
    std::unordered_map<std::string, std::size_t> position;
    for (std::size_t i = 0; i < p.init_fluents.size(); ++i)
        position[symbol_key(p.init_fluents[i].function.value(), p.init_fluents[i].args)] = i;
    for (const pddl::FluentValue& v : fluents) {
        auto it = position.find(symbol_key(v.function.value(), v.args));
        if (it != position.end())
            p.init_fluents[it->second].value = v.value;
        else
            p.init_fluents.push_back(v);
    }
    if (goal) {
        pddl::ConditionNode conjunction;
        conjunction.kind = pddl::ConditionKind::conjunction;
        auto atom_node = [&](const pddl::GroundAtom& a) {
            pddl::ConditionNode n;
            n.kind = pddl::ConditionKind::atom;
            n.predicate = a.predicate;
            for (pddl::ObjectId o : a.args) n.args.push_back(pddl::Term::object(o));
            return p.formulas.add(std::move(n));
        };
        for (const pddl::GroundAtom& a : goal->atoms) conjunction.children.push_back(atom_node(a));
        for (const pddl::GroundAtom& a : goal->negated) {
            pddl::ConditionNode n;
            n.kind = pddl::ConditionKind::negation;
            n.children.push_back(atom_node(a));
            conjunction.children.push_back(p.formulas.add(std::move(n)));
        }
        for (const NumericGoal& g : goal->numeric) {
            pddl::ExpressionNode f;
            f.kind = pddl::ExpressionKind::fluent;
            f.function = g.function;
            for (pddl::ObjectId o : g.args) f.args.push_back(pddl::Term::object(o));
            pddl::ExpressionNode value;
            value.kind = pddl::ExpressionKind::number;
            value.value = g.value;
            pddl::ConditionNode n;
            n.kind = pddl::ConditionKind::compare;
            n.comparator = g.comparator;
            n.lhs = p.formulas.add(std::move(f));
            n.rhs = p.formulas.add(std::move(value));
            conjunction.children.push_back(p.formulas.add(std::move(n)));
        }
        p.goal = p.formulas.add(std::move(conjunction));
        p.goal_variables.clear();
    }
    return p;
}

}  // namespace

PlanResult Replanner::plan_from(const std::vector<pddl::GroundAtom>& atoms,
                                const std::vector<pddl::FluentValue>& fluents,
                                const std::optional<GoalSpec>& goal) {
    const auto start = Clock::now();
    const auto deadline = deadline_of(options_, start);
    PlanResult result;
    const GroundingIndex* index = &task_->index;

    // Does the state (and goal) stay inside the grounded universe?
    bool inside = true;
    std::vector<FactId> facts;
    for (const pddl::GroundAtom& a : atoms) {
        const std::string key = symbol_key(a.predicate.value(), a.args);
        if (index->static_predicate[a.predicate.index()]) {
            if (!index->static_true.count(key)) inside = false;
            continue;
        }
        auto it = index->facts.find(key);
        if (it == index->facts.end())
            inside = false;
        else
            facts.push_back(it->second);
    }
    std::vector<double> values = task_->initial_values;
    for (const pddl::FluentValue& v : fluents) {
        const std::string key = symbol_key(v.function.value(), v.args);
        if (index->static_function[v.function.index()]) {
            auto it = index->static_values.find(key);
            if (it == index->static_values.end() || it->second != v.value) inside = false;
            continue;
        }
        auto it = index->numeric_vars.find(key);
        if (it != index->numeric_vars.end()) values[it->second.index()] = v.value;
    }
    Condition target = task_->goal;
    bool goal_impossible = task_->goal_impossible;
    if (goal) {
        target = Condition{};
        goal_impossible = false;
        for (const pddl::GroundAtom& a : goal->atoms) {
            const std::string key = symbol_key(a.predicate.value(), a.args);
            if (index->static_predicate[a.predicate.index()]) {
                if (!index->static_true.count(key)) goal_impossible = true;
                continue;
            }
            auto it = index->facts.find(key);
            if (it == index->facts.end())
                goal_impossible = true;  // outside the universe: unreachable from inside it
            else
                target.positive.push_back(it->second);
        }
        for (const pddl::GroundAtom& a : goal->negated) {
            const std::string key = symbol_key(a.predicate.value(), a.args);
            if (index->static_predicate[a.predicate.index()]) {
                if (index->static_true.count(key)) goal_impossible = true;
                continue;
            }
            auto it = index->facts.find(key);
            if (it != index->facts.end()) target.negative.push_back(it->second);
        }
        for (const NumericGoal& g : goal->numeric) {
            const std::string key = symbol_key(g.function.value(), g.args);
            auto it = index->numeric_vars.find(key);
            if (it == index->numeric_vars.end()) {
                inside = false;  // not tracked by this grounding: re-ground with the goal
                continue;
            }
            NumericCondition c;
            c.expression.constant = -g.value;
            c.expression.terms.emplace_back(it->second, 1.0);
            c.comparator = g.comparator;
            target.numeric.push_back(std::move(c));
        }
    }

    pddl::Problem stated = restate(problem_, *index, atoms, fluents, goal);
    try {
        if (!inside) {
            GroundingOptions go;
            go.deadline = deadline;
            Result<GroundTask> grounded = ground(*domain_, stated, go);
            if (!grounded.ok()) {
                result = grounding_failure(grounded);
                return result;
            }
            task_ = std::make_unique<GroundTask>(std::move(grounded).value());
            problem_ = stated;
            ++regroundings_;
            index = &task_->index;
            facts = task_->initial_facts;
            values = task_->initial_values;
            target = task_->goal;
            goal_impossible = task_->goal_impossible;
            result.statistics.grounding_seconds = std::chrono::duration<double>(Clock::now() - start).count();
        }
        fill_task_statistics(*task_, result.statistics);
        if (goal_impossible) {
            result.status = PlanStatus::unsolvable;
        } else {
            std::sort(target.positive.begin(), target.positive.end());
            solve(*task_, make_state(*task_, facts, values), target, options_, deadline, *domain_, stated,
                  result);
        }
    } catch (const std::bad_alloc&) {
        result = PlanResult{};
        result.status = PlanStatus::memory_limit;
    }
    result.statistics.regroundings = regroundings_;
    result.statistics.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return result;
}

}  // namespace optio::planner
