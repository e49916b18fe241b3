// Derived predicates in the ground task: evaluating the axioms in a state.
//
// A ground axiom (GroundAxiom in task.h) says that its head fact holds when its body does. The
// derived facts of a state are the least fixpoint of the axioms, computed stratum by stratum
// (as PDDL 2.2 defines it and Fast Downward evaluates it):
//   - every derived fact starts false;
//   - in stratum order, the rules of one stratum fire until nothing changes. A rule's literals on
//     basic facts, on derived facts of lower strata and its negative literals (always on lower
//     strata, see pddl::axiom_strata) are fixed when its stratum starts, so they are tested once;
//     its positive literals on derived facts of its own stratum (recursion: reachability,
//     transitive closure) are counted down as those facts become true.
// The work per state is linear in the size of the rules.
//
//   AxiomEvaluator evaluator(task);   // after grounding (task.axiom_evaluator holds one)
//   evaluator.evaluate(state);        // sets exactly the derived facts that hold
//
// make_state() and successor(task, ...) call it, so every state a search sees holds its derived
// facts; heuristics see the axioms as zero-cost relaxed actions (heuristics/relaxed_units.h).
#pragma once

#include <cstdint>
#include <vector>

#include "planner/task.h"

namespace optio::planner {

class AxiomEvaluator {
public:
    // Reads task.axioms (sorted by stratum); keeps its own copy of what it needs. Every fact of a
    // predicate marked in `derived_predicate` (by pddl::PredicateId) is derived, also one no
    // axiom reaches: a state that lists it (a replanner's state) gets it recomputed, false.
    AxiomEvaluator(const GroundTask& task, const std::vector<char>& derived_predicate);

    // Replaces the derived facts of `state` by those its basic facts and values imply.
    void evaluate(State& state) const;

    [[nodiscard]] bool is_derived(FactId fact) const {
        return (derived_mask_[fact.index() >> 6] >> (fact.index() & 63)) & 1u;
    }

private:
    // Literals in one array: a rule's fixed positive ones are literals_[begin, negative), its
    // negative ones [negative, end) (tested once, when its stratum starts); `recursive` counts its
    // positive literals on derived facts of its own stratum, counted down as they become true.
    struct Rule {
        FactId head;
        std::uint32_t begin = 0;
        std::uint32_t negative = 0;
        std::uint32_t end = 0;
        std::uint32_t numeric = UINT32_MAX;  // index into numeric_, if the body compares numbers
        std::uint32_t recursive = 0;
    };
    struct Stratum {
        std::uint32_t first = 0;  // rules [first, last)
        std::uint32_t last = 0;
    };

    [[nodiscard]] bool fixed_part_holds(const Rule& rule, const State& state) const;

    std::vector<Rule> rules_;
    std::vector<FactId> literals_;
    std::vector<std::vector<NumericCondition>> numeric_;
    std::vector<Stratum> strata_;
    std::vector<std::uint64_t> derived_mask_;           // per state word
    std::vector<std::vector<std::uint32_t>> watchers_;  // derived fact -> rules of its stratum using it
};

// Moves the ground actions whose schema is an axiom's pseudo-action (schema index >= `real_actions`)
// out of task.actions into task.axioms, each with the stratum of its schema (`stratum_of_schema`,
// indexed by schema - real_actions), sorted by stratum; builds task.axiom_evaluator.
void split_axioms(GroundTask& task, std::size_t real_actions,
                  const std::vector<std::uint32_t>& stratum_of_schema,
                  const std::vector<char>& derived_predicate);

}  // namespace optio::planner
