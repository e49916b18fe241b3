// Search algorithms over a GroundTask, from any state to any goal.
//
//   ehc     enforced hill-climbing with helpful actions and the FF heuristic;
//           when it gets stuck, greedy best-first search takes over (Metric-FF)
//   gbfs    greedy best-first search, lazy evaluation, FF heuristic, preferred
//           operators in a second open list boosted on progress, alternated
//           with landmark-count open lists (LAMA's first iteration); by
//           default interleaved, by expansions, with the same search that
//           also prefers landmark achievers (a two-search portfolio)
//   wastar  weighted A* (f = g + w h), eager, FF heuristic with action costs
//   astar   A* with h_max: optimal plans (by metric cost, else length)
//
// Deterministic: ties break by insertion order; operators are generated in
// id order. All algorithms stop at the deadline or the memory limit.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "planner/task.h"

namespace optio::planner {

enum class SearchAlgorithm { ehc, gbfs, wastar, astar };

class Heuristic;
struct LandmarkPreparation;

// What gbfs builds from the task and the goal alone (the FF heuristic's
// relaxed task, the successor generator, the landmark generation's relaxed
// task and h^2 units), kept to be reused by later searches
// on the same task and goal: the replanner's, which then pay only for what
// depends on the state (the landmarks). Not thread-safe: one search at a time.
class PreparedSearch {
public:
    PreparedSearch(const GroundTask& task, const Condition& goal);
    ~PreparedSearch();
    PreparedSearch(const PreparedSearch&) = delete;
    PreparedSearch& operator=(const PreparedSearch&) = delete;

    // Built for this very task object and an equal goal.
    [[nodiscard]] bool serves(const GroundTask& task, const Condition& goal) const {
        return &task == task_ && goal == goal_;
    }
    [[nodiscard]] Heuristic& heuristic() const { return *heuristic_; }
    [[nodiscard]] const SuccessorGenerator& generator() const { return generator_; }
    // The task's parts of the landmark generation, built on first use.
    [[nodiscard]] const LandmarkPreparation& landmarks() const;

private:
    const GroundTask* task_;
    Condition goal_;
    std::unique_ptr<Heuristic> heuristic_;
    SuccessorGenerator generator_;
    mutable std::shared_ptr<const LandmarkPreparation> landmarks_;
};

struct SearchOptions {
    SearchAlgorithm algorithm = SearchAlgorithm::gbfs;
    double weight = 5.0;  // wastar
    std::optional<std::chrono::steady_clock::time_point> deadline;
    std::size_t memory_limit_mb = 0;   // 0 = none; checked against the resident set size
    std::optional<double> cost_bound;  // prune states with g >= bound (anytime search)
    bool goal_count_queues = true;     // gbfs: add goal-count open lists beside FF's (LAMA-like alternation)
    bool landmarks = true;  // gbfs: those lists count landmarks (LAMA's lm-count) where any are found
    bool landmark_preferred = false;  // gbfs: operators reaching a required landmark are preferred too
    // gbfs: interleave a second search with landmark_preferred (where landmarks exist).
    bool portfolio = true;
    // wastar/astar: give up after this many (deterministic budget).
    std::optional<std::uint64_t> max_expansions;
    // gbfs: reuse its heuristic and generator when it serves this task and goal (else ignored).
    std::shared_ptr<PreparedSearch> prepared;
};

enum class SearchOutcome { solved, unsolvable, gave_up, time_limit, memory_limit };

struct SearchStatistics {
    std::uint64_t expansions = 0;
    std::uint64_t evaluations = 0;
    std::uint64_t generated = 0;
    double seconds = 0.0;
};

struct SearchResult {
    SearchOutcome outcome = SearchOutcome::gave_up;
    std::vector<OperatorId> plan;
    double cost = 0.0;
    SearchStatistics statistics;
};

[[nodiscard]] SearchResult run_search(const GroundTask& task, const State& initial, const Condition& goal,
                                      const SearchOptions& options);

// Resident set size of this process in MB (Linux /proc), 0 if unknown.
[[nodiscard]] std::size_t resident_memory_mb();
// Peak resident set size of this process in MB.
[[nodiscard]] std::size_t peak_memory_mb();

}  // namespace optio::planner
