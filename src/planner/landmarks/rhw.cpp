// RHW-style landmark back-chaining over the delete relaxation (see landmarks.h).
#include <algorithm>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include "planner/heuristics/relaxed_units.h"
#include "planner/landmarks.h"
#include "planner/landmarks/reasonable.h"

namespace optio::planner {
namespace {

using heuristics::RelaxedTask;

class Generator {
public:
    Generator(const GroundTask& task, const RelaxedTask& relaxed, const State& initial, const Condition& goal,
              const LandmarkOptions& options)
        : task_(task),
          initial_(initial),
          goal_(goal),
          options_(options),
          relaxed_(relaxed),
          reached_(task.fact_count(), 0),
          counter_(relaxed_.units.size(), 0),
          blocked_(relaxed_.units.size(), 0) {}

    LandmarkGraph run() {
        for (FactId f : goal_.positive) {
            const std::uint32_t id = get_or_add({f});
            landmarks_[id].goal = true;
        }
        while (!queue_.empty()) {
            if (work_ > options_.work_budget) {
                graph_.complete = false;
                break;
            }
            const std::uint32_t id = queue_.front();
            queue_.pop_front();
            back_chain(id);
        }
        return finish();
    }

private:
    struct Draft {
        std::vector<FactId> facts;
        bool goal = false;
        std::set<std::uint32_t> parents;     // greedy-necessary, ordered for determinism
        std::vector<std::uint64_t> reached;  // facts relaxed-reachable without this landmark (bits)
    };

    [[nodiscard]] bool initially_true(const std::vector<FactId>& facts) const {
        return std::any_of(facts.begin(), facts.end(), [&](FactId f) { return initial_.has(f); });
    }

    std::uint32_t get_or_add(std::vector<FactId> facts, bool* added = nullptr) {
        std::sort(facts.begin(), facts.end());
        auto [it, inserted] = ids_.try_emplace(facts, static_cast<std::uint32_t>(landmarks_.size()));
        if (inserted) {
            landmarks_.push_back(Draft{facts, false, {}, {}});
            if (facts.size() == 1) simple_.insert(facts.front());
            queue_.push_back(it->second);
        }
        if (added) *added = inserted;
        return it->second;
    }

    // Relaxed reachability from the initial state with every unit adding a fact of `excluded` left out.
    void explore(const std::vector<FactId>& excluded) {
        ++stamp_;
        for (FactId f : excluded)
            for (std::uint32_t u : relaxed_.achievers[f.index()]) blocked_[u] = stamp_;
        std::fill(reached_.begin(), reached_.end(), 0);
        frontier_.clear();
        for (std::size_t u = 0; u < relaxed_.units.size(); ++u)
            counter_[u] = static_cast<std::uint32_t>(relaxed_.units[u].precondition.size());
        auto fire = [&](std::uint32_t u) {
            if (blocked_[u] == stamp_) return;
            for (FactId a : relaxed_.units[u].add)
                if (!reached_[a.index()]) {
                    reached_[a.index()] = 1;
                    frontier_.push_back(a);
                }
        };
        for (std::size_t w = 0; w < initial_.words.size(); ++w)
            for (std::uint64_t bits = initial_.words[w]; bits != 0; bits &= bits - 1) {
                const auto f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
                if (f < reached_.size() && !reached_[f]) {
                    reached_[f] = 1;
                    frontier_.push_back(FactId(f));
                }
            }
        for (std::uint32_t u : relaxed_.no_precondition) fire(u);
        for (std::size_t i = 0; i < frontier_.size(); ++i) {
            const auto& users = relaxed_.precondition_of[frontier_[i].index()];
            work_ += users.size();
            for (std::uint32_t u : users)
                if (--counter_[u] == 0) fire(u);
        }
        work_ += relaxed_.units.size();
    }

    void back_chain(std::uint32_t id) {
        const std::vector<FactId> facts = landmarks_[id].facts;
        if (initially_true(facts)) return;
        explore(facts);
        remember_reached(id);
        std::vector<std::uint32_t> first;
        for (FactId f : facts)
            for (std::uint32_t u : relaxed_.achievers[f.index()]) {
                const auto& pre = relaxed_.units[u].precondition;
                if (std::all_of(pre.begin(), pre.end(), [&](FactId p) { return reached_[p.index()] != 0; }))
                    first.push_back(u);
            }
        std::sort(first.begin(), first.end());
        first.erase(std::unique(first.begin(), first.end()), first.end());
        if (first.empty()) {
            graph_.unsolvable = true;
            return;
        }
        // Shared preconditions (unit preconditions are sorted).
        std::vector<FactId> shared = relaxed_.units[first.front()].precondition;
        for (std::size_t i = 1; i < first.size() && !shared.empty(); ++i) {
            const auto& pre = relaxed_.units[first[i]].precondition;
            std::vector<FactId> both;
            std::set_intersection(shared.begin(), shared.end(), pre.begin(), pre.end(),
                                  std::back_inserter(both));
            shared.swap(both);
        }
        for (FactId p : shared) {
            if (std::find(facts.begin(), facts.end(), p) != facts.end()) continue;
            const std::uint32_t parent = get_or_add({p});
            if (parent != id) landmarks_[id].parents.insert(parent);
        }
        if (options_.disjunctive) add_disjunctions(id, facts, first, shared);
    }

