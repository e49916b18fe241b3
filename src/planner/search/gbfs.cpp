// Lazy greedy best-first search with preferred operators (LAMA-style): a
// successor is queued with its parent's h and only evaluated when popped; two
// open lists (all successors / preferred successors) are served alternately,
// the preferred one boosted by 1000 turns whenever h improves. A second pair
// of lists orders by landmark count (lama-first), or by goal count when the
// task has no fact landmarks.
#include <deque>
#include <map>
#include <memory>
#include <optional>

#include "planner/heuristic.h"
#include "planner/landmarks.h"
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
    // Queues: FF preferred, FF all, landmark-count preferred, landmark-count
    // all. Without landmarks, goal count stands in (goals are landmarks too).
    const bool with_goal_count = options.goal_count_queues;
    std::optional<LandmarkGraph> graph;
    std::optional<LandmarkCount> lm_count;
    if (with_goal_count && options.landmarks) {
        graph = find_landmarks(task, initial, goal);
        if (graph->size() > 0) lm_count.emplace(task, *graph);
    }
    const std::size_t lm_words = lm_count ? lm_count->words() : 0;
    std::vector<std::uint64_t> status;  // lm_words per closed node, by state id: past and future landmarks
    std::vector<OperatorId> lm_preferred;
    const std::size_t queue_count = with_goal_count ? 4 : 2;
    OpenList queues[4];
    int priority[4] = {0, 0, 0, 0};
    std::vector<OperatorId> applicable;
    std::vector<OperatorId> preferred;
    std::vector<char> is_preferred(task.actions.size(), 0);
    std::vector<double> g_values;
    double best_h = Heuristic::DEAD_END;
    double best_goal_count = Heuristic::DEAD_END;
    // Goal conditions that are not fact landmarks count one each.
    auto goal_count = [&](const State& state) {
        double count = 0;
        if (!lm_count)
            for (FactId f : goal.positive) count += state.has(f) ? 0 : 1;
        for (FactId f : goal.negative) count += state.has(f) ? 1 : 0;
        for (const NumericCondition& c : goal.numeric) count += holds(c, state.values) ? 0 : 1;
        return count;
    };
    auto any_open = [&] {
        for (std::size_t q = 0; q < queue_count; ++q)
            if (!queues[q].empty()) return true;
        return false;
    };

    auto finish = [&](SearchOutcome outcome) { return finished(result, outcome, start); };

    if (graph && graph->unsolvable) return finish(SearchOutcome::unsolvable);
    space.insert(initial, SearchSpace::NONE, OperatorId());
    queues[1].push(0.0, Entry{SearchSpace::NONE, OperatorId()});
    while (any_open()) {
        if (auto limit = space.out_of_limits()) return finish(*limit);
        std::size_t pick = queue_count;
        for (std::size_t q = 0; q < queue_count; ++q)
            if (!queues[q].empty() && (pick == queue_count || priority[q] < priority[pick])) pick = q;
        Entry entry = queues[pick].pop();
        ++priority[pick];

        std::uint32_t id = 0;
        State state;
        State parent_state;
        double g = 0.0;
        if (entry.parent == SearchSpace::NONE) {
            state = initial;
            id = 0;
        } else {
            parent_state = space.state(entry.parent);
            state = successor(task.actions[entry.op.index()], parent_state);
            g = g_values[entry.parent] + space.cost(entry.op);
            id = space.insert(state, entry.parent, entry.op).first;
            ++result.statistics.generated;
        }
        if (closed.size() <= id) closed.resize(id + 1, 0);
        if (closed[id]) continue;
        closed[id] = 1;
        if (g_values.size() <= id) g_values.resize(id + 1, 0.0);
        g_values[id] = g;
        if (lm_count) {
            // Path-dependent: the status comes from the parent the node was first closed from.
            if (status.size() < (id + 1) * lm_words) status.resize((id + 1) * lm_words, 0);
            std::uint64_t* mine = &status[id * lm_words];
            if (entry.parent == SearchSpace::NONE)
                lm_count->initial_status(state, mine);
            else
                lm_count->progress(&status[entry.parent * lm_words], parent_state, state, mine);
        }
        if (options.cost_bound && g >= *options.cost_bound) continue;
        if (holds(goal, state)) {
            result.plan = space.plan_to(id);
            result.cost = g;
            return finish(SearchOutcome::solved);
        }
        const double h = heuristic->evaluate(state, &preferred);
        ++result.statistics.evaluations;
        if (h == Heuristic::DEAD_END) continue;
        double gc = with_goal_count ? goal_count(state) : 0.0;
        if (lm_count) gc += lm_count->value(&status[id * lm_words]);
        bool progress = false;
        if (h < best_h) best_h = h, progress = true;
        if (with_goal_count && gc < best_goal_count) best_goal_count = gc, progress = true;
        if (progress) {
            priority[0] -= 1000;
            priority[2] -= 1000;
        }
        ++result.statistics.expansions;
        generator.applicable_operators(state, applicable);
        if (lm_count && options.landmark_preferred) {
            lm_count->preferred(&status[id * lm_words], state, applicable, lm_preferred);
            preferred.insert(preferred.end(), lm_preferred.begin(), lm_preferred.end());
        }
        for (OperatorId op : preferred) is_preferred[op.index()] = 1;
        for (OperatorId op : applicable) {
            const bool pref = is_preferred[op.index()] != 0;
            if (pref) queues[0].push(h, Entry{id, op});
            queues[1].push(h, Entry{id, op});
            if (with_goal_count) {
                if (pref) queues[2].push(gc, Entry{id, op});
                queues[3].push(gc, Entry{id, op});
            }
        }
        for (OperatorId op : preferred) is_preferred[op.index()] = 0;
    }
    return finish(options.cost_bound ? SearchOutcome::gave_up : SearchOutcome::unsolvable);
}

}  // namespace optio::planner::search
