// Use case writer: UseCase -> YAML in the canonical layout of
// docs/usecase-format.md. Diff-friendly: keys in a fixed order, one fact per
// line, empty sections left out, rules as literal blocks printed by the rule
// writer. Guarantees: read(write(x)) describes the same use case, and
// write(read(write(x))) == write(x).
#pragma once

#include <string>

#include "usecase/use_case.h"

namespace optio::usecase {

[[nodiscard]] std::string write_use_case(const UseCase& use_case);

}  // namespace optio::usecase
