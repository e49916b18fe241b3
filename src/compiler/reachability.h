// Internal to the compiler: relaxed reachability (delete effects, negative and
// numeric conditions ignored) over the compiled domain and one problem, by a
// semi-naive fixpoint on lifted actions (no full grounding). Gives, per
// problem, which actions can ever apply and, for each unreachable goal, the
// chain of facts back to the first one that no action can add.
#pragma once

#include <string>
#include <vector>

#include "compiler/compiler.h"
#include "core/diagnostic.h"
#include "pddl/ast.h"
#include "usecase/use_case.h"

namespace optio::compiler {

struct ReachabilityReport {
    std::vector<bool> applicable;  // per domain action
    struct Unreachable {
        std::size_t goal = 0;            // index in the problem's goal conjunction
        std::string goal_text;           // "(said_bye patient01)"
        std::string blocking_fact;       // the first fact on the way that no action can add
        std::vector<std::string> chain;  // "(x) is added by a, which needs (y)"
    };
    std::vector<Unreachable> unreachable;
};

[[nodiscard]] ReachabilityReport relaxed_reachability(const pddl::Domain& domain,
                                                      const pddl::Problem& problem);

// The diagnostics of the report for this problem (unreachable goals, errors),
// located at the goal facts of the use case problem.
[[nodiscard]] std::vector<Diagnostic> unreachable_goal_diagnostics(const ReachabilityReport& report,
                                                                   const usecase::Problem& problem);

}  // namespace optio::compiler
