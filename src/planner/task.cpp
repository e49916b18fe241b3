#include "planner/task.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "planner/axioms.h"

namespace optio::planner {

std::string symbol_key(std::uint32_t symbol, const std::vector<pddl::ObjectId>& args) {
    std::string key(4 * (args.size() + 1), '\0');
    std::memcpy(key.data(), &symbol, 4);
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::uint32_t v = args[i].value();
        std::memcpy(key.data() + 4 * (i + 1), &v, 4);
    }
    return key;
}

std::optional<FactId> GroundTask::find_fact(pddl::PredicateId predicate,
                                            const std::vector<pddl::ObjectId>& args) const {
    auto it = index.facts.find(symbol_key(predicate.value(), args));
    if (it == index.facts.end()) return std::nullopt;
    return it->second;
}

std::string GroundTask::fact_name(FactId fact, const pddl::Domain& domain,
                                  const pddl::Problem& problem) const {
    const GroundFact& f = facts[fact.index()];
    if (!f.predicate.valid()) return "(goal-reached)";
    // Predicates past the domain's own name conditions compiled to axioms (planner/condition_axioms.h).
    std::string text =
        f.predicate.index() < domain.predicates.size()
            ? "(" + domain.predicate(f.predicate).name
            : "(optio-condition-" + std::to_string(f.predicate.index() - domain.predicates.size());
    for (pddl::ObjectId arg : f.args) text += " " + problem.object(arg).name;
    return text + ")";
}

State make_state(const GroundTask& task, const std::vector<FactId>& facts,
                 const std::vector<double>& values) {
    State state;
    state.words.assign((task.fact_count() + 63) / 64, 0);
    for (FactId f : facts) state.set(f);
    state.values = values;
    if (task.axiom_evaluator) task.axiom_evaluator->evaluate(state);
    return state;
}

State initial_state(const GroundTask& task) {
    return make_state(task, task.initial_facts, task.initial_values);
}

double evaluate(const LinearExpression& expression, const std::vector<double>& values) {
    double sum = expression.constant;
    for (const auto& [var, coefficient] : expression.terms) sum += coefficient * values[var.index()];
    return sum;
}

static bool compare(double value, pddl::Comparator comparator) {
    switch (comparator) {
        case pddl::Comparator::less: return value < -NUMERIC_EPSILON;
        case pddl::Comparator::less_equal: return value <= NUMERIC_EPSILON;
        case pddl::Comparator::equal: return std::fabs(value) <= NUMERIC_EPSILON;
        case pddl::Comparator::greater_equal: return value >= -NUMERIC_EPSILON;
        case pddl::Comparator::greater: return value > NUMERIC_EPSILON;
    }
    return false;
}

bool holds(const NumericCondition& condition, const std::vector<double>& values) {
    return compare(evaluate(condition.expression, values), condition.comparator);
}

bool holds(const Condition& condition, const State& state) {
    for (FactId f : condition.positive)
        if (!state.has(f)) return false;
    for (FactId f : condition.negative)
        if (state.has(f)) return false;
    for (const NumericCondition& c : condition.numeric)
        if (!holds(c, state.values)) return false;
    return true;
}

bool applicable(const GroundAction& action, const State& state) {
    return holds(action.precondition, state);
}

static double apply_numeric(const NumericEffect& effect, double old_value,
                            const std::vector<double>& values) {
    const double v = evaluate(effect.value, values);
    switch (effect.kind) {
        case NumericEffectKind::assign: return v;
        case NumericEffectKind::increase: return old_value + v;
        case NumericEffectKind::decrease: return old_value - v;
        case NumericEffectKind::scale_up: return old_value * v;
        case NumericEffectKind::scale_down: return v == 0.0 ? old_value : old_value / v;
    }
    return old_value;
}

State successor(const GroundAction& action, const State& state) {
    State next = state;
    // Conditional effects fire on the state before the action (PDDL semantics).
    std::vector<const ConditionalEffect*> firing;
    for (const ConditionalEffect& effect : action.conditional)
        if (holds(effect.condition, state)) firing.push_back(&effect);
    for (FactId f : action.del) next.clear(f);
    for (const ConditionalEffect* effect : firing)
        for (FactId f : effect->del) next.clear(f);
    for (FactId f : action.add) next.set(f);
    for (const ConditionalEffect* effect : firing)
        for (FactId f : effect->add) next.set(f);
    for (const NumericEffect& effect : action.numeric)
        next.values[effect.variable.index()] =
            apply_numeric(effect, state.values[effect.variable.index()], state.values);
    for (const ConditionalEffect* effect : firing)
        for (const NumericEffect& e : effect->numeric)
            next.values[e.variable.index()] =
                apply_numeric(e, state.values[e.variable.index()], state.values);
    return next;
}

State successor(const GroundTask& task, const GroundAction& action, const State& state) {
    State next = successor(action, state);
    if (task.axiom_evaluator) task.axiom_evaluator->evaluate(next);
    return next;
}

bool is_goal(const GroundTask& task, const State& state) {
    return holds(task.goal, state);
}

SuccessorGenerator::SuccessorGenerator(const GroundTask& task) : task_(task), by_trigger_(task.fact_count()) {
    // Trigger each action on its rarest positive precondition, so a state only
    // looks at actions whose most selective fact is true.
    std::vector<std::uint32_t> frequency(task.fact_count(), 0);
    for (const GroundAction& action : task.actions)
        for (FactId f : action.precondition.positive) ++frequency[f.index()];
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
        const auto& positive = task.actions[i].precondition.positive;
        if (positive.empty()) {
            untriggered_.push_back(OperatorId(i));
            continue;
        }
        FactId best = positive.front();
        for (FactId f : positive)
            if (frequency[f.index()] < frequency[best.index()]) best = f;
        by_trigger_[best.index()].push_back(OperatorId(i));
    }
}

void SuccessorGenerator::applicable_operators(const State& state, std::vector<OperatorId>& out) const {
    out.clear();
    for (OperatorId op : untriggered_)
        if (applicable(task_.actions[op.index()], state)) out.push_back(op);
    for (std::size_t w = 0; w < state.words.size(); ++w) {
        std::uint64_t bits = state.words[w];
        while (bits != 0) {
            const int bit = __builtin_ctzll(bits);
            bits &= bits - 1;
            const std::size_t fact = w * 64 + static_cast<std::size_t>(bit);
            for (OperatorId op : by_trigger_[fact])
                if (applicable(task_.actions[op.index()], state)) out.push_back(op);
        }
    }
    // Deterministic order regardless of trigger layout.
    std::sort(out.begin(), out.end());
}

void close_halves(const GroundTask& task, Condition& goal) {
    if (task.pending_facts.empty()) return;
    goal.negative.insert(goal.negative.end(), task.pending_facts.begin(), task.pending_facts.end());
    std::sort(goal.negative.begin(), goal.negative.end());
    goal.negative.erase(std::unique(goal.negative.begin(), goal.negative.end()), goal.negative.end());
}

}  // namespace optio::planner
