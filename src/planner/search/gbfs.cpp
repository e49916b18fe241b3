// Lazy greedy best-first search with preferred operators (LAMA-style): a
// successor is queued with its parent's h and only evaluated when popped; two
// open lists (all successors / preferred successors) are served alternately,
// the preferred one boosted by 1000 turns whenever h improves. A second pair
// of lists orders by landmark count (lama-first), or by goal count when the
// task has no fact landmarks.
//
// greedy_best_first() runs two such searches as a portfolio, interleaved by
// expansions in one thread: lama-first, and the same search that also
// prefers operators reaching a future landmark (LAMA 2008). Neither
// dominates: the second solves blocksworld, depots and tetris instances the
// first gets lost on, and loses childsnack and visitall ones the first
// solves. Interleaving costs at most twice the better one's expansions (more
// in time where the other's expansions are slower).
#include "planner/search/lazy_gbfs.h"

namespace optio::planner::search {

LazyGreedySearch::Entry LazyGreedySearch::OpenList::pop() {
    auto it = buckets_.begin();
    Entry e = it->second.front();
    it->second.pop_front();
    if (it->second.empty()) buckets_.erase(it);
    --size_;
    return e;
}

LazyGreedySearch::LazyGreedySearch(const GroundTask& task, const State& initial, const Condition& goal,
                                   const SearchOptions& options, const Guidance& guidance,
                                   const SharedParts& shared)
    : task_(task),
      initial_(initial),
      goal_(goal),
      options_(options),
      guidance_(guidance),
      space_(task, options),
      generator_(shared.generator),
      heuristic_(shared.heuristic),
      lm_count_(guidance.goal_count_queues ? shared.landmark_count : nullptr),
      queue_count_(guidance.goal_count_queues ? 4 : 2),
      is_preferred_(task.actions.size(), 0) {
    lm_words_ = lm_count_ ? lm_count_->words() : 0;
    space_.insert(initial, SearchSpace::NONE, OperatorId());
    queues_[1].push(0.0, Entry{SearchSpace::NONE, OperatorId()});
}

// Goal conditions that are not fact landmarks count one each.
double LazyGreedySearch::goal_count(const State& state) const {
    double count = 0;
    if (!lm_count_)
        for (FactId f : goal_.positive) count += state.has(f) ? 0 : 1;
    for (FactId f : goal_.negative) count += state.has(f) ? 1 : 0;
    for (const NumericCondition& c : goal_.numeric) count += holds(c, state.values) ? 0 : 1;
    return count;
}

bool LazyGreedySearch::any_open() const {
    for (std::size_t q = 0; q < queue_count_; ++q)
        if (!queues_[q].empty()) return true;
    return false;
}

std::optional<SearchOutcome> LazyGreedySearch::run(std::uint64_t budget) {
    const std::uint64_t done = result_.statistics.expansions;
    const std::uint64_t stop = budget > UINT64_MAX - done ? UINT64_MAX : done + budget;
    while (!ended_ && result_.statistics.expansions < stop) {
        if (!any_open()) {
            ended_ = options_.cost_bound ? SearchOutcome::gave_up : SearchOutcome::unsolvable;
            break;
        }
        if (auto limit = space_.out_of_limits()) {
            ended_ = limit;
            break;
        }
        std::size_t pick = queue_count_;
        for (std::size_t q = 0; q < queue_count_; ++q)
            if (!queues_[q].empty() && (pick == queue_count_ || priority_[q] < priority_[pick])) pick = q;
        Entry entry = queues_[pick].pop();
        ++priority_[pick];
        ended_ = step(entry);
    }
    return ended_;
}

std::optional<SearchOutcome> LazyGreedySearch::step(Entry entry) {
    std::uint32_t id = 0;
    State state;
    State parent_state;
    double g = 0.0;
    if (entry.parent == SearchSpace::NONE) {
        state = initial_;
    } else {
        parent_state = space_.state(entry.parent);
        state = successor(task_, task_.actions[entry.op.index()], parent_state);
        g = g_values_[entry.parent] + space_.cost(entry.op);
        id = space_.insert(state, entry.parent, entry.op).first;
        ++result_.statistics.generated;
    }
    if (closed_.size() <= id) closed_.resize(id + 1, 0);
    if (closed_[id]) return std::nullopt;
    closed_[id] = 1;
    if (g_values_.size() <= id) g_values_.resize(id + 1, 0.0);
    g_values_[id] = g;
    if (lm_count_) {
        // Path-dependent: the status comes from the parent the node was first closed from.
        if (status_.size() < (id + 1) * lm_words_) status_.resize((id + 1) * lm_words_, 0);
        std::uint64_t* mine = &status_[id * lm_words_];
        if (entry.parent == SearchSpace::NONE)
            lm_count_->initial_status(state, mine);
        else
            lm_count_->progress(&status_[entry.parent * lm_words_], parent_state, state, mine);
    }
    if (options_.cost_bound && g >= *options_.cost_bound) return std::nullopt;
    if (holds(goal_, state)) {
        result_.plan = space_.plan_to(id);
        result_.cost = g;
        return SearchOutcome::solved;
    }
    const double h = heuristic_.evaluate(state, &preferred_);
    ++result_.statistics.evaluations;
    if (h == Heuristic::DEAD_END) return std::nullopt;
    const bool with_goal_count = guidance_.goal_count_queues;
    double gc = with_goal_count ? goal_count(state) : 0.0;
    if (lm_count_) gc += lm_count_->value(&status_[id * lm_words_]);
    bool progress = false;
    if (h < best_h_) best_h_ = h, progress = true;
    if (with_goal_count && gc < best_goal_count_) best_goal_count_ = gc, progress = true;
    if (progress) {
        priority_[0] -= 1000;
        priority_[2] -= 1000;
    }
    ++result_.statistics.expansions;
    generator_.applicable_operators(state, applicable_);
    if (lm_count_ && guidance_.landmark_preferred) {
        lm_count_->preferred(&status_[id * lm_words_], state, applicable_, lm_preferred_);
        preferred_.insert(preferred_.end(), lm_preferred_.begin(), lm_preferred_.end());
    }
    for (OperatorId op : preferred_) is_preferred_[op.index()] = 1;
    for (OperatorId op : applicable_) {
        const bool pref = is_preferred_[op.index()] != 0;
        if (pref) queues_[0].push(h, Entry{id, op});
        queues_[1].push(h, Entry{id, op});
        if (with_goal_count) {
            if (pref) queues_[2].push(gc, Entry{id, op});
            queues_[3].push(gc, Entry{id, op});
        }
    }
    for (OperatorId op : preferred_) is_preferred_[op.index()] = 0;
    return std::nullopt;
}

namespace {

// Expansions each search of the portfolio gets before the other's turn.
constexpr std::uint64_t PORTFOLIO_SLICE = 1000;

}  // namespace

SearchResult greedy_best_first(const GroundTask& task, const State& initial, const Condition& goal,
                               const SearchOptions& options) {
    const auto start = std::chrono::steady_clock::now();
    const std::shared_ptr<PreparedSearch> prepared = prepared_for(options, task, goal);
    std::optional<LandmarkGraph> graph;
    std::optional<LandmarkCount> landmark_count;
    if (options.goal_count_queues && options.landmarks) {
        graph = find_landmarks(task, prepared->landmarks(), initial, goal);
        SearchResult unsolvable;
        if (graph->unsolvable) return finished(unsolvable, SearchOutcome::unsolvable, start);
        if (graph->size() > 0) landmark_count.emplace(task, *graph);
    }
    const SharedParts shared{prepared->heuristic(), prepared->generator(),
                             landmark_count ? &*landmark_count : nullptr};
    const Guidance guidance{options.goal_count_queues, options.landmark_preferred};
    LazyGreedySearch first(task, initial, goal, options, guidance, shared);
    // The portfolio's second search differs only by preferring landmark
    // achievers: pointless without landmarks, or when the first does already.
    const bool portfolio = options.portfolio && shared.landmark_count && !options.landmark_preferred;
    const std::uint64_t slice = portfolio ? PORTFOLIO_SLICE : UINT64_MAX;
    // Alternate until one search ends: a plan or a proof of unsolvability
    // from either is final (both are complete); a limit stops both. The second
    // is only built once the first has used a slice (replans rarely need it).
    std::optional<LazyGreedySearch> second;
    const LazyGreedySearch* winner = &first;
    std::optional<SearchOutcome> outcome;
    while (!(outcome = first.run(slice))) {
        if (!second)
            second.emplace(task, initial, goal, options, Guidance{guidance.goal_count_queues, true}, shared);
        if ((outcome = second->run(slice))) {
            winner = &*second;
            break;
        }
    }
    SearchResult result;
    result.plan = winner->result().plan;
    result.cost = winner->result().cost;
    add_statistics(result.statistics, first.result().statistics);
    if (second) add_statistics(result.statistics, second->result().statistics);
    return finished(result, *outcome, start);
}

}  // namespace optio::planner::search
