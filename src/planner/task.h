// The ground task: what grounding produces and what search and heuristics read.
//
// Facts are indices (FactId) into GroundTask::facts; numeric variables are
// indices (NumericVarId) into GroundTask::numeric_vars. Only numeric variables
// that can influence a condition are kept in the state ("relevant"); the
// others (total-cost, fuel-used...) are folded into per-action costs.
//
// A State is a packed bit set of facts followed by the values of the relevant
// numeric variables. Ground actions keep a back-reference to the lifted action
// and its object arguments so a plan is a typed pddl::Plan, never a string.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/strong_id.h"
#include "pddl/ast.h"
#include "pddl/plan.h"

namespace optio::planner {

using FactId = StrongId<struct FactTag>;
using NumericVarId = StrongId<struct NumericVarTag>;
using OperatorId = StrongId<struct OperatorTag>;

// sum(coefficient * var) + constant, over relevant numeric variables.
struct LinearExpression {
    double constant = 0.0;
    std::vector<std::pair<NumericVarId, double>> terms;
    [[nodiscard]] bool is_constant() const { return terms.empty(); }
    bool operator==(const LinearExpression&) const = default;
};

// expression (comparator) 0
struct NumericCondition {
    LinearExpression expression;
    pddl::Comparator comparator = pddl::Comparator::greater_equal;
    bool operator==(const NumericCondition&) const = default;
};

enum class NumericEffectKind : std::uint8_t { assign, increase, decrease, scale_up, scale_down };

struct NumericEffect {
    NumericVarId variable;
    NumericEffectKind kind = NumericEffectKind::increase;
    LinearExpression value;
};

// Fact and numeric conditions that must all hold.
struct Condition {
    std::vector<FactId> positive;
    std::vector<FactId> negative;
    std::vector<NumericCondition> numeric;
    [[nodiscard]] bool empty() const { return positive.empty() && negative.empty() && numeric.empty(); }
    bool operator==(const Condition&) const = default;
};

struct ConditionalEffect {
    Condition condition;
    std::vector<FactId> add;
    std::vector<FactId> del;
    std::vector<NumericEffect> numeric;
};

// A schema whose parameters split into those its precondition reads and those only its effects
// use (move ?from ?to: ?to is "free") is ground in two halves instead of one action per pair
// (GroundingOptions::split_free_parameters): the first half has the precondition and the effects
// on the precondition's parameters and makes the schema's pending fact true; the second has the
// effects on the free parameters, needs the pending fact and makes it false. Every other action
// and the goal need every pending fact false, so a second half always follows its first half at
// once, and the pair is the original action (deletes of the first half, then the second half's
// deletes and adds, as PDDL applies an action). N + N ground actions instead of N * N.
enum class ActionPart : std::uint8_t { whole, first_half, second_half };

struct GroundAction {
    pddl::ActionId schema;             // invalid for artificial goal actions
    std::vector<pddl::ObjectId> args;  // parameters only; a half leaves the other half's invalid
    ActionPart part = ActionPart::whole;
    Condition precondition;
    std::vector<FactId> add;
    std::vector<FactId> del;
    std::vector<NumericEffect> numeric;
    std::vector<ConditionalEffect> conditional;
    double cost = 1.0;  // metric increase if constant, else 1
    [[nodiscard]] bool artificial() const { return !schema.valid(); }
    // A step of the plan, counted in its length: not an artificial action, not a first half
    // (a first half costs nothing; its second half carries the action's cost).
    [[nodiscard]] bool is_step() const { return !artificial() && part != ActionPart::first_half; }
};

struct GroundFact {
    pddl::PredicateId predicate;
    std::vector<pddl::ObjectId> args;
};

struct NumericVariable {
    pddl::FunctionId function;
    std::vector<pddl::ObjectId> args;
};

// A ground axiom (a rule of a derived predicate, planner/axioms.h): `head` holds in a state when
// `body` does. Derived facts are never in effects; they are evaluated after every state change,
// stratum by stratum (a body's negative literals on derived facts are of lower strata).
struct GroundAxiom {
    FactId head;
    Condition body;
    std::uint32_t stratum = 0;
};

class AxiomEvaluator;

// A goal in disjunctive normal form: one Condition per alternative.
struct Goal {
    std::vector<Condition> alternatives;
};

// Byte key of (predicate or function, args) used by the lookup tables.
[[nodiscard]] std::string symbol_key(std::uint32_t symbol, const std::vector<pddl::ObjectId>& args);

// What grounding folded away, kept so a state given as ground atoms and fluent
// values can be mapped back onto the task (see planner.h, replanning).
struct GroundingIndex {
    std::unordered_map<std::string, FactId> facts;               // fluent atoms of the universe
    std::unordered_map<std::string, NumericVarId> numeric_vars;  // relevant numeric variables
    std::unordered_set<std::string> static_true;                 // static atoms true in init
    std::unordered_map<std::string, double> static_values;       // static function values
    std::vector<bool> static_predicate;                          // per pddl predicate
    // Per pddl predicate: no action changes it, but it was ground as fluent
    // facts (GroundingOptions::fluent_predicates); never static_predicate.
    std::vector<bool> promoted_predicate;
    std::vector<bool> static_function;    // per pddl function
    std::vector<bool> relevant_function;  // kept in the state
};

struct GroundTask {
    std::vector<GroundFact> facts;
    std::vector<NumericVariable> numeric_vars;
    std::vector<GroundAction> actions;
    std::vector<GroundAxiom> axioms;  // by stratum; empty for tasks without derived predicates
    std::shared_ptr<const AxiomEvaluator> axiom_evaluator;  // built from `axioms` when there are some
    std::vector<FactId> initial_facts;
    std::vector<double> initial_values;  // one per numeric variable
    Condition goal;                      // single conjunction (disjunctive goals use artificial actions)
    bool has_costs = false;              // a metric gives non-unit action costs
    bool metric_maximize = false;
    bool goal_impossible = false;  // no goal alternative is relaxed-reachable
    // One per schema ground in halves (ActionPart): true between a first and a second half.
    // Every goal the search is given needs them false (close_halves).
    std::vector<FactId> pending_facts;
    GroundingIndex index;

