// Eager weighted A* (f = g + w h) with re-opening; w = 1 with h_max is A*.
#include <memory>
#include <queue>
#include <tuple>

#include "planner/heuristic.h"
#include "planner/search/search_space.h"

namespace optio::planner::search {

SearchResult weighted_astar(const GroundTask& task, const State& initial, const Condition& goal,
                            const SearchOptions& options, bool admissible) {
    const auto start = std::chrono::steady_clock::now();
    SearchResult result;
    auto finish = [&](SearchOutcome outcome) { return finished(result, outcome, start); };
    const double weight = admissible ? 1.0 : options.weight;
    SearchSpace space(task, options);
    SuccessorGenerator generator(task);
    auto heuristic =
        make_heuristic(admissible ? HeuristicKind::hmax : HeuristicKind::ff, task, goal, task.has_costs);
    // (f, h, insertion counter, g, id): smallest first, FIFO among equals.
    using Entry = std::tuple<double, double, std::uint64_t, double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    std::vector<double> g;
    std::vector<double> h;
    std::uint64_t counter = 0;
    std::vector<OperatorId> applicable;

    space.insert(initial, SearchSpace::NONE, OperatorId());
    g.push_back(0.0);
    h.push_back(heuristic->evaluate(initial, nullptr));
    ++result.statistics.evaluations;
    if (h[0] == Heuristic::DEAD_END) return finish(SearchOutcome::unsolvable);
    open.emplace(weight * h[0], h[0], counter++, 0.0, 0);
    while (!open.empty()) {
        if (auto limit = space.out_of_limits()) return finish(*limit);
        const auto [f, hv, order, gv, id] = open.top();
        open.pop();
        if (gv > g[id]) continue;  // stale entry
        const State state = space.state(id);
        if (holds(goal, state)) {
            result.plan = space.plan_to(id);
            result.cost = gv;
            return finish(SearchOutcome::solved);
        }
        if (options.max_expansions && result.statistics.expansions >= *options.max_expansions)
            return finish(SearchOutcome::gave_up);
        ++result.statistics.expansions;
        generator.applicable_operators(state, applicable);
        for (OperatorId op : applicable) {
            const double ng = gv + space.cost(op);
            State next = successor(task, task.actions[op.index()], state);
            auto [nid, inserted] = space.insert(next, id, op);
            ++result.statistics.generated;
            if (inserted) {
                g.push_back(ng);
                h.push_back(heuristic->evaluate(next, nullptr));
                ++result.statistics.evaluations;
            } else if (ng < g[nid]) {
                g[nid] = ng;
                space.relink(nid, id, op);
            } else {
                continue;
            }
            if (h[nid] == Heuristic::DEAD_END) continue;
            if (options.cost_bound && ng + (admissible ? h[nid] : 0.0) >= *options.cost_bound) continue;
            open.emplace(ng + weight * h[nid], h[nid], counter++, ng, nid);
        }
    }
    return finish(options.cost_bound ? SearchOutcome::gave_up : SearchOutcome::unsolvable);
}

}  // namespace optio::planner::search
