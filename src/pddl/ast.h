// The lifted PDDL 2.1 model shared by every stage: reader, checker, writer,
// validator, planner (grounding) and the use-case compiler (which builds it).
//
// Design:
//  - Names are stored case-folded (lower case); PDDL is case-insensitive.
//  - Every declaration is addressed by a strong id (index into its table).
//  - Objects: a Domain's constants are ObjectId 0..constants.size()-1; in a
//    Problem, ObjectId indexes Problem::objects, whose first entries are a copy
//    of the domain constants (so a ground term is always one ObjectId).
//  - Conditions, numeric expressions and effects are flat trees stored in a
//    Formulas arena (nodes in vectors, children as indices): cheap to copy,
//    no pointer chasing, trivially serialisable. A Domain owns one arena for
//    all of its actions; a Problem owns one for its goal and metric.
//  - Spans of initial facts (GroundAtom, FluentValue) and of the problem's own
//    objects (Problem::objects after the constants) read from a file hold
//    line and column but an empty file name: the file is Problem::file.
//  - Variables are numbered per action: parameters first, then every variable
//    bound by a quantifier inside the action (each quantifier binds fresh
//    indices). A Term is either such a variable or an object/constant.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"
#include "core/strong_id.h"

namespace optio::pddl {

using TypeId = StrongId<struct TypeTag>;
using ObjectId = StrongId<struct ObjectTag>;
using PredicateId = StrongId<struct PredicateTag>;
using FunctionId = StrongId<struct FunctionTag>;
using ActionId = StrongId<struct ActionTag>;
using VariableId = StrongId<struct VariableTag>;
using ConditionId = StrongId<struct ConditionTag>;
using ExpressionId = StrongId<struct ExpressionTag>;
using EffectId = StrongId<struct EffectTag>;

// Requirement flags as declared in :requirements (or as implied by use).
enum class Requirement : std::uint32_t {
    strips = 1u << 0,
    typing = 1u << 1,
    negative_preconditions = 1u << 2,
    disjunctive_preconditions = 1u << 3,
    equality = 1u << 4,
    existential_preconditions = 1u << 5,
    universal_preconditions = 1u << 6,
    quantified_preconditions = 1u << 7,  // = existential + universal
    conditional_effects = 1u << 8,
    adl = 1u << 9,  // = strips typing neg disj eq quant cond
    numeric_fluents = 1u << 10,
    fluents = 1u << 11,  // = numeric-fluents (PDDL 2.1 / 3.1 object-fluents not supported)
    action_costs = 1u << 12,
    derived_predicates = 1u << 13,  // also read as ':domain-axioms' (IPC-1998)
};

class Requirements {
public:
    void add(Requirement r) { bits_ |= static_cast<std::uint32_t>(r); }
    [[nodiscard]] bool has(Requirement r) const { return (bits_ & static_cast<std::uint32_t>(r)) != 0; }
    // True if `r` is declared directly or implied by a declared umbrella requirement
    // (:adl, :quantified-preconditions, :fluents).
    [[nodiscard]] bool allows(Requirement r) const;
    [[nodiscard]] std::uint32_t bits() const { return bits_; }
    [[nodiscard]] bool empty() const { return bits_ == 0; }
    bool operator==(const Requirements&) const = default;

private:
    std::uint32_t bits_ = 0;
};

// ":negative-preconditions" etc.; returns nullopt for unknown names.
[[nodiscard]] std::optional<Requirement> requirement_from_name(std::string_view name);
[[nodiscard]] const char* requirement_name(Requirement r);  // with leading ':'
[[nodiscard]] std::vector<Requirement> all_requirements();

struct Type {
    std::string name;
    // Direct supertypes: empty only for the root type "object"; more than one when the
    // type is declared under several parents (multiple inheritance: it is a subtype of each).
    std::vector<TypeId> parents;
    SourceSpan span;
};

// A typed variable (action parameter, quantified variable, predicate/function
// parameter). `types` holds more than one entry for (either t1 t2 ...).
struct Variable {
    std::string name;  // with leading '?'
    std::vector<TypeId> types;
    SourceSpan span;
};

struct Object {
    std::string name;
    std::vector<TypeId> types;  // more than one for (either ...)
    SourceSpan span;
};

struct Predicate {
    std::string name;
    std::vector<Variable> parameters;
    SourceSpan span;
};

struct Function {
    std::string name;
    std::vector<Variable> parameters;
    SourceSpan span;
};

struct Term {
    enum class Kind : std::uint8_t { variable, object };
    Kind kind = Kind::object;
    std::uint32_t index = 0;  // VariableId value or ObjectId value