    // Kept for natural orderings, within a memory bound (past it, there are just fewer orderings).
    void remember_reached(std::uint32_t id) {
        const std::size_t words = (task_.fact_count() + 63) / 64;
        if ((kept_words_ += words) > MAX_KEPT_WORDS) return;
        std::vector<std::uint64_t>& bits = landmarks_[id].reached;
        bits.assign(words, 0);
        for (std::size_t f = 0; f < reached_.size(); ++f)
            if (reached_[f]) bits[f >> 6] |= std::uint64_t{1} << (f & 63);
    }

    // Per predicate: if every first achiever needs a fact of it, one of those facts is a landmark.
    void add_disjunctions(std::uint32_t id, const std::vector<FactId>& facts,
                          const std::vector<std::uint32_t>& first, const std::vector<FactId>& shared) {
        if (first.size() < 2 || disjunctive_count_ > task_.fact_count()) return;
        std::map<std::uint32_t, std::set<FactId>> by_predicate;
        std::set<std::uint32_t> covered_by_shared;
        for (FactId p : shared) covered_by_shared.insert(task_.facts[p.index()].predicate.value());
        for (FactId p : relaxed_.units[first.front()].precondition) {
            const std::uint32_t pred = task_.facts[p.index()].predicate.value();
            if (!covered_by_shared.count(pred)) by_predicate[pred];
        }
        for (std::uint32_t u : first) {
            std::set<std::uint32_t> seen;
            for (FactId p : relaxed_.units[u].precondition) {
                const std::uint32_t pred = task_.facts[p.index()].predicate.value();
                auto it = by_predicate.find(pred);
                if (it == by_predicate.end()) continue;
                it->second.insert(p);
                seen.insert(pred);
            }
            for (auto it = by_predicate.begin(); it != by_predicate.end();)
                it = seen.count(it->first) ? std::next(it) : by_predicate.erase(it);
        }
        for (const auto& [pred, set] : by_predicate) {
            if (set.size() < 2 || set.size() > options_.max_disjunction) continue;
            std::vector<FactId> d(set.begin(), set.end());
            if (initially_true(d)) continue;
            if (std::any_of(d.begin(), d.end(), [&](FactId f) {
                    return simple_.count(f) || std::find(facts.begin(), facts.end(), f) != facts.end();
                }))
                continue;
            bool added = false;
            const std::uint32_t parent = get_or_add(d, &added);
            if (added) ++disjunctive_count_;
            if (parent != id) landmarks_[id].parents.insert(parent);
        }
    }

    LandmarkGraph finish() {
        // A disjunction that contains a fact landmark says nothing more: drop it.
        std::vector<std::uint32_t> remap(landmarks_.size(), UINT32_MAX);
        std::uint32_t next = 0;
        for (std::size_t i = 0; i < landmarks_.size(); ++i) {
            const auto& f = landmarks_[i].facts;
            const bool redundant = f.size() > 1 && std::any_of(f.begin(), f.end(), [&](FactId x) {
                                       return simple_.count(x) != 0;
                                   });
            if (!redundant) remap[i] = next++;
        }
        graph_.landmarks.resize(next);
        graph_.by_fact.assign(task_.fact_count(), {});
        for (std::size_t i = 0; i < landmarks_.size(); ++i) {
            if (remap[i] == UINT32_MAX) continue;
            Landmark& l = graph_.landmarks[remap[i]];
            l.facts = landmarks_[i].facts;
            l.goal = landmarks_[i].goal;
            l.initially_true = initially_true(l.facts);
            for (std::uint32_t p : landmarks_[i].parents)
                if (remap[p] != UINT32_MAX) l.parents.push_back(LandmarkId(remap[p]));
            std::set<OperatorId> achievers;
            for (FactId f : l.facts) {
                graph_.by_fact[f.index()].push_back(LandmarkId(remap[i]));
                for (std::uint32_t u : relaxed_.achievers[f.index()])
                    if (!relaxed_.units[u].axiom) achievers.insert(relaxed_.units[u].action);
            }
            l.achievers.assign(achievers.begin(), achievers.end());
        }
        for (std::size_t i = 0; i < graph_.landmarks.size(); ++i)
            for (LandmarkId p : graph_.landmarks[i].parents)
                graph_.landmarks[p.index()].children.push_back(LandmarkId(i));
        add_natural_orderings(remap);
        return std::move(graph_);
    }