    [[nodiscard]] std::optional<FactId> find_fact(pddl::PredicateId predicate,
                                                  const std::vector<pddl::ObjectId>& args) const;

    [[nodiscard]] std::size_t fact_count() const { return facts.size(); }
    [[nodiscard]] std::size_t numeric_count() const { return numeric_vars.size(); }
    [[nodiscard]] std::string fact_name(FactId fact, const pddl::Domain& domain,
                                        const pddl::Problem& problem) const;
};

// Packed state: fact bits in `words`, numeric values alongside.
struct State {
    std::vector<std::uint64_t> words;
    std::vector<double> values;

    [[nodiscard]] bool has(FactId f) const { return (words[f.index() >> 6] >> (f.index() & 63)) & 1u; }
    void set(FactId f) { words[f.index() >> 6] |= std::uint64_t{1} << (f.index() & 63); }
    void clear(FactId f) { words[f.index() >> 6] &= ~(std::uint64_t{1} << (f.index() & 63)); }
    bool operator==(const State&) const = default;
};

constexpr double NUMERIC_EPSILON = 1e-9;

// States built here and by successor(task, ...) hold their derived facts (the axioms evaluated).
[[nodiscard]] State make_state(const GroundTask& task, const std::vector<FactId>& facts,
                               const std::vector<double>& values);
[[nodiscard]] State initial_state(const GroundTask& task);
[[nodiscard]] double evaluate(const LinearExpression& expression, const std::vector<double>& values);
[[nodiscard]] bool holds(const NumericCondition& condition, const std::vector<double>& values);
[[nodiscard]] bool holds(const Condition& condition, const State& state);
[[nodiscard]] bool applicable(const GroundAction& action, const State& state);
// Applies `action` (conditional effects evaluated in `state`); deletes before adds.
// Derived facts are left as they were: searches use the overload with the task.
[[nodiscard]] State successor(const GroundAction& action, const State& state);
// The same, then the task's axioms evaluated in the new state.
[[nodiscard]] State successor(const GroundTask& task, const GroundAction& action, const State& state);
[[nodiscard]] bool is_goal(const GroundTask& task, const State& state);
// Adds "no half action pending" to a goal of `task` (nothing for tasks without halves).
void close_halves(const GroundTask& task, Condition& goal);

// Applicable-operator lookup that touches only actions triggered by true facts.
class SuccessorGenerator {
public:
    explicit SuccessorGenerator(const GroundTask& task);
    void applicable_operators(const State& state, std::vector<OperatorId>& out) const;

private:
    const GroundTask& task_;
    std::vector<std::vector<OperatorId>> by_trigger_;  // per fact
    std::vector<OperatorId> untriggered_;
};

}  // namespace optio::planner
