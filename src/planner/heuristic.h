// Heuristics: estimate the distance from a state to a goal of a GroundTask.
//
// Each heuristic is built for one task and one goal (so replanning with a new
// goal needs no new grounding, only a new heuristic object, which is cheap).
// evaluate() returns DEAD_END only when the goal is provably unreachable from
// the state in the relaxation, so pruning such states keeps search complete.
// Heuristics that know "helpful" (preferred) operators fill `preferred`.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "planner/task.h"

namespace optio::planner {

class Heuristic {
public:
    static constexpr double DEAD_END = std::numeric_limits<double>::infinity();
    virtual ~Heuristic() = default;
    virtual double evaluate(const State& state, std::vector<OperatorId>* preferred) = 0;
};

enum class HeuristicKind {
    ff,    // relaxed plan length (or cost) from a numeric relaxed planning graph, Metric-FF style
    hmax,  // admissible: max over goal facts of the cheapest relaxed achievement (numeric conditions ignored)
};

// `use_costs`: count action costs instead of plan length.
[[nodiscard]] std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, const GroundTask& task,
                                                        const Condition& goal, bool use_costs);

}  // namespace optio::planner
