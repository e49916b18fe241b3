// What every search algorithm shares: the state registry with parent links,
// the limit checks and plan extraction.
#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "planner/search.h"
#include "planner/search/state_registry.h"

namespace optio::planner::search {

// The time limit on every call, the memory limit (a /proc read) every 1024th
// `tick`. Callers that must not miss a deadline call it on every evaluation.
inline std::optional<SearchOutcome> limit_reached(const SearchOptions& options, std::uint64_t tick) {
    if (options.deadline && std::chrono::steady_clock::now() > *options.deadline)
        return SearchOutcome::time_limit;
    if (options.memory_limit_mb > 0 && (tick & 1023) == 0 && resident_memory_mb() > options.memory_limit_mb)
        return SearchOutcome::memory_limit;
    return std::nullopt;
}

class SearchSpace {
public:
    SearchSpace(const GroundTask& task, const SearchOptions& options)
        : task_(task),
          options_(options),
          registry_(task.fact_count() == 0 ? 0 : (task.fact_count() + 63) / 64, task.numeric_count()) {}

    // Interns `state` reached from `parent` by `op`; returns (id, new?).
    std::pair<std::uint32_t, bool> insert(const State& state, std::uint32_t parent, OperatorId op) {
        auto [id, inserted] = registry_.insert(state);
        if (inserted) {
            parent_.push_back(parent);
            operator_.push_back(op);
        }
        return {id, inserted};
    }
    void relink(std::uint32_t id, std::uint32_t parent, OperatorId op) {
        parent_[id] = parent;
        operator_[id] = op;
    }
    [[nodiscard]] State state(std::uint32_t id) const { return registry_.get(id); }
    [[nodiscard]] std::size_t size() const { return registry_.size(); }

    [[nodiscard]] std::vector<OperatorId> plan_to(std::uint32_t id) const {
        std::vector<OperatorId> plan;
        while (parent_[id] != NONE) {
            plan.push_back(operator_[id]);
            id = parent_[id];
        }
        return {plan.rbegin(), plan.rend()};
    }

    // Returns an outcome if a limit is hit (checked cheaply, every 128 calls).
    std::optional<SearchOutcome> out_of_limits() {
        if ((++ticks_ & 127) != 0) return std::nullopt;
        return limit_reached(options_, ticks_);
    }

    [[nodiscard]] double cost(OperatorId op) const {
        const GroundAction& a = task_.actions[op.index()];
        if (!a.is_step()) return 0.0;
        return task_.has_costs ? a.cost : 1.0;
    }

    static constexpr std::uint32_t NONE = 0xffffffffu;

private:
    const GroundTask& task_;
    const SearchOptions& options_;
    StateRegistry registry_;
    std::vector<std::uint32_t> parent_;
    std::vector<OperatorId> operator_;
    std::uint64_t ticks_ = 0;
};

// Adds the counts of `part` (not its seconds) to `total`.
inline void add_statistics(SearchStatistics& total, const SearchStatistics& part) {
    total.expansions += part.expansions;
    total.evaluations += part.evaluations;
    total.generated += part.generated;
}

// The options' prepared parts if they serve this task and goal, else new ones.
inline std::shared_ptr<PreparedSearch> prepared_for(const SearchOptions& options, const GroundTask& task,
                                                    const Condition& goal) {
    if (options.prepared && options.prepared->serves(task, goal)) return options.prepared;
    return std::make_shared<PreparedSearch>(task, goal);
}

// Stamps the outcome and the elapsed time on `result` and returns a copy.
inline SearchResult finished(SearchResult& result, SearchOutcome outcome,
                             std::chrono::steady_clock::time_point start) {
    result.outcome = outcome;
    result.statistics.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

SearchResult greedy_best_first(const GroundTask& task, const State& initial, const Condition& goal,
                               const SearchOptions& options);
SearchResult enforced_hill_climbing(const GroundTask& task, const State& initial, const Condition& goal,
                                    const SearchOptions& options);
SearchResult weighted_astar(const GroundTask& task, const State& initial, const Condition& goal,
                            const SearchOptions& options, bool admissible);

}  // namespace optio::planner::search