    // L is naturally before the fact landmark F when F cannot be reached without L.
    void add_natural_orderings(const std::vector<std::uint32_t>& remap) {
        for (std::size_t i = 0; i < landmarks_.size(); ++i) {
            const std::vector<std::uint64_t>& reached = landmarks_[i].reached;
            if (remap[i] == UINT32_MAX || reached.empty()) continue;
            const LandmarkId from(remap[i]);
            for (std::size_t j = 0; j < landmarks_.size(); ++j) {
                if (j == i || remap[j] == UINT32_MAX || landmarks_[j].facts.size() != 1) continue;
                const std::size_t f = landmarks_[j].facts.front().index();
                if ((reached[f >> 6] >> (f & 63)) & 1u) continue;
                Landmark& to = graph_.landmarks[remap[j]];
                if (std::find(to.parents.begin(), to.parents.end(), from) == to.parents.end())
                    to.natural_parents.push_back(from);
            }
        }
    }

    const GroundTask& task_;
    const State& initial_;
    const Condition& goal_;
    const LandmarkOptions& options_;
    const RelaxedTask& relaxed_;
    std::vector<char> reached_;
    std::vector<std::uint32_t> counter_;
    std::vector<std::uint32_t> blocked_;
    std::uint32_t stamp_ = 0;
    std::vector<FactId> frontier_;
    std::uint64_t work_ = 0;
    std::size_t disjunctive_count_ = 0;
    static constexpr std::size_t MAX_KEPT_WORDS = 4'000'000;  // 32 MB of reachability bits
    std::size_t kept_words_ = 0;
    std::vector<Draft> landmarks_;
    std::map<std::vector<FactId>, std::uint32_t> ids_;
    std::set<FactId> simple_;
    std::deque<std::uint32_t> queue_;
    LandmarkGraph graph_;
};

}  // namespace

std::size_t LandmarkGraph::ordering_count() const {
    std::size_t n = 0;
    for (const Landmark& l : landmarks) n += l.parents.size();
    return n;
}

std::size_t LandmarkGraph::reasonable_ordering_count() const {
    std::size_t n = 0;
    for (const Landmark& l : landmarks) n += l.reasonable_parents.size();
    return n;
}

std::size_t LandmarkGraph::natural_ordering_count() const {
    std::size_t n = 0;
    for (const Landmark& l : landmarks) n += l.natural_parents.size();
    return n;
}

const Landmark* LandmarkGraph::find(FactId fact) const {
    return find(std::vector<FactId>{fact});
}

const Landmark* LandmarkGraph::find(const std::vector<FactId>& disjunction) const {
    std::vector<FactId> sorted = disjunction;
    std::sort(sorted.begin(), sorted.end());
    if (sorted.empty() || sorted.front().index() >= by_fact.size()) return nullptr;
    for (LandmarkId id : by_fact[sorted.front().index()])
        if (landmarks[id.index()].facts == sorted) return &landmarks[id.index()];
    return nullptr;
}

struct LandmarkPreparation {
    explicit LandmarkPreparation(const GroundTask& task)
        : task(task), relaxed(heuristics::build_relaxed_task(task, false)) {}
    // Built on first use: only tasks with orderings to find need them.
    const std::vector<MutexUnit>& units() const {
        if (!mutex_units) mutex_units = planner::mutex_units(task);
        return *mutex_units;
    }
    const GroundTask& task;
    RelaxedTask relaxed;
    mutable std::optional<std::vector<MutexUnit>> mutex_units;
};

std::shared_ptr<const LandmarkPreparation> prepare_landmarks(const GroundTask& task) {
    return std::make_shared<const LandmarkPreparation>(task);
}

const std::vector<MutexUnit>& prepared_mutex_units(const LandmarkPreparation& prepared) {
    return prepared.units();
}

LandmarkGraph find_landmarks(const GroundTask& task, const State& initial, const Condition& goal,
                             const LandmarkOptions& options) {
    return find_landmarks(task, LandmarkPreparation(task), initial, goal, options);
}

LandmarkGraph find_landmarks(const GroundTask& task, const LandmarkPreparation& prepared,
                             const State& initial, const Condition& goal, const LandmarkOptions& options) {
    LandmarkGraph graph = Generator(task, prepared.relaxed, initial, goal, options).run();
    if (options.reasonable_orderings && !graph.unsolvable && graph.size() > 1) {
        const MutexTable mutexes = task.fact_count() <= MutexOptions{}.max_facts
                                       ? find_mutexes(task, prepared.units(), initial)
                                       : MutexTable{};
        if (mutexes.computed()) add_reasonable_orderings(task, mutexes, graph);
    }
    return graph;
}

}  // namespace optio::planner
