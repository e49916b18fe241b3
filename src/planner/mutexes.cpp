// h^2 mutexes as a semi-naive forward fixpoint over fact-pair bit rows (see mutexes.h).
#include "planner/mutexes.h"

#include <algorithm>

namespace optio::planner {
namespace {

std::vector<FactId> sorted_union(std::vector<FactId> a, const std::vector<FactId>& b) {
    a.insert(a.end(), b.begin(), b.end());
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    return a;
}

}  // namespace

std::vector<MutexUnit> mutex_units(const GroundTask& task) {
    std::vector<MutexUnit> units;
    units.reserve(task.actions.size());
    for (const GroundAction& a : task.actions) {
        auto deletes = [&](const std::vector<FactId>& add) {
            std::vector<FactId> del;
            for (FactId f : a.del)
                if (std::find(add.begin(), add.end(), f) == add.end()) del.push_back(f);
            return del;
        };
        MutexUnit base{sorted_union({}, a.precondition.positive), sorted_union({}, a.add), {}};
        base.del = deletes(base.add);
        units.push_back(base);
        // Conditional deletes are left out: that only widens what is reachable.
        for (const ConditionalEffect& ce : a.conditional) {
            if (ce.add.empty()) continue;
            MutexUnit u{sorted_union(base.pre, ce.condition.positive), sorted_union(base.add, ce.add), {}};
            u.del = deletes(u.add);
            units.push_back(std::move(u));
        }
    }
    return units;
}

std::size_t MutexTable::pair_count() const {
    if (!computed()) return 0;
    auto reachable = [&](std::size_t a, std::size_t b) {
        return ((reachable_[a * words_ + (b >> 6)] >> (b & 63)) & 1u) != 0;
    };
    std::size_t n = 0;
    for (std::size_t a = 0; a < facts_; ++a) {
        if (!reachable(a, a)) continue;
        for (std::size_t b = a + 1; b < facts_; ++b)
            if (reachable(b, b) && !reachable(a, b)) ++n;
    }
    return n;
}

MutexTable find_mutexes(const GroundTask& task, const State& state, const MutexOptions& options) {
    const std::size_t n = task.fact_count();
    if (n == 0 || n > options.max_facts) return MutexTable{};
    return find_mutexes(task, mutex_units(task), state, options);
}

MutexTable find_mutexes(const GroundTask& task, const std::vector<MutexUnit>& units, const State& state,
                        const MutexOptions& options) {
    MutexTable table;
    const std::size_t n = task.fact_count();
    // h^2 knows no axioms: it would find derived facts unreachable and call them mutex with all.
    if (n == 0 || n > options.max_facts || !task.axioms.empty()) return table;
    const std::size_t words = (n + 63) / 64;
    std::vector<std::uint64_t> rows(n * words, 0);
    auto row = [&](std::size_t f) { return &rows[f * words]; };
    auto test = [&](std::size_t a, std::size_t b) { return ((row(a)[b >> 6] >> (b & 63)) & 1u) != 0; };

    // Every change and every visit of a unit takes a tick: a unit is visited
    // again only if a row of its precondition changed after its last visit.
    std::uint64_t tick = 0;
    std::vector<std::uint64_t> changed_at(n, 0);
    std::uint64_t singles_changed_at = 0;  // the diagonal, for units without precondition
    auto set_pair = [&](std::size_t a, std::size_t b) {
        if (test(a, b)) return false;
        row(a)[b >> 6] |= std::uint64_t{1} << (b & 63);
        row(b)[a >> 6] |= std::uint64_t{1} << (a & 63);
        changed_at[a] = changed_at[b] = ++tick;
        if (a == b) singles_changed_at = tick;
        return true;
    };

    std::vector<std::size_t> initial;
    for (std::size_t f = 0; f < n; ++f)
        if (state.has(FactId(f))) initial.push_back(f);
    for (std::size_t a : initial)
        for (std::size_t b : initial) set_pair(a, b);

    std::vector<std::uint64_t> visited_at(units.size(), 0);  // 0: never visited (ticks start at 1)
    std::vector<std::uint64_t> carried(words);
    std::uint64_t work = 0;
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t u = 0; u < units.size(); ++u) {
            const MutexUnit& unit = units[u];
            if (visited_at[u] != 0) {
                bool stale = unit.pre.empty() && singles_changed_at > visited_at[u];
                for (FactId p : unit.pre)
                    if (changed_at[p.index()] > visited_at[u]) {
                        stale = true;
                        break;
                    }
                if (!stale) continue;
            }
            visited_at[u] = ++tick;
            bool applicable = true;
            for (std::size_t i = 0; i < unit.pre.size() && applicable; ++i)
                for (std::size_t j = i; j < unit.pre.size(); ++j)
                    if (!test(unit.pre[i].index(), unit.pre[j].index())) {
                        applicable = false;
                        break;
                    }
            if (!applicable) continue;
            // Facts that can hold beside the whole precondition, and are not deleted.
            if (unit.pre.empty()) {
                std::fill(carried.begin(), carried.end(), 0);
                for (std::size_t f = 0; f < n; ++f)
                    if (test(f, f)) carried[f >> 6] |= std::uint64_t{1} << (f & 63);
            } else {
                std::copy(row(unit.pre.front().index()), row(unit.pre.front().index()) + words,
                          carried.begin());
                for (std::size_t i = 1; i < unit.pre.size(); ++i) {
                    const std::uint64_t* r = row(unit.pre[i].index());
                    for (std::size_t w = 0; w < words; ++w) carried[w] &= r[w];
                }
            }
            for (FactId d : unit.del) carried[d.index() >> 6] &= ~(std::uint64_t{1} << (d.index() & 63));
            work += (unit.pre.size() + unit.add.size()) * words;
            for (FactId p : unit.add) {
                for (FactId q : unit.add) changed |= set_pair(p.index(), q.index());
                std::uint64_t* r = row(p.index());
                for (std::size_t w = 0; w < words; ++w) {
                    std::uint64_t fresh = carried[w] & ~r[w];
                    while (fresh != 0) {
                        const std::size_t q = w * 64 + static_cast<std::size_t>(__builtin_ctzll(fresh));
                        fresh &= fresh - 1;
                        changed |= set_pair(p.index(), q);
                    }
                }
            }
            if (work > options.work_budget) return table;
        }
    }
    table.facts_ = n;
    table.words_ = words;
    table.reachable_ = std::move(rows);
    return table;
}

