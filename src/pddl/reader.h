// PDDL 2.1 reader: text -> checked lifted model (see ast.h).
// Case-insensitive; names are folded to lower case. Name resolution and the
// semantic checks of checker.h run as part of reading, so a returned Domain or
// Problem is always consistent (every id valid). Unsupported constructs
// (durative actions, derived predicates, timed initial literals, preferences,
// constraints) are rejected with a diagnostic naming the construct.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"
#include "pddl/ast.h"

namespace optio::pddl {

// `file` is only used in diagnostics and stored in Domain::file.
[[nodiscard]] Result<Domain> read_domain(std::string_view text, std::string file = "<domain>");
[[nodiscard]] Result<Problem> read_problem(std::string_view text, const Domain& domain,
                                           std::string file = "<problem>");
// Reads a whole file; a missing or unreadable file gives a diagnostic, not an exception.
[[nodiscard]] Result<Domain> read_domain_file(const std::string& path);
[[nodiscard]] Result<Problem> read_problem_file(const std::string& path, const Domain& domain);

}  // namespace optio::pddl
