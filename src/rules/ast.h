// Translation rules between the planner's level and the robot's level, as in
// the paper's Figures 7, 8 and 11 (grammar and semantics: docs/rules.md).
//
//   High-to-low: a ground PDDL action becomes a list of low-level commands.
//     High: move(point1, point2), $point2 is charging_base
//     Lows: print("MOVE TO " + $point2)
//           say("rest")
//           move($point2)
//
//   Low-to-high: a robot variable update becomes fact and function changes.
//     If: $call_cancelled is true
//         add(call_cancelled $patient, state_pddl)
//
// Value types only. Equality (operator==) compares content and ignores the
// source spans, so read(write(x)) == x holds for every rule set.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/diagnostic.h"

namespace optio::rules {

// `$point2` or `?speech`: the sigil is kept so a rule prints as it was written.
struct ParameterRef {
    std::string name;
    char sigil = '$';
    SourceSpan span;
    bool operator==(const ParameterRef& other) const { return name == other.name && sigil == other.sigil; }
};

// A constant: `"MOVE TO "` (quoted) or `charging_base`, `20`, `true` (bare word).
struct Literal {
    std::string text;  // without quotes, escapes resolved
    bool quoted = false;
    SourceSpan span;
    bool operator==(const Literal& other) const { return text == other.text && quoted == other.quoted; }
};

// One operand of a string expression.
struct Term {
    enum class Kind { literal, parameter };
    Kind kind = Kind::literal;
    Literal literal;         // when kind == literal
    ParameterRef parameter;  // when kind == parameter
    bool operator==(const Term& other) const {
        if (kind != other.kind) return false;
        return kind == Kind::literal ? literal == other.literal : parameter == other.parameter;
    }
};

// `"MOVE TO " + $point2`: terms concatenated left to right (at least one).
struct Expression {
    std::vector<Term> terms;
    SourceSpan span;
    bool operator==(const Expression& other) const { return terms == other.terms; }
};

// ---------------------------------------------------------------- high to low

// `$point2 is charging_base` / `$point2 is not charging_base`.
struct ParameterCondition {
    ParameterRef parameter;
    bool negated = false;
    Literal value;
    SourceSpan span;
    bool operator==(const ParameterCondition& other) const {
        return parameter == other.parameter && negated == other.negated && value == other.value;
    }
};

// One low-level command template: `print("MOVE TO " + $point2)`.
struct LowCall {
    std::string name;
    std::vector<Expression> args;
    SourceSpan span;
    bool operator==(const LowCall& other) const { return name == other.name && args == other.args; }
};

struct HighToLowRule {
    std::string action;                   // as written; matched case-insensitively
    std::vector<std::string> parameters;  // `point1, point2`
    std::vector<ParameterCondition> conditions;
    std::vector<LowCall> lows;  // may be empty: an action with no robot-side effect
    SourceSpan span;            // of the `High:` keyword
    bool operator==(const HighToLowRule& other) const {
        return action == other.action && parameters == other.parameters && conditions == other.conditions &&
               lows == other.lows;
    }
};

// ---------------------------------------------------------------- low to high

enum class Comparison { is, is_not, less, less_equal, greater, greater_equal, equal, not_equal };

[[nodiscard]] const char* to_string(Comparison comparison);  // "is", "is not", "<", "<=", ...

// `$call_cancelled is true`, `$battery_level < 20`. `variable` names a robot variable.
struct VariableCondition {
    ParameterRef variable;
    Comparison comparison = Comparison::is;
    Literal value;
    SourceSpan span;
    bool operator==(const VariableCondition& other) const {
        return variable == other.variable && comparison == other.comparison && value == other.value;
    }
};

// An argument of a fact or function term: an object name or `$name`
// (bound from the variable values or from the executor's binding map).
struct Argument {
    enum class Kind { constant, parameter };
    Kind kind = Kind::constant;
    std::string constant;
    ParameterRef parameter;
    SourceSpan span;
    bool operator==(const Argument& other) const {
        if (kind != other.kind) return false;
        return kind == Kind::constant ? constant == other.constant : parameter == other.parameter;
    }
};

// Where an effect applies: `state_pddl` (the belief state, the default) or
// `goal_pddl` (the goals of the running problem).
enum class Target { state, goal };

[[nodiscard]] const char* to_string(Target target);  // "state_pddl" / "goal_pddl"

enum class EffectKind { add, del, set, increase, decrease };

[[nodiscard]] const char* to_string(EffectKind kind);  // "add", "del", ...

// add(call_cancelled $patient, state_pddl)
// set(battery robot1, $battery_level)   increase(calls_made, 1)
struct Effect {
    EffectKind kind = EffectKind::add;
    std::string name;  // predicate or function
    std::vector<Argument> args;
    std::optional<Argument> value;  // set/increase/decrease: a number or `$name`
    std::optional<Target> target;   // as written; absent means state_pddl
    SourceSpan span;
    [[nodiscard]] bool numeric() const { return kind != EffectKind::add && kind != EffectKind::del; }
    [[nodiscard]] Target effective_target() const { return target.value_or(Target::state); }
    bool operator==(const Effect& other) const {
        return kind == other.kind && name == other.name && args == other.args && value == other.value &&
               target == other.target;
    }
};

// Conditions are joined by `and`; the rule fires when all hold.
struct LowToHighRule {
    std::vector<VariableCondition> conditions;  // at least one
    std::vector<Effect> effects;                // at least one
    SourceSpan span;                            // of the `If:` keyword
    bool operator==(const LowToHighRule& other) const {
        return conditions == other.conditions && effects == other.effects;
    }
};

// --------------------------------------------------------------------- a file

// Both directions may share one file; the writer prints high-to-low rules
// first, then low-to-high rules, each in file order.
struct RuleSet {
    std::vector<HighToLowRule> high_to_low;
    std::vector<LowToHighRule> low_to_high;
    std::string file;  // for diagnostics; not compared
    bool operator==(const RuleSet& other) const {
        return high_to_low == other.high_to_low && low_to_high == other.low_to_high;
    }
};

}  // namespace optio::rules
