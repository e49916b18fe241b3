#include "pddl/writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace optio::pddl {

namespace {

std::string format_number(double value) {
    if (std::isfinite(value) && value == std::floor(value) && std::fabs(value) < 1e15) {
        const auto integer = static_cast<long long>(value);
        return std::to_string(integer);
    }
    char buffer[64];
    auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (ec != std::errc()) return "0";
    return std::string(buffer, ptr);
}

std::string type_spec(const Domain& domain, const std::vector<TypeId>& types) {
    if (types.size() == 1) return domain.type(types[0]).name;
    std::string out = "(either";
    for (TypeId t : types) out += " " + domain.type(t).name;
    return out + ")";
}

// "a b - t c - u": consecutive entries with the same types share one "- t".
// With a `wrap` indent, each group starts a new line and long groups wrap.
template <class Items>
std::string typed_list(const Domain& domain, const Items& items, std::size_t from, bool typed,
                       const char* wrap = nullptr) {
    std::string out;
    std::size_t on_line = 0;
    bool group_ended = false;
    for (std::size_t i = from; i < items.size(); ++i) {
        if (i > from) {
            if (wrap != nullptr && (group_ended || on_line >= 12)) {
                out += wrap;
                on_line = 0;
            } else {
                out += ' ';
            }
        }
        group_ended = false;
        out += items[i].name;
        ++on_line;
        if (typed && (i + 1 == items.size() || items[i + 1].types != items[i].types)) {
            out += " - " + type_spec(domain, items[i].types);
            group_ended = true;
        }
    }
    return out;
}

bool uses_types(const Domain& domain) {
    return domain.types.size() > 1;
}

class FormulaWriter {
public:
    FormulaWriter(const Domain& domain, const Formulas& formulas, const std::vector<Variable>& variables,
                  const std::vector<Object>& objects)
        : domain_(domain), formulas_(formulas), variables_(variables), objects_(objects) {}

    void term(std::string& out, const Term& t) const {
        out += t.is_variable() ? variables_[t.index].name : objects_[t.index].name;
    }
    void terms(std::string& out, const std::vector<Term>& args) const {
        for (const Term& t : args) {
            out += ' ';
            term(out, t);
        }
    }
    void bound(std::string& out, const std::vector<VariableId>& ids) const {
        out += '(';
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const Variable& v = variables_[ids[i].index()];
            if (i > 0) out += ' ';
            out += v.name;
            const bool last_of_group = i + 1 == ids.size() || variables_[ids[i + 1].index()].types != v.types;
            if (uses_types(domain_) && last_of_group) out += " - " + type_spec(domain_, v.types);
        }
        out += ')';
    }

    // A top-level conjunction puts each conjunct on its own line.
    void condition_top(std::string& out, ConditionId id, const std::string& indent) const {
        const ConditionNode& node = formulas_.at(id);
        if (node.kind != ConditionKind::conjunction) return condition(out, id);
        out += "(and";
        for (ConditionId child : node.children) {
            out += "\n" + indent + "  ";
            condition(out, child);
        }
        out += ")";
    }

    void condition(std::string& out, ConditionId id) const {
        const ConditionNode& node = formulas_.at(id);
        switch (node.kind) {
            case ConditionKind::truth: out += "(and)"; return;
            case ConditionKind::atom:
                out += '(';
                out += domain_.predicate(node.predicate).name;
                terms(out, node.args);
                out += ')';
                return;
            case ConditionKind::equality:
                out += "(=";
                terms(out, node.args);
                out += ')';
                return;
            case ConditionKind::compare:
                out += '(';
                out += comparator(node.comparator);
                out += ' ';
                expression(out, node.lhs);
                out += ' ';
                expression(out, node.rhs);
                out += ')';
                return;
            case ConditionKind::negation:
            case ConditionKind::conjunction:
            case ConditionKind::disjunction:
            case ConditionKind::implication:
                out += node.kind == ConditionKind::negation      ? "(not"
                       : node.kind == ConditionKind::conjunction ? "(and"
                       : node.kind == ConditionKind::disjunction ? "(or"
                                                                 : "(imply";
                for (ConditionId child : node.children) {
                    out += ' ';
                    condition(out, child);
                }
                out += ')';
                return;
            case ConditionKind::exists:
            case ConditionKind::forall:
                out += node.kind == ConditionKind::exists ? "(exists " : "(forall ";
                bound(out, node.bound);
                out += ' ';
                condition(out, node.children[0]);
                out += ')';
                return;
        }
    }

