// Canonical, readable PDDL output. write(read(write(x))) == write(x).
#pragma once

#include <string>

#include "pddl/ast.h"

namespace optio::pddl {

[[nodiscard]] std::string write_domain(const Domain& domain);
[[nodiscard]] std::string write_problem(const Problem& problem, const Domain& domain);

}  // namespace optio::pddl
