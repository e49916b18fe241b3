// Rule reader: text -> RuleSet (ast.h), grammar in docs/rules.md.
// Keywords (`High:`, `Lows:`, `If:`, `and`, `is`, `not`) are case-insensitive;
// layout is free (newlines and indentation carry no meaning), `#` starts a
// comment to the end of the line. Local checks run while reading: a `$name`
// in a high-to-low rule must be one of the rule's parameters
// (rules.unknown-parameter). Checks against a robot live in checker.h.
//
// Diagnostic codes: rules.syntax (expected X, found Y), rules.unterminated-string,
// rules.bad-escape, rules.unknown-parameter, rules.duplicate-parameter,
// rules.unknown-effect, rules.bad-target, rules.missing-value,
// rules.bad-comparison. The reader stops at the first error.
#pragma once

#include <string>
#include <string_view>

#include "core/result.h"
#include "rules/ast.h"

namespace optio::rules {

// `file` only names the source in diagnostics and RuleSet::file.
[[nodiscard]] Result<RuleSet> read_rules(std::string_view text, std::string file = "<rules>");
// Reads a whole file; a missing file gives rules.missing-file, not an exception.
[[nodiscard]] Result<RuleSet> read_rules_file(const std::string& path);

}  // namespace optio::rules
