#include "executor/belief.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace optio::executor {

namespace {

constexpr double EPSILON = 1e-9;
// Sensed keeps atoms and functions in one set; a function's key starts with this.
constexpr std::uint32_t FUNCTION_MARK = 0xffffffffu;

AtomKey key_of(std::uint32_t symbol, const std::vector<pddl::ObjectId>& args) {
    AtomKey key;
    key.symbols.reserve(args.size() + 1);
    key.symbols.push_back(symbol);
    for (const auto arg : args) key.symbols.push_back(arg.value());
    return key;
}

std::vector<pddl::ObjectId> args_of(const AtomKey& key) {
    std::vector<pddl::ObjectId> args;
    for (std::size_t i = 1; i < key.symbols.size(); ++i) args.emplace_back(key.symbols[i]);
    return args;
}

std::string number_text(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

const char* const COMPARATOR_NAMES[] = {"<", "<=", "=", ">=", ">"};

// `a comparator b` within EPSILON, as PDDL conditions and goals are judged.
bool compare(double a, pddl::Comparator comparator, double b) {
    switch (comparator) {
        case pddl::Comparator::less: return a < b - EPSILON;
        case pddl::Comparator::less_equal: return a <= b + EPSILON;
        case pddl::Comparator::equal: return std::fabs(a - b) <= EPSILON;
        case pddl::Comparator::greater_equal: return a >= b - EPSILON;
        case pddl::Comparator::greater: return a > b + EPSILON;
    }
    return false;
}

}  // namespace

std::size_t AtomKeyHash::operator()(const AtomKey& key) const noexcept {
    std::size_t hash = 1469598103934665603ull;
    for (const auto symbol : key.symbols) hash = (hash ^ symbol) * 1099511628211ull;
    return hash;
}

Belief::Belief(const pddl::Domain& domain, const pddl::Problem& problem)
    : domain_(domain), problem_(problem) {
    for (const auto& atom : problem.init) facts_.insert(key_of(atom.predicate.value(), atom.args));
    for (const auto& fluent : problem.init_fluents)
        values_[key_of(fluent.function.value(), fluent.args)] = fluent.value;
}

bool Belief::holds(const pddl::GroundAtom& atom) const {
    return facts_.count(key_of(atom.predicate.value(), atom.args)) != 0;
}

bool Belief::add(const pddl::GroundAtom& atom) {
    return facts_.insert(key_of(atom.predicate.value(), atom.args)).second;
}

bool Belief::remove(const pddl::GroundAtom& atom) {
    return facts_.erase(key_of(atom.predicate.value(), atom.args)) != 0;
}

std::optional<double> Belief::value(pddl::FunctionId function,
                                    const std::vector<pddl::ObjectId>& args) const {
    const auto it = values_.find(key_of(function.value(), args));
    if (it == values_.end()) return std::nullopt;
    return it->second;
}

void Belief::set(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args, double value) {
    values_[key_of(function.value(), args)] = value;
}

std::vector<pddl::ObjectId> Belief::ground(const std::vector<pddl::Term>& terms,
                                           const std::vector<pddl::ObjectId>& binding) const {
    std::vector<pddl::ObjectId> out;
    out.reserve(terms.size());
    for (const auto& term : terms)
        out.push_back(term.is_variable() ? binding[term.variable_id().index()] : term.object_id());
    return out;
}

const std::vector<pddl::TypeId>& Belief::variable_types(pddl::VariableId variable) const {
    return (*variables_)[variable.index()].types;
}

std::optional<double> Belief::evaluate(pddl::ExpressionId id, const pddl::Formulas& formulas,
                                       const std::vector<pddl::ObjectId>& binding) const {
    const auto& node = formulas.at(id);
    auto child = [&](std::size_t i) { return evaluate(node.children[i], formulas, binding); };
    switch (node.kind) {
        case pddl::ExpressionKind::number: return node.value;
        case pddl::ExpressionKind::fluent: return value(node.function, ground(node.args, binding));
        case pddl::ExpressionKind::add:
        case pddl::ExpressionKind::multiply: {
            double total = node.kind == pddl::ExpressionKind::add ? 0.0 : 1.0;
            for (std::size_t i = 0; i < node.children.size(); ++i) {
                const auto value = child(i);
                if (!value) return std::nullopt;
                total = node.kind == pddl::ExpressionKind::add ? total + *value : total * *value;
            }
            return total;
        }
        case pddl::ExpressionKind::subtract:
        case pddl::ExpressionKind::divide: {
            const auto a = child(0);
            const auto b = child(1);
            if (!a || !b) return std::nullopt;
            if (node.kind == pddl::ExpressionKind::subtract) return *a - *b;
            if (std::fabs(*b) < EPSILON) return std::nullopt;
            return *a / *b;
        }
        case pddl::ExpressionKind::negate: {
            const auto a = child(0);
            if (!a) return std::nullopt;
            return -*a;
        }
        case pddl::ExpressionKind::total_time: return std::nullopt;
    }
    return std::nullopt;
}

bool Belief::quantified(const pddl::ConditionNode& node, const pddl::Formulas& formulas,
                        std::vector<pddl::ObjectId>& binding, bool universal) const {
    // Enumerate the bound variables' values one after the other (odometer order).
    std::vector<std::vector<pddl::ObjectId>> domains;
    for (const auto variable : node.bound) {
        std::vector<pddl::ObjectId> candidates;
        const auto& wanted = variable_types(variable);
        for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
            const auto& object = problem_.objects[o];
            bool fits = wanted.empty();
            for (const auto type : object.types) {
                for (const auto want : wanted) fits = fits || domain_.is_subtype(type, want);
            }
            if (fits) candidates.emplace_back(o);
        }
        if (candidates.empty()) return universal;
        domains.push_back(std::move(candidates));
    }
    std::vector<std::size_t> position(domains.size(), 0);
    while (true) {
        for (std::size_t i = 0; i < domains.size(); ++i)
            binding[node.bound[i].index()] = domains[i][position[i]];
        const bool value = satisfies(node.children[0], formulas, binding);
        if (universal && !value) return false;
        if (!universal && value) return true;
        std::size_t i = 0;
        while (i < position.size() && ++position[i] == domains[i].size()) position[i++] = 0;
        if (i == position.size()) break;
    }
    return universal;
}

