// h_max: the most expensive goal fact under the delete relaxation, computed
// with Dijkstra over relaxed units. Numeric conditions are ignored, which
// keeps it admissible (a relaxation of a relaxation), so A* stays optimal.
#include <algorithm>
#include <functional>

#include "planner/heuristic.h"
#include "planner/heuristics/relaxed_units.h"

namespace optio::planner::heuristics {
namespace {

class HmaxHeuristic final : public Heuristic {
public:
    HmaxHeuristic(const GroundTask& task, const Condition& goal, bool use_costs)
        : goal_(goal), relaxed_(build_relaxed_task(task, use_costs)) {
        cost_.resize(task.fact_count());
        unit_cost_.resize(relaxed_.units.size());
        counter_.resize(relaxed_.units.size());
        initial_counter_.resize(relaxed_.units.size());
        for (std::size_t u = 0; u < relaxed_.units.size(); ++u)
            initial_counter_[u] = static_cast<std::uint32_t>(relaxed_.units[u].precondition.size());
        is_goal_.assign(task.fact_count(), 0);
        for (FactId f : goal_.positive)
            if (!is_goal_[f.index()]) {
                is_goal_[f.index()] = 1;
                ++goal_facts_;
            }
    }

    double evaluate(const State& state, std::vector<OperatorId>* preferred) override {
        if (preferred) preferred->clear();
        std::fill(cost_.begin(), cost_.end(), DEAD_END);
        std::fill(unit_cost_.begin(), unit_cost_.end(), 0.0);
        std::copy(initial_counter_.begin(), initial_counter_.end(), counter_.begin());
        // A min-heap on (cost, fact), kept between calls to spare its allocation.
        heap_.clear();
        auto push = [&](double c, std::uint32_t f) {
            heap_.emplace_back(c, f);
            std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
        };
        auto fire = [&](std::uint32_t u) {
            const RelaxedUnit& unit = relaxed_.units[u];
            const double c = unit_cost_[u] + unit.cost;
            for (FactId f : unit.add)
                if (c < cost_[f.index()]) {
                    cost_[f.index()] = c;
                    push(c, f.value());
                }
        };
        for (std::size_t w = 0; w < state.words.size(); ++w) {
            std::uint64_t bits = state.words[w];
            while (bits != 0) {
                const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
                bits &= bits - 1;
                cost_[f] = 0.0;
                push(0.0, static_cast<std::uint32_t>(f));
            }
        }
        for (std::uint32_t u : relaxed_.no_precondition) fire(u);
        // Dijkstra order: a fact popped has its final cost, so once every goal
        // fact is popped h is known (the same value as a full fixpoint).
        std::size_t goals_left = goal_facts_;
        while (!heap_.empty() && goals_left > 0) {
            std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
            const auto [c, f] = heap_.back();
            heap_.pop_back();
            if (c > cost_[f]) continue;
            if (is_goal_[f]) {
                is_goal_[f] = 2;  // settled
                --goals_left;
            }
            for (std::uint32_t u : relaxed_.precondition_of[f]) {
                unit_cost_[u] = std::max(unit_cost_[u], c);
                if (--counter_[u] == 0) fire(u);
            }
        }
        for (FactId f : goal_.positive) is_goal_[f.index()] = 1;
        double h = 0.0;
        for (FactId f : goal_.positive) h = std::max(h, cost_[f.index()]);
        return h;
    }

private:
    Condition goal_;
    RelaxedTask relaxed_;
    std::vector<double> cost_;
    std::vector<double> unit_cost_;
    std::vector<std::uint32_t> counter_;
    std::vector<std::uint32_t> initial_counter_;  // per unit: its precondition's size
    std::vector<char> is_goal_;                   // per fact: 1 goal, 2 goal popped (during evaluate)
    std::size_t goal_facts_ = 0;
    std::vector<std::pair<double, std::uint32_t>> heap_;
};

}  // namespace

std::unique_ptr<Heuristic> make_hmax_heuristic(const GroundTask& task, const Condition& goal, bool use_costs);
std::unique_ptr<Heuristic> make_hmax_heuristic(const GroundTask& task, const Condition& goal,
                                               bool use_costs) {
    return std::make_unique<HmaxHeuristic>(task, goal, use_costs);
}

}  // namespace optio::planner::heuristics