    static const char* comparator(Comparator c) {
        switch (c) {
            case Comparator::less: return "<";
            case Comparator::less_equal: return "<=";
            case Comparator::equal: return "=";
            case Comparator::greater_equal: return ">=";
            case Comparator::greater: return ">";
        }
        return "=";
    }

    void expression(std::string& out, ExpressionId id) const {
        const ExpressionNode& node = formulas_.at(id);
        const char* op = nullptr;
        switch (node.kind) {
            case ExpressionKind::number: out += format_number(node.value); return;
            case ExpressionKind::fluent:
                out += '(';
                out += domain_.function(node.function).name;
                terms(out, node.args);
                out += ')';
                return;
            case ExpressionKind::total_time: out += "(total-time)"; return;
            case ExpressionKind::add: op = "(+"; break;
            case ExpressionKind::subtract:
            case ExpressionKind::negate: op = "(-"; break;
            case ExpressionKind::multiply: op = "(*"; break;
            case ExpressionKind::divide: op = "(/"; break;
        }
        out += op;
        for (ExpressionId child : node.children) {
            out += ' ';
            expression(out, child);
        }
        out += ')';
    }

    void effect_top(std::string& out, EffectId id, const std::string& indent) const {
        const EffectNode& node = formulas_.at(id);
        if (node.kind != EffectKind::conjunction || node.children.empty()) return effect(out, id);
        out += "(and";
        for (EffectId child : node.children) {
            out += "\n" + indent + "  ";
            effect(out, child);
        }
        out += ")";
    }

    void effect(std::string& out, EffectId id) const {
        const EffectNode& node = formulas_.at(id);
        const char* op = nullptr;
        switch (node.kind) {
            case EffectKind::conjunction:
                out += "(and";
                for (EffectId child : node.children) {
                    out += ' ';
                    effect(out, child);
                }
                out += ')';
                return;
            case EffectKind::add:
            case EffectKind::del:
                if (node.kind == EffectKind::del) out += "(not ";
                out += '(';
                out += domain_.predicate(node.predicate).name;
                terms(out, node.args);
                out += ')';
                if (node.kind == EffectKind::del) out += ')';
                return;
            case EffectKind::forall:
                out += "(forall ";
                bound(out, node.bound);
                out += ' ';
                effect(out, node.children[0]);
                out += ')';
                return;
            case EffectKind::when:
                out += "(when ";
                condition(out, node.condition);
                out += ' ';
                effect(out, node.children[0]);
                out += ')';
                return;
            case EffectKind::assign: op = "(assign ("; break;
            case EffectKind::increase: op = "(increase ("; break;
            case EffectKind::decrease: op = "(decrease ("; break;
            case EffectKind::scale_up: op = "(scale-up ("; break;
            case EffectKind::scale_down: op = "(scale-down ("; break;
        }
        out += op;
        out += domain_.function(node.function).name;
        terms(out, node.args);
        out += ") ";
        expression(out, node.value);
        out += ')';
    }

private:
    const Domain& domain_;
    const Formulas& formulas_;
    const std::vector<Variable>& variables_;
    const std::vector<Object>& objects_;
};

std::string requirements_line(const Requirements& requirements) {
    if (requirements.empty()) return {};
    std::string out = "  (:requirements";
    for (Requirement r : all_requirements())
        if (requirements.has(r)) out += std::string(" ") + requirement_name(r);
    return out + ")\n";
}

