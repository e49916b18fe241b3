#include "service/world.h"

#include <map>
#include <optional>
#include <sstream>

#include "core/text.h"

namespace optio::service {

namespace {

struct ParsedFact {
    std::string name;
    std::vector<std::string> args;
    std::optional<double> value;  // a fluent: "(f a) = 3"
};

std::optional<ParsedFact> parse_fact(const std::string& text) {
    const auto open = text.find('(');
    const auto close = text.find(')');
    if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
    ParsedFact fact;
    std::istringstream words(text.substr(open + 1, close - open - 1));
    if (!(words >> fact.name)) return std::nullopt;
    std::string arg;
    while (words >> arg) fact.args.push_back(to_lower(arg));
    fact.name = to_lower(fact.name);
    const auto equals = text.find('=', close);
    if (equals != std::string::npos) {
        try {
            fact.value = std::stod(text.substr(equals + 1));
        } catch (const std::exception&) {
            return std::nullopt;
        }
    }
    return fact;
}

std::optional<std::vector<pddl::ObjectId>> objects_of(const ParsedFact& fact, const pddl::Problem& problem) {
    std::vector<pddl::ObjectId> ids;
    for (const auto& name : fact.args) {
        const auto id = problem.find_object(name);
        if (!id) return std::nullopt;
        ids.push_back(*id);
    }
    return ids;
}

// Adds `fact` to the problem's initial state; false when a name is unknown here.
bool add_fact(const ParsedFact& fact, const pddl::Domain& domain, pddl::Problem& problem) {
    const auto args = objects_of(fact, problem);
    if (!args) return false;
    if (fact.value) {
        const auto function = domain.find_function(fact.name);
        if (!function) return false;
        problem.init_fluents.push_back(pddl::FluentValue{*function, *args, *fact.value, {}});
        return true;
    }
    const auto predicate = domain.find_predicate(fact.name);
    if (!predicate || domain.predicate(*predicate).parameters.size() != args->size()) return false;
    problem.init.push_back(pddl::GroundAtom{*predicate, *args, {}});
    return true;
}

}  // namespace

std::vector<std::string> belief_facts(const executor::Belief& belief) {
    std::vector<std::string> facts;
    for (const auto& atom : belief.facts()) facts.push_back(belief.to_string(atom));
    for (const auto& fluent : belief.fluents()) facts.push_back(belief.to_string(fluent));
    return facts;
}

std::vector<std::string> world_facts(const std::vector<std::string>& facts,
                                     const std::set<std::string>& world_predicates) {
    std::vector<std::string> out;
    for (const auto& text : facts) {
        const auto fact = parse_fact(text);
        if (fact && world_predicates.count(fact->name)) out.push_back(text);
    }
    return out;
}

executor::Mission starting_from(const executor::Mission& mission, const StartingState& state,
                                std::vector<std::string>& notes) {
    const auto& domain = *mission.domain;
    auto problem = std::make_shared<pddl::Problem>(*mission.problem);
    if (!state.base.empty()) {
        problem->init.clear();
        problem->init_fluents.clear();
        for (const auto& text : state.base) {
            const auto fact = parse_fact(text);
            if (!fact || !add_fact(*fact, domain, *problem))
                notes.push_back("left out " + text + " (unknown here)");
        }
    }
    // World facts, grouped by predicate: a predicate is carried over whole or not at all.
    std::map<std::string, std::vector<ParsedFact>> by_predicate;
    for (const auto& text : state.world) {
        const auto fact = parse_fact(text);
        if (fact && state.world_predicates.count(fact->name)) by_predicate[fact->name].push_back(*fact);
    }
    for (const auto& [name, facts] : by_predicate) {
        const auto predicate = domain.find_predicate(name);
        const auto function = domain.find_function(name);
        if (!predicate && !function) continue;
        bool all_known = true;
        for (const auto& fact : facts) all_known = all_known && objects_of(fact, *problem).has_value();
        if (!all_known) {
            notes.push_back("kept the problem's " + name + " facts: the robot's (" + name +
                            " ...) names an object this use case does not have");
            continue;
        }
        if (predicate) {
            std::erase_if(problem->init,
                          [&](const pddl::GroundAtom& atom) { return atom.predicate == *predicate; });
        }
        if (function) {
            std::erase_if(problem->init_fluents,
                          [&](const pddl::FluentValue& value) { return value.function == *function; });
        }
        for (const auto& fact : facts) (void)add_fact(fact, domain, *problem);
    }
    executor::Mission copy = mission;
    copy.problem = std::move(problem);
    return copy;
}

}  // namespace optio::service
