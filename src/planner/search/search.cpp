#include "planner/search.h"

#include <fstream>

#include <sys/resource.h>
#include <unistd.h>

#include "planner/heuristic.h"
#include "planner/landmarks.h"
#include "planner/search/search_space.h"

namespace optio::planner {

std::size_t resident_memory_mb() {
    std::ifstream statm("/proc/self/statm");
    std::size_t pages = 0;
    std::size_t resident = 0;
    if (!(statm >> pages >> resident)) return 0;
    return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE)) / (1024 * 1024);
}

std::size_t peak_memory_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<std::size_t>(usage.ru_maxrss) / 1024;
}

PreparedSearch::PreparedSearch(const GroundTask& task, const Condition& goal)
    : task_(&task),
      goal_(goal),
      heuristic_(make_heuristic(HeuristicKind::ff, task, goal, false)),
      generator_(task) {}

PreparedSearch::~PreparedSearch() = default;

const LandmarkPreparation& PreparedSearch::landmarks() const {
    if (!landmarks_) landmarks_ = prepare_landmarks(*task_);
    return *landmarks_;
}

SearchResult run_search(const GroundTask& task, const State& initial, const Condition& goal,
                        const SearchOptions& options) {
    switch (options.algorithm) {
        case SearchAlgorithm::ehc: {
            // Both searches use one FF heuristic and successor generator.
            SearchOptions shared = options;
            shared.prepared = search::prepared_for(options, task, goal);
            SearchResult first = search::enforced_hill_climbing(task, initial, goal, shared);
            if (first.outcome != SearchOutcome::gave_up) return first;
            // Metric-FF: hill-climbing failed, restart with a complete search.
            SearchResult second = search::greedy_best_first(task, initial, goal, shared);
            search::add_statistics(second.statistics, first.statistics);
            second.statistics.seconds += first.statistics.seconds;
            return second;
        }
        case SearchAlgorithm::gbfs: return search::greedy_best_first(task, initial, goal, options);
        case SearchAlgorithm::wastar: return search::weighted_astar(task, initial, goal, options, false);
        case SearchAlgorithm::astar: return search::weighted_astar(task, initial, goal, options, true);
    }
    return {};
}

}  // namespace optio::planner
