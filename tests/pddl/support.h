// Helpers shared by the PDDL tests: fixture paths, file I/O and a structural
// model comparison that ignores source spans (a round trip moves every token).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

#include "benchmark_sets.h"
#include "pddl/ast.h"

namespace optio::pddl::testing {

inline std::string fixture(const std::string& name) {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/pddl/" + name;
}
// A file of the benchmark corpus (tests/corpus): benchmark("blocksworld/domain.pddl").
inline std::string benchmark(const std::string& name) {
    return test_corpus::corpus_file(name);
}

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

// Declared first: the vector overload looks these up where it is defined.
inline bool same(const Variable& a, const Variable& b);
inline bool same(const Object& a, const Object& b);
inline bool same(const Type& a, const Type& b);
inline bool same(const Predicate& a, const Predicate& b);
inline bool same(const Function& a, const Function& b);
inline bool same(const ConditionNode& a, const ConditionNode& b);
inline bool same(const ExpressionNode& a, const ExpressionNode& b);
inline bool same(const EffectNode& a, const EffectNode& b);
inline bool same(const GroundAtom& a, const GroundAtom& b);
inline bool same(const FluentValue& a, const FluentValue& b);
inline bool same(const Action& a, const Action& b);
inline bool same(const Axiom& a, const Axiom& b);
template <class T>
bool same(const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (!same(a[i], b[i])) return false;
    return true;
}

inline bool same(const Variable& a, const Variable& b) {
    return a.name == b.name && a.types == b.types;
}
inline bool same(const Object& a, const Object& b) {
    return a.name == b.name && a.types == b.types;
}
inline bool same(const Type& a, const Type& b) {
    return a.name == b.name && a.parents == b.parents;
}
template <class T>
bool same_signature(const T& a, const T& b) {
    if (a.name != b.name || a.parameters.size() != b.parameters.size()) return false;
    for (std::size_t i = 0; i < a.parameters.size(); ++i)
        if (!same(a.parameters[i], b.parameters[i])) return false;
    return true;
}
inline bool same(const Predicate& a, const Predicate& b) {
    return same_signature(a, b);
}
inline bool same(const Function& a, const Function& b) {
    return same_signature(a, b);
}
inline bool same(const ConditionNode& a, const ConditionNode& b) {
    return a.kind == b.kind && a.predicate == b.predicate && a.args == b.args && a.children == b.children &&
           a.bound == b.bound &&
           (a.kind != ConditionKind::compare ||
            (a.comparator == b.comparator && a.lhs == b.lhs && a.rhs == b.rhs));
}
inline bool same(const ExpressionNode& a, const ExpressionNode& b) {
    return a.kind == b.kind && a.value == b.value && a.function == b.function && a.args == b.args &&
           a.children == b.children;
}
inline bool same(const EffectNode& a, const EffectNode& b) {
    return a.kind == b.kind && a.predicate == b.predicate && a.function == b.function && a.args == b.args &&
           a.children == b.children && a.bound == b.bound && a.condition == b.condition && a.value == b.value;
}
inline bool same(const GroundAtom& a, const GroundAtom& b) {
    return a == b;
}
inline bool same(const FluentValue& a, const FluentValue& b) {
    return a.function == b.function && a.args == b.args && a.value == b.value;
}
inline bool same(const Formulas& a, const Formulas& b) {
    return same(a.conditions, b.conditions) && same(a.expressions, b.expressions) &&
           same(a.effects, b.effects);
}
inline bool same(const Action& a, const Action& b) {
    return a.name == b.name && same(a.variables, b.variables) && a.parameter_count == b.parameter_count &&
           a.precondition == b.precondition && a.effect == b.effect;
}
inline bool same(const Axiom& a, const Axiom& b) {
    return a.predicate == b.predicate && same(a.variables, b.variables) &&
           a.parameter_count == b.parameter_count && a.condition == b.condition &&
           a.actions_before == b.actions_before;
}
inline bool same(const Domain& a, const Domain& b) {
    return a.name == b.name && a.requirements == b.requirements && same(a.types, b.types) &&
           same(a.constants, b.constants) && same(a.predicates, b.predicates) &&
           same(a.functions, b.functions) && same(a.actions, b.actions) && same(a.axioms, b.axioms) &&
           same(a.formulas, b.formulas);
}
inline bool same(const Problem& a, const Problem& b) {
    const bool metric = a.metric.has_value() == b.metric.has_value() &&
                        (!a.metric || (a.metric->minimize == b.metric->minimize &&
                                       a.metric->expression == b.metric->expression));
    return a.name == b.name && a.domain_name == b.domain_name && a.requirements == b.requirements &&
           same(a.objects, b.objects) && a.constant_count == b.constant_count && same(a.init, b.init) &&
           same(a.init_fluents, b.init_fluents) && a.goal == b.goal &&
           same(a.goal_variables, b.goal_variables) && metric && same(a.formulas, b.formulas);
}

}  // namespace optio::pddl::testing