bool Belief::satisfies(pddl::ConditionId id, const pddl::Formulas& formulas,
                       std::vector<pddl::ObjectId>& binding) const {
    if (!id.valid()) return true;
    const auto& node = formulas.at(id);
    switch (node.kind) {
        case pddl::ConditionKind::truth: return true;
        case pddl::ConditionKind::atom:
            return facts_.count(key_of(node.predicate.value(), ground(node.args, binding))) != 0;
        case pddl::ConditionKind::equality: {
            const auto args = ground(node.args, binding);
            return args.size() == 2 && args[0] == args[1];
        }
        case pddl::ConditionKind::compare: {
            const auto a = evaluate(node.lhs, formulas, binding);
            const auto b = evaluate(node.rhs, formulas, binding);
            if (!a || !b) return false;  // an undefined fluent makes the comparison false
            return compare(*a, node.comparator, *b);
        }
        case pddl::ConditionKind::negation: return !satisfies(node.children[0], formulas, binding);
        case pddl::ConditionKind::conjunction:
            return std::all_of(node.children.begin(), node.children.end(),
                               [&](auto child) { return satisfies(child, formulas, binding); });
        case pddl::ConditionKind::disjunction:
            return std::any_of(node.children.begin(), node.children.end(),
                               [&](auto child) { return satisfies(child, formulas, binding); });
        case pddl::ConditionKind::implication:
            return !satisfies(node.children[0], formulas, binding) ||
                   satisfies(node.children[1], formulas, binding);
        case pddl::ConditionKind::exists: return quantified(node, formulas, binding, false);
        case pddl::ConditionKind::forall: return quantified(node, formulas, binding, true);
    }
    return false;
}

bool Belief::applicable(const pddl::PlanStep& step) const {
    const auto& action = domain_.action(step.action);
    std::vector<pddl::ObjectId> binding(action.variables.size());
    std::copy(step.args.begin(), step.args.end(), binding.begin());
    variables_ = &action.variables;
    return satisfies(action.precondition, domain_.formulas, binding);
}

bool Belief::goal_holds() const {
    std::vector<pddl::ObjectId> binding(problem_.goal_variables.size());
    variables_ = &problem_.goal_variables;
    return satisfies(problem_.goal, problem_.formulas, binding);
}