    static Term variable(VariableId id) { return {Kind::variable, id.value()}; }
    static Term object(ObjectId id) { return {Kind::object, id.value()}; }
    [[nodiscard]] bool is_variable() const { return kind == Kind::variable; }
    [[nodiscard]] VariableId variable_id() const { return VariableId(index); }
    [[nodiscard]] ObjectId object_id() const { return ObjectId(index); }
    bool operator==(const Term&) const = default;
};

enum class Comparator : std::uint8_t { less, less_equal, equal, greater_equal, greater };

enum class ConditionKind : std::uint8_t {
    truth,     // empty (and) or no precondition
    atom,      // predicate + args
    equality,  // (= t1 t2) over terms; args has two entries
    compare,   // numeric comparison: comparator, lhs, rhs
    negation,  // children[0]
    conjunction,
    disjunction,
    implication,  // children[0] -> children[1]
    exists,       // bound variables, children[0]
    forall,       // bound variables, children[0]
};

struct ConditionNode {
    ConditionKind kind = ConditionKind::truth;
    PredicateId predicate;   // atom
    std::vector<Term> args;  // atom, equality
    std::vector<ConditionId> children;
    std::vector<VariableId> bound;              // exists, forall
    Comparator comparator = Comparator::equal;  // compare
    ExpressionId lhs;                           // compare
    ExpressionId rhs;                           // compare
    SourceSpan span;
};

enum class ExpressionKind : std::uint8_t {
    number,      // value
    fluent,      // function + args; total-cost is an ordinary function
    add,         // children (n-ary allowed when read: (+ a b c))
    subtract,    // children[0] - children[1]
    multiply,    // children (n-ary)
    divide,      // children[0] / children[1]
    negate,      // - children[0]
    total_time,  // ?duration / total-time in metrics (only valid in :metric)
};

struct ExpressionNode {
    ExpressionKind kind = ExpressionKind::number;
    double value = 0.0;
    FunctionId function;
    std::vector<Term> args;
    std::vector<ExpressionId> children;
    SourceSpan span;
};

enum class EffectKind : std::uint8_t {
    conjunction,  // children
    add,          // predicate + args
    del,          // predicate + args
    forall,       // bound, children[0]
    when,         // condition, children[0]
    assign,       // function + args := value
    increase,
    decrease,
    scale_up,
    scale_down,
};

struct EffectNode {
    EffectKind kind = EffectKind::conjunction;
    PredicateId predicate;           // add, del
    FunctionId function;             // numeric effects
    std::vector<Term> args;          // atom or fluent arguments
    std::vector<EffectId> children;  // conjunction, forall, when
    std::vector<VariableId> bound;   // forall
    ConditionId condition;           // when
    ExpressionId value;              // numeric effects
    SourceSpan span;
};

struct Formulas {
    std::vector<ConditionNode> conditions;
    std::vector<ExpressionNode> expressions;
    std::vector<EffectNode> effects;

    [[nodiscard]] const ConditionNode& at(ConditionId id) const { return conditions[id.index()]; }
    [[nodiscard]] const ExpressionNode& at(ExpressionId id) const { return expressions[id.index()]; }
    [[nodiscard]] const EffectNode& at(EffectId id) const { return effects[id.index()]; }
    ConditionId add(ConditionNode node) {
        conditions.push_back(std::move(node));
        return ConditionId(conditions.size() - 1);
    }
    ExpressionId add(ExpressionNode node) {
        expressions.push_back(std::move(node));
        return ExpressionId(expressions.size() - 1);
    }
    EffectId add(EffectNode node) {
        effects.push_back(std::move(node));
        return EffectId(effects.size() - 1);
    }
};

struct Action {
    std::string name;
    std::vector<Variable> variables;  // parameters first, then quantified variables
    std::size_t parameter_count = 0;
    ConditionId precondition;  // invalid id = no precondition
    EffectId effect;           // invalid id = no effect
    SourceSpan span;

