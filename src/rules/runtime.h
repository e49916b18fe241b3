// Rule runtime: the executor's translation between levels, as pure functions
// over values (the only state, speech rotation, is passed in explicitly).
//
// High to low (expand):
//   * candidates are the rules whose action name equals the ground action's
//     (case-insensitively, as PDDL names are) and whose parameter count equals
//     its argument count;
//   * a candidate applies when all its conditions hold (`$p is v` compares the
//     bound object with v case-insensitively; `is not` negates);
//   * of the applicable candidates the most specific wins: the one with the
//     most conditions; ties go to the one written first. So the plain
//     `move(point1, point2)` and `move(point1, point2), $point2 is
//     charging_base` of Figure 11 give say("rest") only towards charging_base;
//   * each low call becomes a command: every argument expression is evaluated
//     by concatenating its terms (`$p` gives the bound object as written in
//     the ground action);
//   * an argument of a `speech` parameter (catalogue.h) is resolved: a speech
//     type gives the next text of that type, rotating through the texts of
//     the type in catalogue order (1st use -> 1st text, 2nd -> 2nd, ...,
//     wrapping); else a speech id gives its text; else the value is passed
//     through as the utterance itself;
//   * an argument of an `animation` parameter is passed through (the checker
//     verifies literal names against the Animations catalogue).
//
// Low to high (observe):
//   * an update of variable V is checked against V's declared type;
//   * when V is a level (VariableSpec::reporting, the default) and
//     `variables` holds the same value for V, nothing fires (robots repeat
//     states; rules react to changes). When V is an event every update is
//     evaluated, also a repeated value (a second "no" is a second answer);
//   * otherwise every rule with a condition on V whose conditions all hold
//     fires, in file order, and its effects are returned in order. A condition
//     on another variable uses its value in `variables` (false when unknown);
//   * `$name` in an effect is the value of variable `name` if there is one,
//     else the executor's binding (`$patient` -> patient01), else an error.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "rules/ast.h"
#include "rules/catalogue.h"

namespace optio::rules {

// A step of a plan as the executor has it: `move(charging_base, hall_announce)`.
struct GroundAction {
    std::string name;
    std::vector<std::string> args;
};

// A low-level command ready to send (the executor adds the command id).
struct Command {
    std::string name;
    std::vector<std::string> args;
    bool operator==(const Command&) const = default;
};

// `print("MOVE TO hall_announce")`, for logs and traces.
[[nodiscard]] std::string to_string(const Command& command);

// Deterministic rotation through the texts of each speech type.
class SpeechRotation {
public:
    // The next text of `type`, or nullopt if the catalogue has no such type.
    std::optional<std::string> next(const Catalogue& catalogue, const std::string& type);
    void reset() { used_.clear(); }

private:
    std::map<std::string, std::size_t> used_;  // type -> how many texts were handed out
};

struct Expansion {
    std::size_t rule = 0;  // index into RuleSet::high_to_low of the variant used
    std::vector<Command> commands;
};

// Index of the variant that applies to `action`, or nullopt when none does.
[[nodiscard]] std::optional<std::size_t> select_variant(const RuleSet& rules, const GroundAction& action);

// Errors: rules.no-rule-for-action (element = the action name).
[[nodiscard]] Result<Expansion> expand(const RuleSet& rules, const GroundAction& action,
                                       const Catalogue& catalogue, SpeechRotation& rotation);

// ------------------------------------------------------------- low to high

struct VariableValue {
    std::string name;
    std::string value;  // as text: "true", "42", "0.5", "idle"
};

struct Environment {
    std::map<std::string, std::string> variables;  // current values, before the update
    std::map<std::string, std::string> bindings;   // plan context: "patient" -> "patient01"
    // Set to false to evaluate every update of every variable, also a
    // repeated value of a level (VariableSpec::reporting).
    bool only_on_change = true;
};

struct FactChange {
    bool add = true;  // false: delete
    std::string predicate;
    std::vector<std::string> args;
    Target target = Target::state;
    bool operator==(const FactChange&) const = default;
};

struct FunctionChange {
    EffectKind op = EffectKind::set;  // set, increase or decrease
    std::string function;
    std::vector<std::string> args;
    double value = 0;
    Target target = Target::state;
    bool operator==(const FunctionChange&) const = default;
};

struct Observation {
    std::vector<FactChange> facts;          // in firing order
    std::vector<FunctionChange> functions;  // in firing order
    std::vector<std::size_t> fired;         // indices into RuleSet::low_to_high
};

// Errors: rules.unknown-variable, rules.value-type-mismatch (the update does
// not fit the declared type), rules.unbound-parameter, rules.not-a-number
// (a numeric effect whose value is not a number), rules.bad-comparison.
[[nodiscard]] Result<Observation> observe(const RuleSet& rules, const VariableValue& update,
                                          const Catalogue& catalogue, const Environment& environment);

}  // namespace optio::rules
