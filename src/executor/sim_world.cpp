#include "executor/sim_world.h"

namespace optio::executor {

std::map<std::string, std::set<std::string>> default_sim_world(const Mission& mission) {
    std::map<std::string, std::set<std::string>> world;
    if (!mission.domain || !mission.problem) return world;
    const auto& domain = *mission.domain;
    for (const auto& action : mission.catalogue.low_actions) {
        for (std::size_t i = 0; i < action.parameters.size(); ++i) {
            const std::string& parameter = action.parameters[i].name;
            const auto type = domain.find_type(parameter);
            if (!type) continue;
            std::set<std::string> known;
            for (const auto& object : mission.problem->objects) {
                for (const auto t : object.types) {
                    if (domain.is_subtype(t, *type)) known.insert(object.name);
                }
            }
            if (known.empty()) continue;  // nothing of that type: the world does not say
            for (const auto& rule : mission.rules.high_to_low) {
                for (const auto& low : rule.lows) {
                    if (low.name != action.name || i >= low.args.size()) continue;
                    const auto& terms = low.args[i].terms;
                    if (terms.size() == 1 && terms[0].kind == rules::Term::Kind::literal)
                        known.insert(terms[0].literal.text);
                }
            }
            world[parameter].insert(known.begin(), known.end());
        }
    }
    return world;
}

std::vector<robot::sim::ActionSignature> sim_repertoire(const rules::Catalogue& catalogue) {
    std::vector<robot::sim::ActionSignature> actions;
    actions.reserve(catalogue.low_actions.size());
    for (const auto& action : catalogue.low_actions) {
        robot::sim::ActionSignature signature{action.name, {}};
        for (const auto& parameter : action.parameters) signature.parameters.push_back(parameter.name);
        actions.push_back(std::move(signature));
    }
    return actions;
}

}  // namespace optio::executor