void Belief::collect(pddl::EffectId id, std::vector<pddl::ObjectId>& binding,
                     std::vector<pddl::GroundAtom>& adds, std::vector<pddl::GroundAtom>& dels,
                     std::vector<pddl::FluentValue>& values) const {
    if (!id.valid()) return;
    const auto& node = domain_.formulas.at(id);
    switch (node.kind) {
        case pddl::EffectKind::conjunction:
            for (const auto child : node.children) collect(child, binding, adds, dels, values);
            return;
        case pddl::EffectKind::add: adds.push_back({node.predicate, ground(node.args, binding), {}}); return;
        case pddl::EffectKind::del: dels.push_back({node.predicate, ground(node.args, binding), {}}); return;
        case pddl::EffectKind::when:
            if (satisfies(node.condition, domain_.formulas, binding))
                collect(node.children[0], binding, adds, dels, values);
            return;
        case pddl::EffectKind::forall: {
            std::vector<std::vector<pddl::ObjectId>> domains;
            for (const auto variable : node.bound) {
                std::vector<pddl::ObjectId> candidates;
                for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
                    bool fits = variable_types(variable).empty();
                    for (const auto type : problem_.objects[o].types) {
                        for (const auto want : variable_types(variable))
                            fits = fits || domain_.is_subtype(type, want);
                    }
                    if (fits) candidates.emplace_back(o);
                }
                if (candidates.empty()) return;
                domains.push_back(std::move(candidates));
            }
            std::vector<std::size_t> position(domains.size(), 0);
            while (true) {
                for (std::size_t i = 0; i < domains.size(); ++i)
                    binding[node.bound[i].index()] = domains[i][position[i]];
                collect(node.children[0], binding, adds, dels, values);
                std::size_t i = 0;
                while (i < position.size() && ++position[i] == domains[i].size()) position[i++] = 0;
                if (i == position.size()) break;
            }
            return;
        }
        case pddl::EffectKind::assign:
        case pddl::EffectKind::increase:
        case pddl::EffectKind::decrease:
        case pddl::EffectKind::scale_up:
        case pddl::EffectKind::scale_down: {
            const auto args = ground(node.args, binding);
            const auto operand = evaluate(node.value, domain_.formulas, binding);
            if (!operand) return;
            const auto current = value(node.function, args);
            double result = *operand;
            if (node.kind != pddl::EffectKind::assign) {
                if (!current) return;  // changing an undefined fluent leaves it undefined
                switch (node.kind) {
                    case pddl::EffectKind::increase: result = *current + *operand; break;
                    case pddl::EffectKind::decrease: result = *current - *operand; break;
                    case pddl::EffectKind::scale_up: result = *current * *operand; break;
                    case pddl::EffectKind::scale_down: result = *current / *operand; break;
                    default: break;
                }
            }
            values.push_back({node.function, args, result, {}});
            return;
        }
    }
}

void Sensed::note(const pddl::GroundAtom& atom) {
    keys_.insert(key_of(atom.predicate.value(), atom.args));
}

void Sensed::note(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args) {
    auto key = key_of(function.value(), args);
    key.symbols.insert(key.symbols.begin(), FUNCTION_MARK);
    keys_.insert(std::move(key));
}

bool Sensed::covers(const pddl::GroundAtom& atom) const {
    return keys_.count(key_of(atom.predicate.value(), atom.args)) != 0;
}

bool Sensed::covers(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args) const {
    auto key = key_of(function.value(), args);
    key.symbols.insert(key.symbols.begin(), FUNCTION_MARK);
    return keys_.count(key) != 0;
}

BeliefChanges Belief::apply(const pddl::PlanStep& step, const Sensed& sensed) {
    const auto& action = domain_.action(step.action);
    std::vector<pddl::ObjectId> binding(action.variables.size());
    std::copy(step.args.begin(), step.args.end(), binding.begin());
    variables_ = &action.variables;
    std::vector<pddl::GroundAtom> adds;
    std::vector<pddl::GroundAtom> dels;
    std::vector<pddl::FluentValue> values;
    collect(action.effect, binding, adds, dels, values);
    BeliefChanges changes;
    auto overruled = [&](const pddl::GroundAtom& atom) {
        if (!sensed.covers(atom)) return false;
        if (std::find(changes.overruled.begin(), changes.overruled.end(), atom) == changes.overruled.end())
            changes.overruled.push_back(atom);
        return true;
    };
    for (const auto& atom : dels) {
        if (overruled(atom)) continue;
        const bool re_added = std::find(adds.begin(), adds.end(), atom) != adds.end();
        if (!re_added && remove(atom)) changes.deleted.push_back(atom);
    }
    for (const auto& atom : adds) {
        if (overruled(atom)) continue;
        if (add(atom)) changes.added.push_back(atom);
    }
    for (const auto& fluent : values) {
        if (sensed.covers(fluent.function, fluent.args)) {
            changes.overruled_values.push_back(fluent);
            continue;
        }
        set(fluent.function, fluent.args, fluent.value);
        changes.fluents.push_back(fluent);
    }
    return changes;
}

std::vector<pddl::GroundAtom> Belief::facts() const {
    std::vector<AtomKey> keys(facts_.begin(), facts_.end());
    std::sort(keys.begin(), keys.end(),
              [](const AtomKey& a, const AtomKey& b) { return a.symbols < b.symbols; });
    std::vector<pddl::GroundAtom> out;
    out.reserve(keys.size());
    for (const auto& key : keys) out.push_back({pddl::PredicateId(key.symbols[0]), args_of(key), {}});
    return out;
}

