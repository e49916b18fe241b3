// Landmarks of a ground task and LAMA's landmark-count heuristic.
//
// A landmark is a fact, or a disjunction of facts, that every plan from the
// initial state makes true at some point. find_landmarks() back-chains from
// the goal facts in the style of Richter, Helmert and Westphal (RHW, 2008):
// for a landmark L, the "first achievers" are the relaxed units (actions, or
// one conditional effect of an action) adding L that are relaxed-reachable
// without ever making L true; a fact in the precondition of every first
// achiever is a landmark ordered greedy-necessarily before L (it must hold
// right before L first becomes true); facts of one predicate that every first
// achiever needs one of form a disjunctive landmark (at most 4 facts). Only
// the propositional part is used: negative and numeric conditions are ignored,
// which only widens the set of achievers, so every landmark found is sound
// for numeric tasks too.
//
// LandmarkCount is LAMA's path-dependent lm-count: a search node carries the
// set of landmarks accepted along its path (a bitset of words() words); a
// landmark is accepted once it is true; h = number of landmarks still
// required: not accepted, or accepted but needed again (a goal that is false
// now, or false now and greedy-necessarily before a landmark not yet
// accepted). Deterministic: generation depends on the task only, and stops
// after a fixed amount of work (not a clock) on huge tasks.
#pragma once

#include <cstdint>
#include <vector>

#include "core/strong_id.h"
#include "planner/task.h"

namespace optio::planner {

using LandmarkId = StrongId<struct LandmarkTag>;

struct Landmark {
    std::vector<FactId> facts;          // one fact, or a disjunction (sorted)
    bool goal = false;                  // a goal fact: must hold at the end
    bool initially_true = false;        // holds in the state the landmarks were computed from
    std::vector<OperatorId> achievers;  // every operator with an effect adding one of the facts
    std::vector<LandmarkId> parents;    // greedy-necessary: parent true right before this first holds
    std::vector<LandmarkId> children;
    [[nodiscard]] bool disjunctive() const { return facts.size() > 1; }
};

struct LandmarkGraph {
    std::vector<Landmark> landmarks;
    std::vector<std::vector<LandmarkId>> by_fact;  // fact -> landmarks containing it
    bool unsolvable = false;                       // some landmark has no relaxed-reachable achiever
    bool complete = true;                          // false if back-chaining stopped at the work budget
    [[nodiscard]] std::size_t size() const { return landmarks.size(); }
    [[nodiscard]] std::size_t ordering_count() const;
    // The landmark that is exactly this single fact, if any.
    [[nodiscard]] const Landmark* find(FactId fact) const;
    [[nodiscard]] const Landmark* find(const std::vector<FactId>& disjunction) const;
};

struct LandmarkOptions {
    bool disjunctive = true;
    std::size_t max_disjunction = 4;
    // Precondition visits of the relaxed explorations; past it, back-chaining
    // stops (the landmarks found so far stay sound).
    std::uint64_t work_budget = 300'000'000;
};

[[nodiscard]] LandmarkGraph find_landmarks(const GroundTask& task, const State& initial,
                                           const Condition& goal, const LandmarkOptions& options = {});

class LandmarkCount {
public:
    LandmarkCount(const GroundTask& task, const LandmarkGraph& graph);

    [[nodiscard]] std::size_t words() const { return words_; }
    // Accepted set of the initial node: the landmarks true in `state`.
    void initial_accepted(const State& state, std::uint64_t* out) const;
    // Accepted set of the node reached by `op` from a node with set `parent`.
    void progress(const std::uint64_t* parent, OperatorId op, const State& state, std::uint64_t* out) const;
    // Landmarks still required (0 does not mean a goal state: goals beyond facts are not landmarks).
    [[nodiscard]] double value(const std::uint64_t* accepted, const State& state) const;
    // Operators among `applicable` that make a required landmark true.
    void preferred(const std::uint64_t* accepted, const State& state,
                   const std::vector<OperatorId>& applicable, std::vector<OperatorId>& out) const;

private:
    [[nodiscard]] bool is_true(const Landmark& l, const State& state) const;
    [[nodiscard]] bool required(std::size_t id, const std::uint64_t* accepted, const State& state) const;

    const LandmarkGraph& graph_;
    std::size_t words_;
    std::vector<std::uint32_t> watch_again_;  // goal landmarks and landmarks with children
    std::vector<std::vector<FactId>> adds_;   // operator -> every fact it may add
};

}  // namespace optio::planner
