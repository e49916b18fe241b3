// LAMA's landmark-count heuristic over accepted-landmark bitsets (see landmarks.h).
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
    : graph_(graph), words_(std::max<std::size_t>(1, (graph.size() + 63) / 64)) {
    for (std::size_t i = 0; i < graph.size(); ++i)
        if (graph.landmarks[i].goal || !graph.landmarks[i].children.empty())
            watch_again_.push_back(static_cast<std::uint32_t>(i));
    adds_.resize(task.actions.size());
    for (std::size_t a = 0; a < task.actions.size(); ++a) {
        const GroundAction& action = task.actions[a];
        std::vector<FactId>& out = adds_[a];
        for (FactId f : action.add)
            if (!graph.by_fact[f.index()].empty()) out.push_back(f);
        for (const ConditionalEffect& ce : action.conditional)
            for (FactId f : ce.add)
                if (!graph.by_fact[f.index()].empty()) out.push_back(f);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }
}

bool LandmarkCount::is_true(const Landmark& l, const State& state) const {
    return std::any_of(l.facts.begin(), l.facts.end(), [&](FactId f) { return state.has(f); });
}

void LandmarkCount::initial_accepted(const State& state, std::uint64_t* out) const {
    std::fill(out, out + words_, 0);
    for (std::size_t i = 0; i < graph_.size(); ++i)
        if (is_true(graph_.landmarks[i], state)) set(out, i);
}

void LandmarkCount::progress(const std::uint64_t* parent, OperatorId op, const State& state,
                             std::uint64_t* out) const {
    std::copy(parent, parent + words_, out);
    // Whatever is newly true was added by `op`; what was true before is accepted already.
    for (FactId f : adds_[op.index()])
        if (state.has(f))
            for (LandmarkId l : graph_.by_fact[f.index()]) set(out, l.index());
}

bool LandmarkCount::required(std::size_t id, const std::uint64_t* accepted, const State& state) const {
    if (!test(accepted, id)) return true;
    const Landmark& l = graph_.landmarks[id];
    if (is_true(l, state)) return false;
    if (l.goal) return true;
    return std::any_of(l.children.begin(), l.children.end(),
                       [&](LandmarkId c) { return !test(accepted, c.index()); });
}

double LandmarkCount::value(const std::uint64_t* accepted, const State& state) const {
    std::size_t count = graph_.size();
    for (std::size_t w = 0; w < words_; ++w)
        count -= static_cast<std::size_t>(__builtin_popcountll(accepted[w]));
    for (std::uint32_t id : watch_again_)
        if (test(accepted, id) && required(id, accepted, state)) ++count;
    return static_cast<double>(count);
}

void LandmarkCount::preferred(const std::uint64_t* accepted, const State& state,
                              const std::vector<OperatorId>& applicable, std::vector<OperatorId>& out) const {
    out.clear();
    for (OperatorId op : applicable) {
        bool helps = false;
        for (FactId f : adds_[op.index()]) {
            if (state.has(f)) continue;
            for (LandmarkId l : graph_.by_fact[f.index()])
                if (required(l.index(), accepted, state)) {
                    helps = true;
                    break;
                }
            if (helps) break;
        }
        if (helps) out.push_back(op);
    }
}

}  // namespace optio::planner
