#include "planner/axioms.h"

#include <algorithm>

namespace optio::planner {

AxiomEvaluator::AxiomEvaluator(const GroundTask& task, const std::vector<char>& derived_predicate)
    : derived_mask_((task.fact_count() + 63) / 64, 0), watchers_(task.fact_count()) {
    for (std::size_t f = 0; f < task.fact_count(); ++f) {
        const pddl::PredicateId p = task.facts[f].predicate;
        if (p.valid() && p.index() < derived_predicate.size() && derived_predicate[p.index()])
            derived_mask_[f >> 6] |= std::uint64_t{1} << (f & 63);
    }
    std::vector<std::uint32_t> stratum_of_fact(task.fact_count(), UINT32_MAX);
    for (const GroundAxiom& axiom : task.axioms) {
        derived_mask_[axiom.head.index() >> 6] |= std::uint64_t{1} << (axiom.head.index() & 63);
        stratum_of_fact[axiom.head.index()] = axiom.stratum;
    }
    rules_.reserve(task.axioms.size());
    for (const GroundAxiom& axiom : task.axioms) {
        if (strata_.empty() || task.axioms[strata_.back().first].stratum != axiom.stratum)
            strata_.push_back(Stratum{static_cast<std::uint32_t>(rules_.size()), 0});
        const auto id = static_cast<std::uint32_t>(rules_.size());
        Rule rule;
        rule.head = axiom.head;
        rule.begin = static_cast<std::uint32_t>(literals_.size());
        for (FactId f : axiom.body.positive) {
            if (stratum_of_fact[f.index()] == axiom.stratum) {
                watchers_[f.index()].push_back(id);
                ++rule.recursive;
            } else {
                literals_.push_back(f);
            }
        }
        rule.negative = static_cast<std::uint32_t>(literals_.size());
        literals_.insert(literals_.end(), axiom.body.negative.begin(), axiom.body.negative.end());
        rule.end = static_cast<std::uint32_t>(literals_.size());
        if (!axiom.body.numeric.empty()) {
            rule.numeric = static_cast<std::uint32_t>(numeric_.size());
            numeric_.push_back(axiom.body.numeric);
        }
        rules_.push_back(rule);
        strata_.back().last = static_cast<std::uint32_t>(rules_.size());
    }
}

bool AxiomEvaluator::fixed_part_holds(const Rule& rule, const State& state) const {
    for (std::uint32_t i = rule.begin; i < rule.negative; ++i)
        if (!state.has(literals_[i])) return false;
    for (std::uint32_t i = rule.negative; i < rule.end; ++i)
        if (state.has(literals_[i])) return false;
    if (rule.numeric != UINT32_MAX)
        for (const NumericCondition& c : numeric_[rule.numeric])
            if (!holds(c, state.values)) return false;
    return true;
}

void AxiomEvaluator::evaluate(State& state) const {
    for (std::size_t w = 0; w < derived_mask_.size(); ++w) state.words[w] &= ~derived_mask_[w];
    constexpr std::uint32_t INACTIVE = UINT32_MAX;
    // Scratch kept per thread: evaluate() runs once per state the search generates.
    thread_local std::vector<std::uint32_t> waiting;
    thread_local std::vector<FactId> queue;
    waiting.assign(rules_.size(), INACTIVE);
    auto fire = [&](const Rule& rule) {
        if (state.has(rule.head)) return;
        state.set(rule.head);
        queue.push_back(rule.head);
    };
    for (const Stratum& stratum : strata_) {
        queue.clear();
        for (std::uint32_t r = stratum.first; r < stratum.last; ++r) {
            const Rule& rule = rules_[r];
            if (!fixed_part_holds(rule, state)) continue;
            waiting[r] = rule.recursive;
            if (rule.recursive == 0) fire(rule);
        }
        // Facts set above are still queued when every rule of the stratum is counted: none is missed.
        for (std::size_t i = 0; i < queue.size(); ++i)
            for (std::uint32_t r : watchers_[queue[i].index()])
                if (waiting[r] != INACTIVE && --waiting[r] == 0) fire(rules_[r]);
    }
}

void split_axioms(GroundTask& task, std::size_t real_actions,
                  const std::vector<std::uint32_t>& stratum_of_schema,
                  const std::vector<char>& derived_predicate) {
    std::vector<GroundAction> actions;
    actions.reserve(task.actions.size());
    for (GroundAction& action : task.actions) {
        if (action.artificial() || action.schema.index() < real_actions) {
            actions.push_back(std::move(action));
            continue;
        }
        GroundAxiom axiom;
        axiom.head = action.add.front();  // a pseudo-action adds its head and nothing else
        axiom.body = std::move(action.precondition);
        axiom.stratum = stratum_of_schema[action.schema.index() - real_actions];
        task.axioms.push_back(std::move(axiom));
    }
    task.actions = std::move(actions);
    std::stable_sort(task.axioms.begin(), task.axioms.end(),
                     [](const GroundAxiom& a, const GroundAxiom& b) { return a.stratum < b.stratum; });
    task.axiom_evaluator = std::make_shared<const AxiomEvaluator>(task, derived_predicate);
}

}  // namespace optio::planner