std::size_t plan_length_bound(const GroundTask& task, const std::vector<MutexUnit>& units, const State& state,
                              const std::vector<FactId>& goal, std::size_t limit, std::uint64_t work_budget) {
    const std::size_t n = task.fact_count();
    const std::size_t words = (n + 63) / 64;
    if (n == 0) return 0;
    std::uint64_t per_layer = n * words;  // the copy of the layer
    for (const MutexUnit& unit : units)
        per_layer += (unit.pre.size() * unit.pre.size() + unit.add.size()) * words;
    if (limit > 0 && per_layer > work_budget / limit) return 0;

    std::vector<std::uint64_t> layer(n * words, 0);
    auto test = [&](const std::vector<std::uint64_t>& rows, std::size_t a, std::size_t b) {
        return ((rows[a * words + (b >> 6)] >> (b & 63)) & 1u) != 0;
    };
    auto set = [&](std::vector<std::uint64_t>& rows, std::size_t a, std::size_t b) {
        rows[a * words + (b >> 6)] |= std::uint64_t{1} << (b & 63);
        rows[b * words + (a >> 6)] |= std::uint64_t{1} << (a & 63);
    };
    std::vector<std::size_t> initial;
    for (std::size_t f = 0; f < n; ++f)
        if (state.has(FactId(f))) initial.push_back(f);
    for (std::size_t a : initial)
        for (std::size_t b : initial) set(layer, a, b);
    auto goal_reachable = [&] {
        for (std::size_t i = 0; i < goal.size(); ++i)
            for (std::size_t j = i; j < goal.size(); ++j)
                if (!test(layer, goal[i].index(), goal[j].index())) return false;
        return true;
    };

    std::vector<std::uint64_t> next;
    std::vector<std::uint64_t> carried(words);
    for (std::size_t k = 0; k < limit; ++k) {
        if (goal_reachable()) return k;
        next = layer;  // every pair of layer k persists into layer k + 1 (no-ops)
        bool changed = false;
        for (const MutexUnit& unit : units) {
            bool applicable = true;
            for (std::size_t i = 0; i < unit.pre.size() && applicable; ++i)
                for (std::size_t j = i; j < unit.pre.size() && applicable; ++j)
                    applicable = test(layer, unit.pre[i].index(), unit.pre[j].index());
            if (!applicable) continue;
            // Facts of layer k beside the whole precondition, and not deleted, hold beside the adds.
            std::fill(carried.begin(), carried.end(), 0);
            if (unit.pre.empty()) {
                for (std::size_t f = 0; f < n; ++f)
                    if (test(layer, f, f)) carried[f >> 6] |= std::uint64_t{1} << (f & 63);
            } else {
                std::copy(&layer[unit.pre.front().index() * words],
                          &layer[unit.pre.front().index() * words] + words, carried.begin());
                for (std::size_t i = 1; i < unit.pre.size(); ++i)
                    for (std::size_t w = 0; w < words; ++w)
                        carried[w] &= layer[unit.pre[i].index() * words + w];
            }
            for (FactId d : unit.del) carried[d.index() >> 6] &= ~(std::uint64_t{1} << (d.index() & 63));
            for (FactId p : unit.add) {
                for (FactId q : unit.add)
                    if (!test(next, p.index(), q.index())) {
                        set(next, p.index(), q.index());
                        changed = true;
                    }
                for (std::size_t w = 0; w < words; ++w) {
                    std::uint64_t fresh = carried[w] & ~next[p.index() * words + w];
                    while (fresh != 0) {
                        const std::size_t q = w * 64 + static_cast<std::size_t>(__builtin_ctzll(fresh));
                        fresh &= fresh - 1;
                        set(next, p.index(), q);
                        changed = true;
                    }
                }
            }
        }
        if (!changed) return limit;  // a fixpoint without the goal pairs: no plan at all
        layer.swap(next);
    }
    return limit;
}

}  // namespace optio::planner
