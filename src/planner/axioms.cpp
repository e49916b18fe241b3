#include "planner/axioms.h"

#include <algorithm>

namespace optio::planner {

AxiomEvaluator::AxiomEvaluator(const GroundTask& task)
    : derived_mask_((task.fact_count() + 63) / 64, 0), watchers_(task.fact_count()) {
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
        rule.fixed.negative = axiom.body.negative;
        rule.fixed.numeric = axiom.body.numeric;
        for (FactId f : axiom.body.positive) {
            if (stratum_of_fact[f.index()] == axiom.stratum) {
                watchers_[f.index()].push_back(id);
                ++rule.recursive_count;
            } else {
                rule.fixed.positive.push_back(f);
            }
        }
        rules_.push_back(std::move(rule));
        strata_.back().last = static_cast<std::uint32_t>(rules_.size());
    }
}

void AxiomEvaluator::evaluate(State& state) const {
    for (std::size_t w = 0; w < derived_mask_.size(); ++w) state.words[w] &= ~derived_mask_[w];
    constexpr std::uint32_t INACTIVE = UINT32_MAX;
    std::vector<std::uint32_t> waiting(rules_.size(), INACTIVE);
    std::vector<FactId> queue;
    auto fire = [&](const Rule& rule) {
        if (state.has(rule.head)) return;
        state.set(rule.head);
        queue.push_back(rule.head);
    };
    for (const Stratum& stratum : strata_) {
        queue.clear();
        for (std::uint32_t r = stratum.first; r < stratum.last; ++r) {
            const Rule& rule = rules_[r];
            if (!holds(rule.fixed, state)) continue;
            waiting[r] = rule.recursive_count;
            if (rule.recursive_count == 0) fire(rule);
        }
        // Facts set above are still queued when every rule of the stratum is counted: none is missed.
        for (std::size_t i = 0; i < queue.size(); ++i)
            for (std::uint32_t r : watchers_[queue[i].index()])
                if (waiting[r] != INACTIVE && --waiting[r] == 0) fire(rules_[r]);
    }
}

void split_axioms(GroundTask& task, std::size_t real_actions,
                  const std::vector<std::uint32_t>& stratum_of_schema) {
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
    if (!task.axioms.empty()) task.axiom_evaluator = std::make_shared<const AxiomEvaluator>(task);
}

}  // namespace optio::planner
