// Belief: what the executor holds true about the world right now, on the
// lifted model (ground atoms and fluent values over a Problem's objects).
// It starts from the problem's initial state, takes the effects of every
// action the robot completed, and merges the facts the low-to-high rules
// observe. Conditions and effects of the lifted model are evaluated here
// directly, so monitoring needs no ground task.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "pddl/ast.h"
#include "pddl/plan.h"

namespace optio::executor {

struct AtomKey {
    std::vector<std::uint32_t> symbols;  // predicate or function id, then object ids
    bool operator==(const AtomKey&) const = default;
};

struct AtomKeyHash {
    std::size_t operator()(const AtomKey& key) const noexcept;
};

// What applying an action or an observation changed, for traces and monitoring.
struct BeliefChanges {
    std::vector<pddl::GroundAtom> added;
    std::vector<pddl::GroundAtom> deleted;
    std::vector<pddl::FluentValue> fluents;  // new values
    // Predicted effects of an action that were not applied because the robot
    // sensed the same atom or function while the action ran (Sensed).
    std::vector<pddl::GroundAtom> overruled;
    std::vector<pddl::FluentValue> overruled_values;  // the predicted values
    [[nodiscard]] bool empty() const {
        return added.empty() && deleted.empty() && fluents.empty() && overruled.empty() &&
               overruled_values.empty();
    }
};

// The atoms and functions the robot's values set while one action ran
// (between its first command and its completion). The world as observed
// wins: the action's predicted effects on these are not applied.
class Sensed {
public:
    void note(const pddl::GroundAtom& atom);
    void note(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args);
    [[nodiscard]] bool covers(const pddl::GroundAtom& atom) const;
    [[nodiscard]] bool covers(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args) const;
    [[nodiscard]] bool empty() const { return keys_.empty(); }
    void clear() { keys_.clear(); }

private:
    std::unordered_set<AtomKey, AtomKeyHash> keys_;  // functions are marked by a leading ~0u
};

class Belief {
public:
    Belief(const pddl::Domain& domain, const pddl::Problem& problem);

    [[nodiscard]] bool holds(const pddl::GroundAtom& atom) const;
    bool add(const pddl::GroundAtom& atom);     // true if it was not already true
    bool remove(const pddl::GroundAtom& atom);  // true if it was true
    [[nodiscard]] std::optional<double> value(pddl::FunctionId function,
                                              const std::vector<pddl::ObjectId>& args) const;
    void set(pddl::FunctionId function, const std::vector<pddl::ObjectId>& args, double value);

    [[nodiscard]] bool applicable(const pddl::PlanStep& step) const;
    [[nodiscard]] bool goal_holds() const;
    // Applies the step's effects (conditional effects evaluated before any change;
    // deletes before adds, as PDDL says) and returns what changed. Effects on
    // atoms and functions in `sensed` are skipped and listed as overruled.
    BeliefChanges apply(const pddl::PlanStep& step, const Sensed& sensed = {});

    // Facts and values, sorted, for the planner and for traces.
    [[nodiscard]] std::vector<pddl::GroundAtom> facts() const;
    [[nodiscard]] std::vector<pddl::FluentValue> fluents() const;
    [[nodiscard]] std::size_t fact_count() const { return facts_.size(); }

    [[nodiscard]] const pddl::Domain& domain() const { return domain_; }
    [[nodiscard]] const pddl::Problem& problem() const { return problem_; }

    // "(robot_at hall_call)", "(battery_level robot1) = 15"
    [[nodiscard]] std::string to_string(const pddl::GroundAtom& atom) const;
    [[nodiscard]] std::string to_string(const pddl::FluentValue& value) const;
    [[nodiscard]] std::string to_string(const pddl::PlanStep& step) const;
    // The first part of the step's precondition (or of the goal) that fails, in
    // PDDL text: "(not (call_cancelled patient01))"; "" when it holds.
    [[nodiscard]] std::string explain_step(const pddl::PlanStep& step) const;
    [[nodiscard]] std::string explain_goal() const;
    // "" when (comparator (function args) goal) holds in the belief, else
    // "(>= (battery_level) 20), (battery_level) is 12"; an undefined value fails.
    [[nodiscard]] std::string explain_numeric_goal(pddl::FunctionId function,
                                                   const std::vector<pddl::ObjectId>& args,
                                                   pddl::Comparator comparator, double goal) const;

private:
    [[nodiscard]] bool satisfies(pddl::ConditionId condition, const pddl::Formulas& formulas,
                                 std::vector<pddl::ObjectId>& binding) const;
    [[nodiscard]] std::string explain(pddl::ConditionId condition, const pddl::Formulas& formulas,
                                      std::vector<pddl::ObjectId>& binding) const;
    [[nodiscard]] std::optional<double> evaluate(pddl::ExpressionId expression,
                                                 const pddl::Formulas& formulas,
                                                 const std::vector<pddl::ObjectId>& binding) const;
    [[nodiscard]] bool quantified(const pddl::ConditionNode& node, const pddl::Formulas& formulas,
                                  std::vector<pddl::ObjectId>& binding, bool universal) const;
    [[nodiscard]] std::vector<pddl::ObjectId> ground(const std::vector<pddl::Term>& terms,
                                                     const std::vector<pddl::ObjectId>& binding) const;
    [[nodiscard]] const std::vector<pddl::TypeId>& variable_types(pddl::VariableId variable) const;
    void collect(pddl::EffectId effect, std::vector<pddl::ObjectId>& binding,
                 std::vector<pddl::GroundAtom>& adds, std::vector<pddl::GroundAtom>& dels,
                 std::vector<pddl::FluentValue>& values) const;
    [[nodiscard]] std::string term_text(const pddl::Term& term,
                                        const std::vector<pddl::ObjectId>& binding) const;
    [[nodiscard]] std::string condition_text(pddl::ConditionId condition, const pddl::Formulas& formulas,
                                             const std::vector<pddl::ObjectId>& binding) const;

    const pddl::Domain& domain_;
    const pddl::Problem& problem_;
    std::unordered_set<AtomKey, AtomKeyHash> facts_;
    std::unordered_map<AtomKey, double, AtomKeyHash> values_;
    // Variables in scope while evaluating: the current action's, or the goal's.
    mutable const std::vector<pddl::Variable>* variables_ = nullptr;
};

}  // namespace optio::executor
