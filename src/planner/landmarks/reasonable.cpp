// Reasonable orderings between fact landmarks, approximated as in LAMA (see landmarks.h).
#include "planner/landmarks/reasonable.h"

#include <algorithm>
#include <optional>
#include <set>

namespace optio::planner {
namespace {

// What every achiever of a fact does besides adding it (unconditional effects only).
struct SharedEffects {
    std::vector<FactId> add;
    std::vector<FactId> del;
};

std::vector<FactId> sorted(std::vector<FactId> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

std::vector<FactId> intersect(const std::vector<FactId>& a, const std::vector<FactId>& b) {
    std::vector<FactId> out;
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}

class Orderer {
public:
    Orderer(const GroundTask& task, const MutexTable& mutexes, LandmarkGraph& graph)
        : task_(task), mutexes_(mutexes), graph_(graph), shared_(graph.size()) {}

    void run() {
        for (std::size_t b = 0; b < graph_.size(); ++b) {
            const Landmark& lb = graph_.landmarks[b];
            if (lb.disjunctive()) continue;
            if (lb.goal) {
                for (std::size_t a = 0; a < graph_.size(); ++a) consider(a, b);
            } else {
                for (std::size_t a : candidates(b)) consider(a, b);
            }
        }
    }

private:
    // The other parents of b's greedy-necessary children, and their ancestors
    // (parents here: greedy-necessary or natural).
    std::set<std::size_t> candidates(std::size_t b) const {
        std::set<std::size_t> out;
        std::vector<std::size_t> stack;
        auto each_parent = [&](std::size_t x, auto&& visit) {
            for (LandmarkId p : graph_.landmarks[x].parents) visit(p.index());
            for (LandmarkId p : graph_.landmarks[x].natural_parents) visit(p.index());
        };
        for (LandmarkId c : graph_.landmarks[b].children)
            each_parent(c.index(), [&](std::size_t p) {
                if (p != b && !graph_.landmarks[p].disjunctive() && out.insert(p).second) stack.push_back(p);
            });
        while (!stack.empty()) {
            const std::size_t x = stack.back();
            stack.pop_back();
            each_parent(x, [&](std::size_t p) {
                if (out.insert(p).second) stack.push_back(p);
            });
        }
        return out;
    }

    void consider(std::size_t a, std::size_t b) {
        if (a == b) return;
        const Landmark& la = graph_.landmarks[a];
        Landmark& lb = graph_.landmarks[b];
        if (la.disjunctive() || lb.disjunctive()) return;
        const LandmarkId aid(a);
        if (std::find(lb.parents.begin(), lb.parents.end(), aid) != lb.parents.end())
            return;  // stronger already
        if (std::find(lb.reasonable_parents.begin(), lb.reasonable_parents.end(), aid) !=
            lb.reasonable_parents.end())
            return;
        if (interferes(a, la.facts.front(), lb.facts.front())) lb.reasonable_parents.push_back(aid);
    }

    // Achieving b before a would mean deleting b again to achieve a.
    bool interferes(std::size_t landmark_a, FactId a, FactId b) {
        if (a == b) return false;
        if (mutexes_.mutex(a, b)) return true;
        const SharedEffects& shared = shared_effects(landmark_a, a);
        if (std::binary_search(shared.del.begin(), shared.del.end(), b)) return true;
        return std::any_of(shared.add.begin(), shared.add.end(),
                           [&](FactId e) { return e != a && e != b && mutexes_.mutex(e, b); });
    }

    const SharedEffects& shared_effects(std::size_t landmark, FactId fact) {
        std::optional<SharedEffects>& slot = shared_[landmark];
        if (slot) return *slot;
        slot.emplace();
        bool first = true;
        for (OperatorId op : graph_.landmarks[landmark].achievers) {
            const GroundAction& action = task_.actions[op.index()];
            std::vector<FactId> add = sorted(action.add);
            std::vector<FactId> del;
            for (FactId d : sorted(action.del))
                if (!std::binary_search(add.begin(), add.end(), d)) del.push_back(d);
            if (first) {
                slot->add = std::move(add);
                slot->del = std::move(del);
                first = false;
            } else {
                slot->add = intersect(slot->add, add);
                slot->del = intersect(slot->del, del);
            }
            if (slot->add.empty() && slot->del.empty()) break;
        }
        slot->add.erase(std::remove(slot->add.begin(), slot->add.end(), fact), slot->add.end());
        return *slot;
    }

    const GroundTask& task_;
    const MutexTable& mutexes_;
    LandmarkGraph& graph_;
    std::vector<std::optional<SharedEffects>> shared_;
};

}  // namespace

void add_reasonable_orderings(const GroundTask& task, const MutexTable& mutexes, LandmarkGraph& graph) {
    Orderer(task, mutexes, graph).run();
}

}  // namespace optio::planner
