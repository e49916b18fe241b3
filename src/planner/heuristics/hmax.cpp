// h_max: the most expensive goal fact under the delete relaxation, computed
// with Dijkstra over relaxed units. Numeric conditions are ignored, which
// keeps it admissible (a relaxation of a relaxation), so A* stays optimal.
#include <algorithm>
#include <queue>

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
    }

    double evaluate(const State& state, std::vector<OperatorId>* preferred) override {
        if (preferred) preferred->clear();
        std::fill(cost_.begin(), cost_.end(), DEAD_END);
        std::fill(unit_cost_.begin(), unit_cost_.end(), 0.0);
        using Entry = std::pair<double, std::uint32_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
        for (std::size_t u = 0; u < relaxed_.units.size(); ++u)
            counter_[u] = static_cast<std::uint32_t>(relaxed_.units[u].precondition.size());
        auto fire = [&](std::uint32_t u) {
            const RelaxedUnit& unit = relaxed_.units[u];
            const double c = unit_cost_[u] + unit.cost;
            for (FactId f : unit.add)
                if (c < cost_[f.index()]) {
                    cost_[f.index()] = c;
                    queue.emplace(c, f.value());
                }
        };
        for (std::size_t w = 0; w < state.words.size(); ++w) {
            std::uint64_t bits = state.words[w];
            while (bits != 0) {
                const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
                bits &= bits - 1;
                cost_[f] = 0.0;
                queue.emplace(0.0, static_cast<std::uint32_t>(f));
            }
        }
        for (std::uint32_t u : relaxed_.no_precondition) fire(u);
        while (!queue.empty()) {
            const auto [c, f] = queue.top();
            queue.pop();
            if (c > cost_[f]) continue;
            for (std::uint32_t u : relaxed_.precondition_of[f]) {
                unit_cost_[u] = std::max(unit_cost_[u], c);
                if (--counter_[u] == 0) fire(u);
            }
        }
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
};

}  // namespace

std::unique_ptr<Heuristic> make_hmax_heuristic(const GroundTask& task, const Condition& goal, bool use_costs);
std::unique_ptr<Heuristic> make_hmax_heuristic(const GroundTask& task, const Condition& goal,
                                               bool use_costs) {
    return std::make_unique<HmaxHeuristic>(task, goal, use_costs);
}

}  // namespace optio::planner::heuristics
