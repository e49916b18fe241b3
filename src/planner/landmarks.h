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
// Reasonable orderings (Hoffmann, Porteous and Sebastia, 2004, as LAMA
// approximates them): A is reasonably before B when achieving B first would
// mean deleting B again to achieve A. A "interferes" with B if A and B are
// mutex (mutexes.h), if every achiever of A deletes B, or if every achiever of
// A also adds a fact mutex with B. Each goal landmark B gets every fact
// landmark interfering with it; another landmark B gets those among the
// other parents (and their ancestors) of its greedy-necessary children. In
// blocksworld, this is what orders (on b c) before (on a b).
//
// LandmarkCount is LAMA's path-dependent lm-count, with Fast Downward's
// past/future status: a search node carries the landmarks it has reached
// ("past") and those it still needs ("future"). A landmark is past once true
// on the path; it is future if never reached, or reached but needed again: a
// goal that is false now, false now and greedy-necessarily before a landmark
// not yet past, or reached while a reasonable predecessor was not yet past (it
// then stays future until it is made true again). h = number of future
// landmarks. Deterministic: generation depends on the task only, and stops
// after a fixed amount of work (not a clock) on huge tasks.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/strong_id.h"
#include "planner/mutexes.h"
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
    std::vector<LandmarkId> natural_parents;     // unreachable without them (not greedy-necessary)
    std::vector<LandmarkId> reasonable_parents;  // landmarks to reach before this one (see above)
    [[nodiscard]] bool disjunctive() const { return facts.size() > 1; }
};

struct LandmarkGraph {
    std::vector<Landmark> landmarks;
    std::vector<std::vector<LandmarkId>> by_fact;  // fact -> landmarks containing it
    bool unsolvable = false;                       // some landmark has no relaxed-reachable achiever
    bool complete = true;                          // false if back-chaining stopped at the work budget
    [[nodiscard]] std::size_t size() const { return landmarks.size(); }
    [[nodiscard]] std::size_t ordering_count() const;  // greedy-necessary
    [[nodiscard]] std::size_t natural_ordering_count() const;
    [[nodiscard]] std::size_t reasonable_ordering_count() const;
    // The landmark that is exactly this single fact, if any.
    [[nodiscard]] const Landmark* find(FactId fact) const;
    [[nodiscard]] const Landmark* find(const std::vector<FactId>& disjunction) const;
};

struct LandmarkOptions {
    bool disjunctive = true;
    std::size_t max_disjunction = 4;
    bool reasonable_orderings = true;  // needs h^2 mutexes, skipped on tasks too big for them
    // Precondition visits of the relaxed explorations; past it, back-chaining
    // stops (the landmarks found so far stay sound).
    std::uint64_t work_budget = 300'000'000;
};

// What find_landmarks reads from the task alone (its delete relaxation, the
// units h^2 mutexes are computed over), built once per task and reused for
// any state and goal on it: the replanner's searches then pay only for what
// depends on the state. The task must outlive it.
struct LandmarkPreparation;
[[nodiscard]] std::shared_ptr<const LandmarkPreparation> prepare_landmarks(const GroundTask& task);
// Its h^2 units (mutexes.h: mutex_units), built on first use.
[[nodiscard]] const std::vector<MutexUnit>& prepared_mutex_units(const LandmarkPreparation& prepared);

[[nodiscard]] LandmarkGraph find_landmarks(const GroundTask& task, const State& initial,
                                           const Condition& goal, const LandmarkOptions& options = {});
// The same from a preparation of this task (the result is the same).
[[nodiscard]] LandmarkGraph find_landmarks(const GroundTask& task, const LandmarkPreparation& prepared,
                                           const State& initial, const Condition& goal,
                                           const LandmarkOptions& options = {});

class LandmarkCount {
public:
    LandmarkCount(const GroundTask& task, const LandmarkGraph& graph);

    // Words of a node's status: past bits, then future bits.
    [[nodiscard]] std::size_t words() const { return 2 * words_; }
    // Status of the initial node: past = true in `state`; future = the others,
    // and those true whose parents are not.
    void initial_status(const State& state, std::uint64_t* out) const;
    // Status of the node `state` reached from a node with status `parent` in `parent_state`.
    void progress(const std::uint64_t* parent, const State& parent_state, const State& state,
                  std::uint64_t* out) const;
    // Future landmarks (0 does not mean a goal state: goals beyond facts are not landmarks).
    [[nodiscard]] double value(const std::uint64_t* status) const;
    // Operators among `applicable` that make a future landmark true.
    void preferred(const std::uint64_t* status, const State& state, const std::vector<OperatorId>& applicable,
                   std::vector<OperatorId>& out) const;

private:
    [[nodiscard]] bool is_true(const Landmark& l, const State& state) const;
    void apply_orderings(const State& state, std::uint64_t* status) const;

    const GroundTask& task_;
    const LandmarkGraph& graph_;
    std::size_t words_;                         // per bit set
    std::vector<std::uint32_t> goals_;          // goal landmarks
    std::vector<std::uint32_t> with_children_;  // landmarks with greedy-necessary children
    std::vector<std::uint32_t> with_reasonable_;
};

}  // namespace optio::planner
