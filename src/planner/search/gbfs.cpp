// Lazy greedy best-first search with preferred operators (LAMA-style): a
// successor is queued with its parent's h and only evaluated when popped; two
// open lists (all successors / preferred successors) are served alternately,
// the preferred one boosted by 1000 turns whenever h improves.
#include <deque>
#include <map>
#include <memory>

#include "planner/heuristic.h"
#include "planner/search/search_space.h"

namespace optio::planner::search {
namespace {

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
    Entry pop() {
        auto it = buckets_.begin();
        Entry e = it->second.front();
        it->second.pop_front();
        if (it->second.empty()) buckets_.erase(it);
        --size_;
        return e;
    }

private:
    std::map<double, std::deque<Entry>> buckets_;
    std::size_t size_ = 0;
};

}  // namespace

SearchResult greedy_best_first(const GroundTask& task, const State& initial, const Condition& goal,
                               const SearchOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    SearchResult result;
    SearchSpace space(task, options);
    SuccessorGenerator generator(task);
    auto heuristic = make_heuristic(HeuristicKind::ff, task, goal, false);
    std::vector<char> closed;
    OpenList regular;
    OpenList preferred_list;
    std::vector<OperatorId> applicable;
    std::vector<OperatorId> preferred;
    std::vector<char> is_preferred(task.actions.size(), 0);
    std::vector<double> g_values;
    int regular_priority = 0;
    int preferred_priority = 0;
    double best_h = Heuristic::DEAD_END;

    auto finish = [&](SearchOutcome outcome) {
        result.outcome = outcome;
        result.statistics.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
    };

    space.insert(initial, SearchSpace::NONE, OperatorId());
    regular.push(0.0, Entry{SearchSpace::NONE, OperatorId()});
    while (!regular.empty() || !preferred_list.empty()) {
        if (auto limit = space.out_of_limits()) return finish(*limit);
        const bool use_preferred =
            !preferred_list.empty() && (regular.empty() || preferred_priority <= regular_priority);
        Entry entry = use_preferred ? preferred_list.pop() : regular.pop();
        (use_preferred ? preferred_priority : regular_priority)++;

        std::uint32_t id = 0;
        State state;
        double g = 0.0;
        if (entry.parent == SearchSpace::NONE) {
            state = initial;
            id = 0;
        } else {
            State parent_state = space.state(entry.parent);
            state = successor(task.actions[entry.op.index()], parent_state);
            g = g_values[entry.parent] + space.cost(entry.op);
            auto [sid, inserted] = space.insert(state, entry.parent, entry.op);
            id = sid;
            ++result.statistics.generated;
            (void)inserted;
        }
        if (closed.size() <= id) closed.resize(id + 1, 0);
        if (closed[id]) continue;
        closed[id] = 1;
        if (g_values.size() <= id) g_values.resize(id + 1, 0.0);
        g_values[id] = g;
        if (options.cost_bound && g >= *options.cost_bound) continue;
        if (holds(goal, state)) {
            result.plan = space.plan_to(id);
            result.cost = g;
            return finish(SearchOutcome::solved);
        }
        const double h = heuristic->evaluate(state, &preferred);
        ++result.statistics.evaluations;
        if (h == Heuristic::DEAD_END) continue;
        if (h < best_h) {
            best_h = h;
            preferred_priority -= 1000;
        }
        ++result.statistics.expansions;
        generator.applicable_operators(state, applicable);
        for (OperatorId op : preferred) is_preferred[op.index()] = 1;
        for (OperatorId op : applicable) {
            if (is_preferred[op.index()]) preferred_list.push(h, Entry{id, op});
            regular.push(h, Entry{id, op});
        }
        for (OperatorId op : preferred) is_preferred[op.index()] = 0;
    }
    return finish(options.cost_bound ? SearchOutcome::gave_up : SearchOutcome::unsolvable);
}

}  // namespace optio::planner::search