    [[nodiscard]] const Variable& variable(VariableId id) const { return variables[id.index()]; }
};

// A derived predicate (PDDL 2.2 ':derived'): the head atom holds in a state exactly when the
// condition does (least fixpoint, stratum by stratum; see axiom_strata). Variables as in Action.
struct Axiom {
    PredicateId predicate;
    std::vector<Variable> variables;  // the head's parameters first, then quantified variables
    std::size_t parameter_count = 0;
    ConditionId condition;           // in Domain::formulas
    std::size_t actions_before = 0;  // actions declared before it (the writer keeps the order)
    SourceSpan span;
};

struct Domain {
    std::string name;
    std::string file;  // where it was read from, "" if built in memory
    Requirements requirements;
    std::vector<SourceSpan> requirement_spans;
    std::vector<Type> types;  // types[0] is always "object"
    std::vector<Object> constants;
    std::vector<Predicate> predicates;
    std::vector<Function> functions;
    std::vector<Action> actions;
    std::vector<Axiom> axioms;
    Formulas formulas;
    SourceSpan span;

    [[nodiscard]] std::optional<TypeId> find_type(std::string_view name) const;
    [[nodiscard]] std::optional<PredicateId> find_predicate(std::string_view name) const;
    [[nodiscard]] std::optional<FunctionId> find_function(std::string_view name) const;
    [[nodiscard]] std::optional<ActionId> find_action(std::string_view name) const;
    [[nodiscard]] std::optional<ObjectId> find_constant(std::string_view name) const;
    // True if `type` equals `ancestor` or descends from it along any chain of parents.
    [[nodiscard]] bool is_subtype(TypeId type, TypeId ancestor) const;
    [[nodiscard]] const Type& type(TypeId id) const { return types[id.index()]; }
    [[nodiscard]] const Predicate& predicate(PredicateId id) const { return predicates[id.index()]; }
    [[nodiscard]] const Function& function(FunctionId id) const { return functions[id.index()]; }
    [[nodiscard]] const Action& action(ActionId id) const { return actions[id.index()]; }
    // True if an axiom defines the predicate.
    [[nodiscard]] bool is_derived(PredicateId id) const;
};

// The stratum of each axiom (index as in Domain::axioms): an axiom's stratum is at least that of
// every derived predicate its condition uses, and higher than those it uses negatively (under
// 'not', 'imply' or 'forall'). Empty if there is none: a cycle through negation.
[[nodiscard]] std::vector<std::size_t> axiom_strata(const Domain& domain);

struct GroundAtom {
    PredicateId predicate;
    std::vector<ObjectId> args;
    SourceSpan span;
    bool operator==(const GroundAtom& other) const {
        return predicate == other.predicate && args == other.args;
    }
};

struct FluentValue {
    FunctionId function;
    std::vector<ObjectId> args;
    double value = 0.0;
    SourceSpan span;
};

struct Metric {
    bool minimize = true;
    ExpressionId expression;  // in Problem::formulas
    SourceSpan span;
};

struct Problem {
    std::string name;
    std::string domain_name;
    std::string file;
    Requirements requirements;
    std::vector<Object> objects;  // domain constants first, then :objects
    std::size_t constant_count = 0;
    std::vector<GroundAtom> init;
    std::vector<FluentValue> init_fluents;
    ConditionId goal;  // in formulas; terms are objects (or quantified variables, numbered from 0)
    std::vector<Variable> goal_variables;  // variables bound by quantifiers in the goal
    std::optional<Metric> metric;
    Formulas formulas;
    SourceSpan span;

    [[nodiscard]] std::optional<ObjectId> find_object(std::string_view name) const;
    [[nodiscard]] const Object& object(ObjectId id) const { return objects[id.index()]; }
};

}  // namespace optio::pddl
