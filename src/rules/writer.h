// Rule writer: RuleSet -> canonical text. Canonical layout, as in the paper's
// Figures 7 and 11: `High: head`, then `Lows: first-call`, every further call
// on its own line indented by 8 spaces; `If: conditions`, then each effect on
// its own line indented by 8 spaces. No blank lines inside a section; one blank
// line between the high-to-low and the low-to-high section. Comments are not
// kept. Guarantees: read(write(x)) == x, and write(read(write(x))) == write(x).
#pragma once

#include <string>

#include "rules/ast.h"

namespace optio::rules {

[[nodiscard]] std::string write_rules(const RuleSet& rules);
[[nodiscard]] std::string write_rule(const HighToLowRule& rule);
[[nodiscard]] std::string write_rule(const LowToHighRule& rule);
// Pieces, also used in diagnostics and traces.
[[nodiscard]] std::string write_expression(const Expression& expression);  // "\"MOVE TO \" + $point2"
[[nodiscard]] std::string write_call(const LowCall& call);                 // "print(\"MOVE TO \" + $point2)"
[[nodiscard]] std::string write_head(
    const HighToLowRule& rule);  // "move(point1, point2), $point2 is charging_base"
[[nodiscard]] std::string write_effect(const Effect& effect);  // "add(call_cancelled $patient, state_pddl)"
[[nodiscard]] std::string write_condition(const VariableCondition& condition);  // "$battery_level < 20"
// A literal as it must be written to read back the same: quoted and escaped
// when it was quoted or is not a bare word.
[[nodiscard]] std::string write_literal(const Literal& literal);

}  // namespace optio::rules
