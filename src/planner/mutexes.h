// Mutexes: pairs of facts that no state reachable from a given state holds
// together, found with h^2 (Haslum and Geffner, 2000) as a forward fixpoint
// over fact pairs. Reachability is over-approximated (negative and numeric
// conditions and conditional deletes are ignored), so every mutex reported is
// sound. Landmark orderings use them (landmarks.h: reasonable orderings).
//
//   MutexTable m = find_mutexes(task, state);
//   if (m.mutex(a, b)) ...   // a and b never hold together from `state` on
//
// The table costs facts^2 bits and a bounded amount of work; past either
// limit it is left empty (computed() is false, mutex() always false), which
// only means fewer orderings. Deterministic: the limits count work, not time.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/task.h"

namespace optio::planner {

struct MutexOptions {
    std::size_t max_facts = 12'000;           // 18 MB of pair bits at most
    std::uint64_t work_budget = 300'000'000;  // 64-bit word operations of the fixpoint
};

// An action (or one of its conditional effects with the action's own effects)
// as h^2 reads it; depends on the task alone, so it can be built once per task.
struct MutexUnit {
    std::vector<FactId> pre;
    std::vector<FactId> add;
    std::vector<FactId> del;  // unconditional deletes not re-added
};
class MutexTable {
public:
    MutexTable() = default;
    [[nodiscard]] bool computed() const { return words_ != 0; }
    [[nodiscard]] bool mutex(FactId a, FactId b) const {
        if (!computed()) return false;
        const std::uint64_t* row = &reachable_[a.index() * words_];
        return ((row[b.index() >> 6] >> (b.index() & 63)) & 1u) == 0;
    }
    // Unordered pairs of distinct, reachable facts that are mutex.
    [[nodiscard]] std::size_t pair_count() const;

private:
    friend MutexTable find_mutexes(const GroundTask&, const std::vector<MutexUnit>&, const State&,
                                   const MutexOptions&);
    std::size_t facts_ = 0;
    std::size_t words_ = 0;                 // per row; 0 = not computed
    std::vector<std::uint64_t> reachable_;  // row a, bit b: {a, b} reachable together
};

[[nodiscard]] std::vector<MutexUnit> mutex_units(const GroundTask& task);

[[nodiscard]] MutexTable find_mutexes(const GroundTask& task, const State& state,
                                      const MutexOptions& options = {});
// A lower bound on the length of every plan from `state` that makes all of
// `goal` true: the first layer of h^2's layered (Graphplan-like) expansion in
// which every pair of goal facts is reachable, counted up to `limit` (returned
// when the goal pairs are not reachable within `limit` layers; a pair not
// reachable at layer k cannot hold after k steps of any plan). Returns 0, no
// information, when the layers would cost more than `work_budget` 64-bit word
// operations. Negative, numeric and conditional-delete parts are ignored,
// which only makes the bound lower. Deterministic.
[[nodiscard]] std::size_t plan_length_bound(const GroundTask& task, const std::vector<MutexUnit>& units,
                                            const State& state, const std::vector<FactId>& goal,
                                            std::size_t limit, std::uint64_t work_budget = 4'000'000);

// The same with the units of mutex_units(task), built beforehand.
[[nodiscard]] MutexTable find_mutexes(const GroundTask& task, const std::vector<MutexUnit>& units,
                                      const State& state, const MutexOptions& options = {});

}  // namespace optio::planner
