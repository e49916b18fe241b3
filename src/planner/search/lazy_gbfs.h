// Lazy greedy best-first search as a resumable object, so that a portfolio
// can interleave two of them by expansions in one thread (deterministic, and
// fair against single-threaded peers). See gbfs.cpp for the search itself.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <vector>

#include "planner/heuristic.h"
#include "planner/landmarks.h"
#include "planner/search/search_space.h"

namespace optio::planner::search {

// What steers one greedy search beside its FF heuristic.
struct Guidance {
    bool goal_count_queues = true;    // landmark-count (or goal-count) queues beside FF's
    bool landmark_preferred = false;  // operators reaching a future landmark are preferred too
};

// What the searches of a portfolio share, built once per task and goal (the
// heuristic keeps only scratch space between evaluations). Must outlive them.
struct SharedParts {
    Heuristic& heuristic;  // FF, with its preferred operators
    const SuccessorGenerator& generator;
    const LandmarkCount* landmark_count;  // null: count goals instead
};

class LazyGreedySearch {
public:
    LazyGreedySearch(const GroundTask& task, const State& initial, const Condition& goal,
                     const SearchOptions& options, const Guidance& guidance, const SharedParts& shared);

    // Expands up to `budget` more states. Returns the outcome once the search
    // has ended (solved, unsolvable, gave_up, or a limit); nullopt if the
    // budget ran out first and run() can be called again.
    std::optional<SearchOutcome> run(std::uint64_t budget);

    // The plan and its cost once solved; the statistics so far (without seconds).
    [[nodiscard]] const SearchResult& result() const { return result_; }

private:
    struct Entry {
        std::uint32_t parent;
        OperatorId op;
    };
    // Bucket queue keyed by h (double, ordered), FIFO inside a bucket.
    class OpenList {
    public:
        void push(double h, Entry e) {
            buckets_[h].push_back(e);
            ++size_;
        }
        [[nodiscard]] bool empty() const { return size_ == 0; }
        Entry pop();

    private:
        std::map<double, std::deque<Entry>> buckets_;
        std::size_t size_ = 0;
    };

    // One popped entry: evaluated and expanded, or skipped. Returns the outcome if the search ends.
    std::optional<SearchOutcome> step(Entry entry);
    [[nodiscard]] double goal_count(const State& state) const;
    [[nodiscard]] bool any_open() const;

    const GroundTask& task_;
    const State& initial_;
    const Condition& goal_;
    const SearchOptions& options_;
    Guidance guidance_;
    SearchSpace space_;
    const SuccessorGenerator& generator_;
    Heuristic& heuristic_;
    const LandmarkCount* lm_count_;
    std::size_t lm_words_ = 0;
    std::vector<std::uint64_t> status_;  // lm_words_ per closed node, by state id: past and future landmarks
    std::vector<char> closed_;
    std::vector<double> g_values_;
    std::size_t queue_count_;
    // FF preferred, FF all, landmark-count preferred, landmark-count all.
    OpenList queues_[4];
    int priority_[4] = {0, 0, 0, 0};
    double best_h_ = Heuristic::DEAD_END;
    double best_goal_count_ = Heuristic::DEAD_END;
    std::vector<OperatorId> applicable_;
    std::vector<OperatorId> preferred_;
    std::vector<OperatorId> lm_preferred_;
    std::vector<char> is_preferred_;
    std::optional<SearchOutcome> ended_;
    SearchResult result_;
};

}  // namespace optio::planner::search