// The order in which the reader meets the type names of a :types section written with
// `order` (grouped by first parent, then the further parents) equals `order`.
bool reads_back_in_order(const Domain& domain, const std::vector<TypeId>& order) {
    std::vector<char> seen(domain.types.size(), 0);
    seen[0] = 1;
    std::vector<TypeId> met;
    auto meet = [&](TypeId id) {
        if (seen[id.index()]) return;
        seen[id.index()] = 1;
        met.push_back(id);
    };
    auto first_parent = [&](TypeId id) {
        const auto& parents = domain.type(id).parents;
        return parents.empty() ? TypeId(0) : parents[0];
    };
    for (std::size_t i = 0; i < order.size(); ++i) {
        std::size_t j = i;
        while (j + 1 < order.size() && first_parent(order[j + 1]) == first_parent(order[i])) ++j;
        for (std::size_t k = i; k <= j; ++k) meet(order[k]);
        meet(first_parent(order[i]));
        i = j;
    }
    for (TypeId id : order) {
        for (TypeId parent : domain.type(id).parents) meet(parent);
    }
    return met == order;
}

// Parents before children: each time the smallest id whose parents are all placed.
std::vector<TypeId> parents_first(const Domain& domain) {
    std::vector<TypeId> order;
    std::vector<char> placed(domain.types.size(), 0);
    placed[0] = 1;  // object
    while (order.size() + 1 < domain.types.size()) {
        bool progress = false;
        for (std::size_t i = 1; i < domain.types.size() && !progress; ++i) {
            if (placed[i]) continue;
            const auto& parents = domain.types[i].parents;
            if (std::all_of(parents.begin(), parents.end(),
                            [&](TypeId p) { return placed[p.index()] != 0; })) {
                placed[i] = 1;
                order.emplace_back(i);
                progress = true;
            }
        }
        if (!progress) {  // a cycle (the reader cuts them; stay total all the same)
            for (std::size_t i = 1; i < domain.types.size(); ++i) {
                if (!placed[i]) order.emplace_back(i);
            }
            break;
        }
    }
    return order;
}

}  // namespace

std::string write_domain(const Domain& domain) {
    std::string out = "(define (domain " + domain.name + ")\n";
    out += requirements_line(domain.requirements);
    const bool typed = uses_types(domain);
    if (typed) {
        out += "  (:types";
        // The reader numbers types by first appearance, parents included. Declaration (id)
        // order reads back identically when, written that way, every type first appears
        // in id order (the usual case); otherwise parents go before their children (the
        // smallest id whose parents are all written, each time), whose text is a fixed point.
        auto first_parent = [&](TypeId id) {
            const auto& parents = domain.type(id).parents;
            return parents.empty() ? TypeId(0) : parents[0];
        };
        std::vector<TypeId> order;
        for (std::size_t i = 1; i < domain.types.size(); ++i) order.emplace_back(i);
        if (!reads_back_in_order(domain, order)) order = parents_first(domain);
        for (std::size_t i = 0; i < order.size(); ++i) {
            out += i == 0 ? " " : "\n          ";
            const TypeId parent = first_parent(order[i]);
            // Group consecutive types with the same parent on one line.
            std::size_t j = i;
            while (j + 1 < order.size() && first_parent(order[j + 1]) == parent) ++j;
            for (std::size_t k = i; k <= j; ++k) out += domain.type(order[k]).name + " ";
            out += "- " + domain.type(parent).name;
            i = j;
        }
        // Further parents (multiple inheritance) after all types, so ids still follow first appearance.
        for (TypeId id : order) {
            const auto& parents = domain.type(id).parents;
            for (std::size_t p = 1; p < parents.size(); ++p)
                out += "\n          " + domain.type(id).name + " - " + domain.type(parents[p]).name;
        }
        out += ")\n";
    }
    if (!domain.constants.empty())
        out += "  (:constants " + typed_list(domain, domain.constants, 0, typed) + ")\n";
    if (!domain.predicates.empty()) {
        out += "  (:predicates";
        for (const Predicate& p : domain.predicates) {
            out += "\n    (" + p.name;
            if (!p.parameters.empty()) out += " " + typed_list(domain, p.parameters, 0, typed);
            out += ")";
        }
        out += ")\n";
    }
    if (!domain.functions.empty()) {
        out += "  (:functions";
        for (const Function& f : domain.functions) {
            out += "\n    (" + f.name;
            if (!f.parameters.empty()) out += " " + typed_list(domain, f.parameters, 0, typed);
            out += ") - number";
        }
        out += ")\n";
    }
    // Axioms where they were declared among the actions, so the output reads back identically.
    std::size_t next_axiom = 0;
    auto axioms_before = [&](std::size_t actions) {
        for (; next_axiom < domain.axioms.size() && domain.axioms[next_axiom].actions_before <= actions;
             ++next_axiom) {
            const Axiom& axiom = domain.axioms[next_axiom];
            FormulaWriter writer(domain, domain.formulas, axiom.variables, domain.constants);
            std::vector<Variable> parameters(
                axiom.variables.begin(), axiom.variables.begin() + static_cast<long>(axiom.parameter_count));
            out += "  (:derived (" + domain.predicate(axiom.predicate).name;
            if (!parameters.empty()) out += " " + typed_list(domain, parameters, 0, typed);
            out += ")\n    ";
            writer.condition_top(out, axiom.condition, "    ");
            out += ")\n";
        }
    };
    for (std::size_t a = 0; a < domain.actions.size(); ++a) {
        axioms_before(a);
        const Action& action = domain.actions[a];
        FormulaWriter writer(domain, domain.formulas, action.variables, domain.constants);
        out += "  (:action " + action.name + "\n";
        std::vector<Variable> parameters(
            action.variables.begin(), action.variables.begin() + static_cast<long>(action.parameter_count));
        out += "    :parameters (" + typed_list(domain, parameters, 0, typed) + ")";
        if (action.precondition.valid()) {
            out += "\n    :precondition ";
            writer.condition_top(out, action.precondition, "    ");
        }
        if (action.effect.valid()) {
            out += "\n    :effect ";
            writer.effect_top(out, action.effect, "    ");
        }
        out += ")\n";
    }
    axioms_before(domain.actions.size());
    out += ")\n";
    return out;
}

