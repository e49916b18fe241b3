#include "planner/heuristic.h"

namespace optio::planner {
namespace heuristics {
std::unique_ptr<Heuristic> make_ff_heuristic(const GroundTask& task, const Condition& goal, bool use_costs);
std::unique_ptr<Heuristic> make_ff_add_heuristic(const GroundTask& task, const Condition& goal,
                                                 bool use_costs);
std::unique_ptr<Heuristic> make_hmax_heuristic(const GroundTask& task, const Condition& goal, bool use_costs);
}  // namespace heuristics

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task, const Condition& goal,
                                          bool use_costs) {
    switch (kind) {
        case HeuristicKind::ff:
            // Numeric tasks need Metric-FF's numeric planning graph; others get h_add supporters.
            if (task.numeric_count() == 0 && goal.numeric.empty())
                return heuristics::make_ff_add_heuristic(task, goal, use_costs);
            return heuristics::make_ff_heuristic(task, goal, use_costs);
        case HeuristicKind::hmax: return heuristics::make_hmax_heuristic(task, goal, use_costs);
    }
    return nullptr;
}

}  // namespace optio::planner
