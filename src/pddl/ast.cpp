#include "pddl/ast.h"

#include <algorithm>
#include <array>
#include <utility>

namespace optio::pddl {

namespace {
constexpr std::array<std::pair<Requirement, const char*>, 14> REQUIREMENT_NAMES{{
    {Requirement::strips, ":strips"},
    {Requirement::typing, ":typing"},
    {Requirement::negative_preconditions, ":negative-preconditions"},
    {Requirement::disjunctive_preconditions, ":disjunctive-preconditions"},
    {Requirement::equality, ":equality"},
    {Requirement::existential_preconditions, ":existential-preconditions"},
    {Requirement::universal_preconditions, ":universal-preconditions"},
    {Requirement::quantified_preconditions, ":quantified-preconditions"},
    {Requirement::conditional_effects, ":conditional-effects"},
    {Requirement::adl, ":adl"},
    {Requirement::numeric_fluents, ":numeric-fluents"},
    {Requirement::fluents, ":fluents"},
    {Requirement::action_costs, ":action-costs"},
    {Requirement::derived_predicates, ":derived-predicates"},
}};

template <class Table>
auto find_by_name(const Table& table, std::string_view name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < table.size(); ++i)
        if (table[i].name == name) return i;
    return std::nullopt;
}
}  // namespace

bool Requirements::allows(Requirement r) const {
    if (has(r)) return true;
    switch (r) {
        case Requirement::strips:
        case Requirement::typing:
        case Requirement::negative_preconditions:
        case Requirement::disjunctive_preconditions:
        case Requirement::equality:
        case Requirement::conditional_effects:
        case Requirement::quantified_preconditions: return has(Requirement::adl);
        case Requirement::existential_preconditions:
        case Requirement::universal_preconditions:
            return has(Requirement::adl) || has(Requirement::quantified_preconditions);
        case Requirement::numeric_fluents: return has(Requirement::fluents);
        case Requirement::fluents: return has(Requirement::numeric_fluents);
        default: return false;
    }
}

std::optional<Requirement> requirement_from_name(std::string_view name) {
    for (const auto& [requirement, text] : REQUIREMENT_NAMES)
        if (name == text) return requirement;
    return std::nullopt;
}

const char* requirement_name(Requirement r) {
    for (const auto& [requirement, text] : REQUIREMENT_NAMES)
        if (requirement == r) return text;
    return ":unknown";
}

std::vector<Requirement> all_requirements() {
    std::vector<Requirement> out;
    for (const auto& entry : REQUIREMENT_NAMES) out.push_back(entry.first);
    return out;
}

std::optional<TypeId> Domain::find_type(std::string_view name) const {
    if (auto i = find_by_name(types, name)) return TypeId(*i);
    return std::nullopt;
}
std::optional<PredicateId> Domain::find_predicate(std::string_view name) const {
    if (auto i = find_by_name(predicates, name)) return PredicateId(*i);
    return std::nullopt;
}
std::optional<FunctionId> Domain::find_function(std::string_view name) const {
    if (auto i = find_by_name(functions, name)) return FunctionId(*i);
    return std::nullopt;
}
std::optional<ActionId> Domain::find_action(std::string_view name) const {
    if (auto i = find_by_name(actions, name)) return ActionId(*i);
    return std::nullopt;
}
std::optional<ObjectId> Domain::find_constant(std::string_view name) const {
    if (auto i = find_by_name(constants, name)) return ObjectId(*i);
    return std::nullopt;
}

bool Domain::is_subtype(TypeId type, TypeId ancestor) const {
    // Single-parent chains (nearly every domain) are walked without allocating. Bounded: a cyclic
    // hierarchy is rejected by the reader, but never loop here.
    std::size_t steps = 0;
    for (; steps <= types.size(); ++steps) {
        if (type == ancestor) return true;
        const auto& parents = types[type.index()].parents;
        if (parents.empty()) return false;
        if (parents.size() > 1) break;
        type = parents[0];
    }
    if (steps > types.size()) return false;
    // Several parents: depth-first over the hierarchy, each type visited once.
    std::vector<char> seen(types.size(), 0);
    std::vector<TypeId> stack{type};
    while (!stack.empty()) {
        const TypeId current = stack.back();
        stack.pop_back();
        if (current == ancestor) return true;
        if (seen[current.index()]) continue;
        seen[current.index()] = 1;
        for (TypeId parent : types[current.index()].parents)
            if (!seen[parent.index()]) stack.push_back(parent);
    }
    return false;
}

bool Domain::is_derived(PredicateId id) const {
    return std::any_of(axioms.begin(), axioms.end(), [&](const Axiom& a) { return a.predicate == id; });
}

std::vector<std::size_t> axiom_strata(const Domain& domain) {
    const std::size_t predicates = domain.predicates.size();
    // After reading errors a predicate may be unresolved (invalid id): it is no derived one.
    const auto known = [&](PredicateId id) { return id.valid() && id.index() < predicates; };
    std::vector<char> derived(predicates, 0);
    for (const Axiom& a : domain.axioms) {
        if (!known(a.predicate)) return {};
        derived[a.predicate.index()] = 1;
    }
    // Uses of derived predicates per axiom: (predicate, negative). Explicit stack, no recursion.
    std::vector<std::vector<std::pair<std::size_t, bool>>> uses(domain.axioms.size());
    for (std::size_t i = 0; i < domain.axioms.size(); ++i) {
        std::vector<std::pair<ConditionId, bool>> stack{{domain.axioms[i].condition, false}};
        while (!stack.empty()) {
            const auto [id, negative] = stack.back();
            stack.pop_back();
            if (!id.valid()) continue;
            const ConditionNode& node = domain.formulas.at(id);
            if (node.kind == ConditionKind::atom && known(node.predicate) && derived[node.predicate.index()])
                uses[i].emplace_back(node.predicate.index(), negative);
            for (std::size_t c = 0; c < node.children.size(); ++c) {
                const bool flips = node.kind == ConditionKind::negation ||
                                   node.kind == ConditionKind::forall ||
                                   (node.kind == ConditionKind::implication && c == 0);
                stack.emplace_back(node.children[c], negative || flips);
            }
        }
    }
    // Longest-path relaxation: a stratum above the number of derived predicates means a negative cycle.
    std::vector<std::size_t> level(predicates, 0);
    const std::size_t limit = domain.axioms.size() + 1;
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < domain.axioms.size(); ++i) {
            std::size_t& head = level[domain.axioms[i].predicate.index()];
            for (const auto& [used, negative] : uses[i]) {
                const std::size_t need = level[used] + (negative ? 1 : 0);
                if (need > head) {
                    head = need;
                    changed = true;
                    if (head > limit) return {};
                }
            }
        }
    }
    std::vector<std::size_t> out;
    for (const Axiom& a : domain.axioms) out.push_back(level[a.predicate.index()]);
    return out;
}

std::optional<ObjectId> Problem::find_object(std::string_view name) const {
    if (auto i = find_by_name(objects, name)) return ObjectId(*i);
    return std::nullopt;
}

}  // namespace optio::pddl