std::string write_problem(const Problem& problem, const Domain& domain) {
    const bool typed = uses_types(domain);
    std::string out = "(define (problem " + problem.name + ")\n";
    out += "  (:domain " + (problem.domain_name.empty() ? domain.name : problem.domain_name) + ")\n";
    out += requirements_line(problem.requirements);
    // A constant the problem repeats in :objects with more types keeps them (it has every type
    // it is given): it is written again there, so that the text reads back the same.
    std::string retyped;
    for (std::size_t i = 0; i < problem.constant_count && i < domain.constants.size(); ++i) {
        if (!typed || problem.objects[i].types == domain.constants[i].types) continue;
        retyped += problem.objects[i].name + " - " + type_spec(domain, problem.objects[i].types) + "\n    ";
    }
    if (problem.objects.size() > problem.constant_count || !retyped.empty()) {
        out += "  (:objects\n    " + retyped;
        out += typed_list(domain, problem.objects, problem.constant_count, typed, "\n    ");
        while (!out.empty() && (out.back() == ' ' || out.back() == '\n')) out.pop_back();
        out += ")\n";
    }
    FormulaWriter writer(domain, problem.formulas, problem.goal_variables, problem.objects);
    out += "  (:init";
    for (const GroundAtom& atom : problem.init) {
        out += "\n    (" + domain.predicate(atom.predicate).name;
        for (ObjectId o : atom.args) out += " " + problem.object(o).name;
        out += ")";
    }
    for (const FluentValue& fluent : problem.init_fluents) {
        out += "\n    (= (" + domain.function(fluent.function).name;
        for (ObjectId o : fluent.args) out += " " + problem.object(o).name;
        out += ") " + format_number(fluent.value) + ")";
    }
    out += ")\n";
    out += "  (:goal ";
    if (problem.goal.valid())
        writer.condition_top(out, problem.goal, "  ");
    else
        out += "(and)";
    out += ")\n";
    if (problem.metric) {
        out += problem.metric->minimize ? "  (:metric minimize " : "  (:metric maximize ";
        writer.expression(out, problem.metric->expression);
        out += ")\n";
    }
    out += ")\n";
    return out;
}

}  // namespace optio::pddl
