// FF heuristic for tasks without numeric variables, as Fast Downward computes
// it: h_add costs with a best supporter per fact, then the relaxed plan traced
// back from the goal through the best supporters; preferred operators are the
// relaxed plan's operators applicable in the state. On propositional tasks its
// relaxed plans guide greedy search far better than FF's layer-by-layer
// extraction (blocksworld-50: 1,955 expansions against 800,000 measured).
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "planner/heuristic.h"
#include "planner/heuristics/relaxed_units.h"

namespace optio::planner::heuristics {
namespace {

constexpr double UNREACHED = std::numeric_limits<double>::infinity();
constexpr std::uint32_t NO_UNIT = UINT32_MAX;

class FfAddHeuristic final : public Heuristic {
public:
    FfAddHeuristic(const GroundTask& task, const Condition& goal, bool use_costs)
        : goal_(goal), relaxed_(build_relaxed_task(task, use_costs)) {
        cost_.resize(task.fact_count());
        supporter_.resize(task.fact_count());
        unit_cost_.resize(relaxed_.units.size());
        counter_.resize(relaxed_.units.size());
        fact_mark_.resize(task.fact_count(), 0);
        unit_mark_.resize(relaxed_.units.size(), 0);
        action_mark_.resize(task.actions.size(), 0);
        is_goal_.assign(task.fact_count(), 0);
        for (FactId f : goal_.positive) is_goal_[f.index()] = 1;
        integral_ = std::all_of(relaxed_.units.begin(), relaxed_.units.end(), [](const RelaxedUnit& u) {
            return u.cost >= 0 && u.cost <= 1000 && u.cost == std::floor(u.cost);
        });
    }

    double evaluate(const State& state, std::vector<OperatorId>* preferred) override {
        if (preferred) preferred->clear();
        if (!explore(state)) return DEAD_END;
        return extract(state, preferred);
    }

private:
    void push(double c, std::uint32_t f) {
        if (integral_) {
            const auto b = static_cast<std::size_t>(c);
            if (buckets_.size() <= b) buckets_.resize(b + 1);
            buckets_[b].push_back(f);
        } else {
            heap_.emplace(c, f);
        }
    }

    void fire(std::uint32_t u) {
        const double c = unit_cost_[u];
        for (FactId q : relaxed_.units[u].add)
            if (c < cost_[q.index()]) {
                cost_[q.index()] = c;
                supporter_[q.index()] = u;
                push(c, q.value());
            }
    }

    void reached(double c, std::uint32_t f) {
        for (std::uint32_t u : relaxed_.precondition_of[f]) {
            unit_cost_[u] += c;
            if (--counter_[u] == 0) fire(u);
        }
    }

    // h_add from `state`; false if a goal fact is unreachable. Stops once every goal fact is settled.
    bool explore(const State& state) {
        std::fill(cost_.begin(), cost_.end(), UNREACHED);
        for (std::size_t u = 0; u < relaxed_.units.size(); ++u) {
            counter_[u] = static_cast<std::uint32_t>(relaxed_.units[u].precondition.size());
            unit_cost_[u] = relaxed_.units[u].cost;
        }
        for (auto& b : buckets_) b.clear();
        heap_ = {};
        std::size_t goals_left = goal_.positive.size();
        for (std::size_t w = 0; w < state.words.size(); ++w)
            for (std::uint64_t bits = state.words[w]; bits != 0; bits &= bits - 1) {
                const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
                cost_[f] = 0;
                supporter_[f] = NO_UNIT;
                push(0, static_cast<std::uint32_t>(f));
            }
        for (std::uint32_t u : relaxed_.no_precondition) fire(u);
        auto settle = [&](double c, std::uint32_t f) {
            if (c > cost_[f]) return false;  // a stale entry
            if (is_goal_[f] && --goals_left == 0) return true;
            reached(c, f);
            return false;
        };
        if (goals_left == 0) return true;
        if (integral_) {
            for (std::size_t b = 0; b < buckets_.size(); ++b)
                for (std::size_t i = 0; i < buckets_[b].size(); ++i)  // fire() may append to this bucket
                    if (settle(static_cast<double>(b), buckets_[b][i])) return true;
        } else {
            while (!heap_.empty()) {
                const auto [c, f] = heap_.top();
                heap_.pop();
                if (settle(c, f)) return true;
            }
        }
        return false;
    }

    double extract(const State& state, std::vector<OperatorId>* preferred) {
        if (++stamp_ == 0) {
            std::fill(fact_mark_.begin(), fact_mark_.end(), 0);
            std::fill(unit_mark_.begin(), unit_mark_.end(), 0);
            std::fill(action_mark_.begin(), action_mark_.end(), 0);
            stamp_ = 1;
        }
        double value = 0.0;
        bool open_goal = false;
        stack_.clear();
        for (FactId f : goal_.positive) {
            stack_.push_back(f.value());
            open_goal |= !state.has(f);
        }
        while (!stack_.empty()) {
            const std::uint32_t f = stack_.back();
            stack_.pop_back();
            if (fact_mark_[f] == stamp_) continue;
            fact_mark_[f] = stamp_;
            const std::uint32_t u = supporter_[f];
            if (cost_[f] == 0 && (u == NO_UNIT || state.has(FactId(f)))) continue;
            if (u == NO_UNIT || unit_mark_[u] == stamp_) continue;
            unit_mark_[u] = stamp_;
            const RelaxedUnit& unit = relaxed_.units[u];
            if (!unit.axiom && action_mark_[unit.action.index()] != stamp_) {
                action_mark_[unit.action.index()] = stamp_;
                value += unit.cost;
                if (preferred && std::all_of(unit.precondition.begin(), unit.precondition.end(),
                                             [&](FactId p) { return state.has(p); }))
                    preferred->push_back(unit.action);
            }
            for (FactId p : unit.precondition) stack_.push_back(p.value());
        }
        if (preferred) std::sort(preferred->begin(), preferred->end());
        // Zero-cost relaxed plans for non-goal states would hide progress: count at least one step.
        if (value <= 0.0 && open_goal) value = 1e-3;
        return value;
    }

    Condition goal_;
    RelaxedTask relaxed_;
    std::vector<double> cost_;
    std::vector<std::uint32_t> supporter_;
    std::vector<double> unit_cost_;
    std::vector<std::uint32_t> counter_;
    std::vector<std::uint32_t> fact_mark_;
    std::vector<std::uint32_t> unit_mark_;
    std::vector<std::uint32_t> action_mark_;
    std::vector<char> is_goal_;
    std::uint32_t stamp_ = 0;
    bool integral_ = true;
    std::vector<std::vector<std::uint32_t>> buckets_;
    std::priority_queue<std::pair<double, std::uint32_t>, std::vector<std::pair<double, std::uint32_t>>,
                        std::greater<>>
        heap_;
    std::vector<std::uint32_t> stack_;
};

}  // namespace

std::unique_ptr<Heuristic> make_ff_add_heuristic(const GroundTask& task, const Condition& goal,
                                                 bool use_costs);
std::unique_ptr<Heuristic> make_ff_add_heuristic(const GroundTask& task, const Condition& goal,
                                                 bool use_costs) {
    return std::make_unique<FfAddHeuristic>(task, goal, use_costs);
}

}  // namespace optio::planner::heuristics
