#include "executor/exclusion.h"

#include <map>

namespace optio::executor {

ExcludedTask exclude_ground_actions(const pddl::Domain& original, const std::vector<pddl::PlanStep>& steps) {
    auto domain = std::make_shared<pddl::Domain>(original);
    ExcludedTask out;
    std::map<std::size_t, pddl::PredicateId> marker;  // action index -> its exclusion predicate
    for (const auto& step : steps) {
        const std::size_t a = step.action.index();
        auto found = marker.find(a);
        if (found == marker.end()) {
            pddl::Action& action = domain->actions[a];
            std::string name = "optio_excluded_" + action.name;
            while (domain->find_predicate(name)) name += "_";
            pddl::Predicate predicate;
            predicate.name = name;
            predicate.parameters.assign(
                action.variables.begin(),
                action.variables.begin() + static_cast<std::ptrdiff_t>(action.parameter_count));
            const pddl::PredicateId id(domain->predicates.size());
            domain->predicates.push_back(std::move(predicate));

            pddl::ConditionNode excluded;
            excluded.kind = pddl::ConditionKind::atom;
            excluded.predicate = id;
            for (std::size_t i = 0; i < action.parameter_count; ++i)
                excluded.args.push_back(pddl::Term::variable(pddl::VariableId(i)));
            pddl::ConditionNode negation;
            negation.kind = pddl::ConditionKind::negation;
            negation.children.push_back(domain->formulas.add(std::move(excluded)));
            pddl::ConditionNode conjunction;
            conjunction.kind = pddl::ConditionKind::conjunction;
            if (action.precondition.valid()) conjunction.children.push_back(action.precondition);
            conjunction.children.push_back(domain->formulas.add(std::move(negation)));
            action.precondition = domain->formulas.add(std::move(conjunction));
            domain->requirements.add(pddl::Requirement::negative_preconditions);
            found = marker.emplace(a, id).first;
        }
        pddl::GroundAtom atom{found->second, step.args, {}};
        if (std::find(out.atoms.begin(), out.atoms.end(), atom) == out.atoms.end()) out.atoms.push_back(atom);
    }
    out.domain = std::move(domain);
    return out;
}

}  // namespace optio::executor
