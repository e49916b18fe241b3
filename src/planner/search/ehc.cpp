// Enforced hill-climbing (FF): from the current state, breadth-first search
// over helpful actions until a strictly better state is found; commit to it.
// Gives up (gave_up) when a breadth-first search runs dry; the caller then
// falls back to a complete search, as Metric-FF does.
#include <deque>
#include <memory>

#include "planner/heuristic.h"
#include "planner/search/search_space.h"

namespace optio::planner::search {

SearchResult enforced_hill_climbing(const GroundTask& task, const State& initial, const Condition& goal,
                                    const SearchOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    SearchResult result;
    auto finish = [&](SearchOutcome outcome) { return finished(result, outcome, start); };
    const std::shared_ptr<PreparedSearch> prepared = prepared_for(options, task, goal);
    const SuccessorGenerator& generator = prepared->generator();
    Heuristic& heuristic = prepared->heuristic();
    std::vector<OperatorId> preferred;
    State current = initial;
    double h = heuristic.evaluate(current, &preferred);
    ++result.statistics.evaluations;
    if (h == Heuristic::DEAD_END) return finish(SearchOutcome::unsolvable);
    std::vector<OperatorId> applicable_ops;
    // Checked on every evaluation, across iterations: each climb's fresh search
    // space would restart its own every-128-calls counter, and climbs that
    // improve within a few expansions never reached a check (a 20 s limit ran 34 s).
    std::uint64_t checks = 0;
    while (!holds(goal, current)) {
        SearchSpace space(task, options);
        space.insert(current, SearchSpace::NONE, OperatorId());
        std::vector<std::vector<OperatorId>> helpful{preferred};
        std::deque<std::uint32_t> queue{0};
        bool improved = false;
        while (!queue.empty() && !improved) {
            if (auto limit = limit_reached(options, ++checks)) return finish(*limit);
            const std::uint32_t id = queue.front();
            queue.pop_front();
            const State state = space.state(id);
            ++result.statistics.expansions;
            generator.applicable_operators(state, applicable_ops);
            std::vector<OperatorId> ops;
            if (!helpful[id].empty()) {
                for (OperatorId op : helpful[id])
                    if (applicable(task.actions[op.index()], state)) ops.push_back(op);
            }
            if (ops.empty()) ops = applicable_ops;
            for (OperatorId op : ops) {
                State next = successor(task, task.actions[op.index()], state);
                auto [nid, inserted] = space.insert(next, id, op);
                if (!inserted) continue;
                ++result.statistics.generated;
                if (auto limit = limit_reached(options, ++checks)) return finish(*limit);
                const double nh = heuristic.evaluate(next, &preferred);
                ++result.statistics.evaluations;
                helpful.push_back(preferred);
                if (nh == Heuristic::DEAD_END) continue;
                if (nh < h || holds(goal, next)) {
                    for (OperatorId step : space.plan_to(nid)) result.plan.push_back(step);
                    current = std::move(next);
                    h = nh;
                    improved = true;
                    break;
                }
                queue.push_back(nid);
            }
        }
        if (!improved) return finish(SearchOutcome::gave_up);
    }
    for (OperatorId op : result.plan) {
        const GroundAction& a = task.actions[op.index()];
        result.cost += !a.is_step() ? 0.0 : (task.has_costs ? a.cost : 1.0);
    }
    return finish(SearchOutcome::solved);
}

}  // namespace optio::planner::search
