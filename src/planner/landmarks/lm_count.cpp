// LAMA's landmark-count heuristic over past/future landmark bit sets (see landmarks.h).
#include <algorithm>

#include "planner/landmarks.h"

namespace optio::planner {
namespace {

bool test(const std::uint64_t* bits, std::size_t i) {
    return (bits[i >> 6] >> (i & 63)) & 1u;
}
void set(std::uint64_t* bits, std::size_t i) {
    bits[i >> 6] |= std::uint64_t{1} << (i & 63);
}

}  // namespace

LandmarkCount::LandmarkCount(const GroundTask& task, const LandmarkGraph& graph)
    : task_(task), graph_(graph), words_(std::max<std::size_t>(1, (graph.size() + 63) / 64)) {
    for (std::size_t i = 0; i < graph.size(); ++i) {
        const Landmark& l = graph.landmarks[i];
        const auto id = static_cast<std::uint32_t>(i);
        if (l.goal) goals_.push_back(id);
        if (!l.children.empty()) with_children_.push_back(id);
        if (!l.reasonable_parents.empty()) with_reasonable_.push_back(id);
    }
}

bool LandmarkCount::is_true(const Landmark& l, const State& state) const {
    return std::any_of(l.facts.begin(), l.facts.end(), [&](FactId f) { return state.has(f); });
}

void LandmarkCount::initial_status(const State& state, std::uint64_t* out) const {
    std::uint64_t* past = out;
    std::uint64_t* future = out + words_;
    std::fill(out, out + 2 * words_, 0);
    for (std::size_t i = 0; i < graph_.size(); ++i)
        if (is_true(graph_.landmarks[i], state)) set(past, i);
    for (std::size_t i = 0; i < graph_.size(); ++i) {
        const Landmark& l = graph_.landmarks[i];
        if (!test(past, i)) {
            set(future, i);
            continue;
        }
        // True already, but a predecessor is not: it must be made true again after it.
        auto unreached = [&](LandmarkId p) { return !test(past, p.index()); };
        if (std::any_of(l.parents.begin(), l.parents.end(), unreached) ||
            std::any_of(l.reasonable_parents.begin(), l.reasonable_parents.end(), unreached))
            set(future, i);
    }
}

void LandmarkCount::progress(const std::uint64_t* parent, const State& parent_state, const State& state,
                             std::uint64_t* out) const {
    const std::uint64_t* parent_future = parent + words_;
    std::uint64_t* past = out;
    std::uint64_t* future = out + words_;
    std::copy(parent, parent + words_, past);
    std::fill(future, future + words_, 0);
    // Only a future landmark changes: it stays future unless this step made it true.
    for (std::size_t w = 0; w < words_; ++w)
        for (std::uint64_t bits = parent_future[w]; bits != 0; bits &= bits - 1) {
            const std::size_t i = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
            const Landmark& l = graph_.landmarks[i];
            if (is_true(l, state) && !is_true(l, parent_state))
                set(past, i);
            else
                set(future, i);
        }
    apply_orderings(state, out);
}

void LandmarkCount::apply_orderings(const State& state, std::uint64_t* status) const {
    const std::uint64_t* past = status;
    std::uint64_t* future = status + words_;
    for (std::uint32_t i : goals_)
        if (!is_true(graph_.landmarks[i], state)) set(future, i);
    for (std::uint32_t i : with_children_) {
        const Landmark& l = graph_.landmarks[i];
        if (test(future, i) || is_true(l, state)) continue;
        if (std::any_of(l.children.begin(), l.children.end(),
                        [&](LandmarkId c) { return !test(past, c.index()); }))
            set(future, i);
    }
    for (std::uint32_t i : with_reasonable_) {
        const Landmark& l = graph_.landmarks[i];
        if (std::any_of(l.reasonable_parents.begin(), l.reasonable_parents.end(),
                        [&](LandmarkId p) { return !test(past, p.index()); }))
            set(future, i);
    }
}

double LandmarkCount::value(const std::uint64_t* status) const {
    std::size_t count = 0;
    for (std::size_t w = 0; w < words_; ++w)
        count += static_cast<std::size_t>(__builtin_popcountll(status[words_ + w]));
    return static_cast<double>(count);
}

void LandmarkCount::preferred(const std::uint64_t* status, const State& state,
                              const std::vector<OperatorId>& applicable, std::vector<OperatorId>& out) const {
    const std::uint64_t* future = status + words_;
    out.clear();
    auto reaches_future = [&](FactId f) {
        if (state.has(f)) return false;
        const auto& ls = graph_.by_fact[f.index()];
        return std::any_of(ls.begin(), ls.end(), [&](LandmarkId l) { return test(future, l.index()); });
    };
    for (OperatorId op : applicable) {
        const GroundAction& action = task_.actions[op.index()];
        bool helps = std::any_of(action.add.begin(), action.add.end(), reaches_future);
        for (std::size_t c = 0; c < action.conditional.size() && !helps; ++c)
            helps = std::any_of(action.conditional[c].add.begin(), action.conditional[c].add.end(),
                                reaches_future);
        if (helps) out.push_back(op);
    }
}

}  // namespace optio::planner
