// Lifted preparation of a task for grounding: derived predicates become pseudo-actions, and
// conditions that would explode in disjunctive normal form get derived predicates of their own.
//
// Grounding brings every condition to disjunctive normal form (DNF). Nested quantifiers and
// disjunctions multiply out: (forall (?x) (or (p ?x) (q ?x))) has 2^n alternatives over n
// objects. As Fast Downward's translator does, such a sub-formula becomes a fresh derived
// predicate over its free variables, defined by an axiom, and the condition uses its atom:
//
//   - conditions are read in negation normal form (negation pushed to the atoms, imply as or),
//     so a compiled sub-formula is always used positively (the heuristics see it);
//   - each node gets an upper bound of its DNF size (atoms 1, and: product, or: sum, exists:
//     objects x body, forall: body ^ objects; static atoms and equalities count as true or
//     false, as grounding folds them);
//   - bottom-up, a node whose bound exceeds `max_dnf` has its largest parts replaced by atoms of
//     new derived predicates until it fits; an existential or a disjunction that still does not
//     fit becomes one as a whole. So every condition grounds to at most `max_dnf` alternatives.
//
// Every axiom (the domain's own and the introduced ones) then becomes pseudo-actions appended
// after the domain's actions: parameters = the head's parameters and the body's top-level
// existential variables (found by the grounder's joins, not enumerated), precondition = the body
// (one pseudo-action per top-level disjunct), effect = the head. Grounding reaches derived facts
// through them; split_axioms (axioms.h) turns their ground instances into the task's axioms.
// Actions keep their ids, predicates their ids (new ones come after), so plans need no mapping.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "pddl/ast.h"

namespace optio::planner {

struct ConditionAxiomOptions {
    std::size_t max_dnf = 256;  // DNF alternatives a condition may ground to before it is compiled
};

struct CompiledConditions {
    pddl::Domain domain;                    // the actions, then one pseudo-action per axiom body
    std::optional<pddl::Problem> problem;   // set if the goal was rewritten
    std::size_t real_actions = 0;           // actions before the pseudo-actions
    std::vector<std::uint32_t> strata;      // stratum of each pseudo-action
    std::vector<char> derived_predicate;    // per predicate of `domain`: defined by axioms
    std::size_t introduced_predicates = 0;  // derived predicates made for conditions
};

// nullopt when the domain has no axioms and no condition needs one: ground the task as it is.
// Throws DiagnosticError (planner.unstratified-axioms, planner.condition-too-deep).
[[nodiscard]] std::optional<CompiledConditions> compile_condition_axioms(
    const pddl::Domain& domain, const pddl::Problem& problem, const ConditionAxiomOptions& options = {});

}  // namespace optio::planner
