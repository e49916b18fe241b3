#include "planner/heuristics/relaxed_units.h"

#include <algorithm>

namespace optio::planner::heuristics {

RelaxedTask build_relaxed_task(const GroundTask& task, bool use_costs) {
    RelaxedTask r;
    r.precondition_of.resize(task.fact_count());
    r.achievers.resize(task.fact_count());
    r.numeric_writers.resize(task.numeric_count());
    auto add_unit = [&](RelaxedUnit unit) {
        std::sort(unit.precondition.begin(), unit.precondition.end());
        unit.precondition.erase(std::unique(unit.precondition.begin(), unit.precondition.end()),
                                unit.precondition.end());
        const auto id = static_cast<std::uint32_t>(r.units.size());
        for (FactId f : unit.precondition) r.precondition_of[f.index()].push_back(id);
        for (FactId f : unit.add) r.achievers[f.index()].push_back(id);
        for (const NumericEffect* e : unit.numeric_effects) {
            auto& writers = r.numeric_writers[e->variable.index()];
            if (writers.empty() || writers.back() != id) writers.push_back(id);
        }
        if (unit.precondition.empty()) r.no_precondition.push_back(id);
        r.units.push_back(std::move(unit));
    };
    for (std::size_t i = 0; i < task.actions.size(); ++i) {
        const GroundAction& a = task.actions[i];
        const double cost = use_costs ? a.cost : (a.is_step() ? 1.0 : 0.0);
        RelaxedUnit main;
        main.action = OperatorId(i);
        main.precondition = a.precondition.positive;
        for (const NumericCondition& c : a.precondition.numeric) main.numeric_precondition.push_back(&c);
        main.add = a.add;
        for (const NumericEffect& e : a.numeric) main.numeric_effects.push_back(&e);
        main.cost = cost;
        for (const ConditionalEffect& ce : a.conditional) {
            RelaxedUnit unit;
            unit.action = OperatorId(i);
            unit.precondition = a.precondition.positive;
            unit.precondition.insert(unit.precondition.end(), ce.condition.positive.begin(),
                                     ce.condition.positive.end());
            unit.numeric_precondition = main.numeric_precondition;
            for (const NumericCondition& c : ce.condition.numeric) unit.numeric_precondition.push_back(&c);
            unit.add = ce.add;
            for (const NumericEffect& e : ce.numeric) unit.numeric_effects.push_back(&e);
            unit.cost = cost;
            if (!unit.add.empty() || !unit.numeric_effects.empty()) add_unit(std::move(unit));
        }
        if (!main.add.empty() || !main.numeric_effects.empty()) add_unit(std::move(main));
    }
    // Negative literals are ignored, as for actions (negation as failure widens the relaxation).
    for (const GroundAxiom& axiom : task.axioms) {
        RelaxedUnit unit;
        unit.axiom = true;
        unit.precondition = axiom.body.positive;
        for (const NumericCondition& c : axiom.body.numeric) unit.numeric_precondition.push_back(&c);
        unit.add = {axiom.head};
        unit.cost = 0.0;
        add_unit(std::move(unit));
    }
    return r;
}

}  // namespace optio::planner::heuristics