std::vector<pddl::FluentValue> Belief::fluents() const {
    std::vector<std::pair<AtomKey, double>> entries(values_.begin(), values_.end());
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.first.symbols < b.first.symbols; });
    std::vector<pddl::FluentValue> out;
    out.reserve(entries.size());
    for (const auto& [key, value] : entries)
        out.push_back({pddl::FunctionId(key.symbols[0]), args_of(key), value, {}});
    return out;
}

std::string Belief::to_string(const pddl::GroundAtom& atom) const {
    std::string out = "(" + domain_.predicate(atom.predicate).name;
    for (const auto arg : atom.args) out += " " + problem_.object(arg).name;
    return out + ")";
}

std::string Belief::to_string(const pddl::FluentValue& fluent) const {
    std::string out = "(" + domain_.function(fluent.function).name;
    for (const auto arg : fluent.args) out += " " + problem_.object(arg).name;
    return out + ") = " + number_text(fluent.value);
}

std::string Belief::explain_numeric_goal(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args,
                                         pddl::Comparator comparator, double goal) const {
    const auto current = value(function, args);
    if (current && compare(*current, comparator, goal)) return {};
    std::string term = "(" + domain_.function(function).name;
    for (const auto arg : args) term += " " + problem_.object(arg).name;
    term += ")";
    return std::string("(") + COMPARATOR_NAMES[static_cast<int>(comparator)] + " " + term + " " +
           number_text(goal) + "), " + term + " is " + (current ? number_text(*current) : "undefined");
}

std::string Belief::to_string(const pddl::PlanStep& step) const {
    std::string out = "(" + domain_.action(step.action).name;
    for (const auto arg : step.args) out += " " + problem_.object(arg).name;
    return out + ")";
}

std::string Belief::term_text(const pddl::Term& term, const std::vector<pddl::ObjectId>& binding) const {
    const auto object = term.is_variable() ? binding[term.variable_id().index()] : term.object_id();
    return object.valid() && object.index() < problem_.objects.size() ? problem_.object(object).name : "?";
}

std::string Belief::condition_text(pddl::ConditionId id, const pddl::Formulas& formulas,
                                   const std::vector<pddl::ObjectId>& binding) const {
    const auto& node = formulas.at(id);
    switch (node.kind) {
        case pddl::ConditionKind::atom: {
            std::string out = "(" + domain_.predicate(node.predicate).name;
            for (const auto& term : node.args) out += " " + term_text(term, binding);
            return out + ")";
        }
        case pddl::ConditionKind::negation:
            return "(not " + condition_text(node.children[0], formulas, binding) + ")";
        case pddl::ConditionKind::equality:
            return "(= " + term_text(node.args[0], binding) + " " + term_text(node.args[1], binding) + ")";
        case pddl::ConditionKind::compare: {
            const auto a = evaluate(node.lhs, formulas, binding);
            const auto b = evaluate(node.rhs, formulas, binding);
            return std::string("(") + COMPARATOR_NAMES[static_cast<int>(node.comparator)] + " " +
                   (a ? number_text(*a) : "undefined") + " " + (b ? number_text(*b) : "undefined") + ")";
        }
        default: return "(condition)";
    }
}

std::string Belief::explain(pddl::ConditionId id, const pddl::Formulas& formulas,
                            std::vector<pddl::ObjectId>& binding) const {
    if (!id.valid() || satisfies(id, formulas, binding)) return {};
    const auto& node = formulas.at(id);
    if (node.kind == pddl::ConditionKind::conjunction) {
        for (const auto child : node.children) {
            auto text = explain(child, formulas, binding);
            if (!text.empty()) return text;
        }
    }
    if (node.kind == pddl::ConditionKind::forall && node.bound.size() == 1) {
        // Name the instance that fails: (forall (?p) (not (call_cancelled ?p))) -> (not (call_cancelled
        // patient01)).
        const auto variable = node.bound.front();
        for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
            bool fits = variable_types(variable).empty();
            for (const auto type : problem_.objects[o].types) {
                for (const auto want : variable_types(variable))
                    fits = fits || domain_.is_subtype(type, want);
            }
            if (!fits) continue;
            binding[variable.index()] = pddl::ObjectId(o);
            auto text = explain(node.children[0], formulas, binding);
            if (!text.empty()) return text;
        }
    }
    return condition_text(id, formulas, binding);
}

std::string Belief::explain_step(const pddl::PlanStep& step) const {
    const auto& action = domain_.action(step.action);
    std::vector<pddl::ObjectId> binding(action.variables.size());
    std::copy(step.args.begin(), step.args.end(), binding.begin());
    variables_ = &action.variables;
    return explain(action.precondition, domain_.formulas, binding);
}

std::string Belief::explain_goal() const {
    std::vector<pddl::ObjectId> binding(problem_.goal_variables.size());
    variables_ = &problem_.goal_variables;
    return explain(problem_.goal, problem_.formulas, binding);
}

}  // namespace optio::executor
