// Use case reader: YAML (docs/usecase-format.md) -> UseCase (use_case.h).
//
// Structural problems are reported with the file:line:col of the offending
// YAML node and the id of the element concerned: malformed YAML
// (usecase.yaml-syntax), duplicate keys (usecase.duplicate-key; yaml-cpp
// accepts them silently, so mappings are walked), unknown keys with a
// suggestion (usecase.unknown-key), missing keys (usecase.missing-key), wrong
// node kinds or values (usecase.wrong-type), malformed facts and numeric
// expressions (usecase.bad-fact, usecase.bad-expression), bad rules inside
// the use case (the rules.* codes of rules/reader.h, shifted to the YAML
// position). Names are checked afterwards by validation.h; read_use_case does
// not call it.
#pragma once

#include <string>
#include <string_view>

#include "core/result.h"
#include "usecase/use_case.h"

namespace optio::usecase {

// `file` names the source in diagnostics and is stored in UseCase::file.
[[nodiscard]] Result<UseCase> read_use_case(std::string_view text, std::string file = "<use case>");
// Reads a whole file; a missing file gives usecase.missing-file.
[[nodiscard]] Result<UseCase> read_use_case_file(const std::string& path);

// Fact syntax on its own (used by the studio's API too): "(robot_at hall1)",
// "robot_at hall1", "(not (robot_at hall1))". `at` locates the first
// character of `text`; argument spans are derived from it.
[[nodiscard]] Result<Fact> parse_fact(std::string_view text, const SourceSpan& at = {});
// A comparison on its own, "(>= (battery_level) 20)" (usecase.bad-expression).
[[nodiscard]] Result<NumericCondition> parse_condition(std::string_view text, const SourceSpan& at = {});
// True when a goal's text is a numeric comparison rather than a fact.
[[nodiscard]] bool is_numeric_goal(std::string_view text);

}  // namespace optio::usecase
