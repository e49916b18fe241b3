// FF heuristic on a numeric relaxed planning graph in the spirit of Metric-FF:
// fact layers as in FF (delete relaxation); each numeric variable carries an
// interval [lo, hi] per layer, widened by every active unit's numeric effects
// once per layer (so repeated increases show up as repeated layers); a numeric
// condition holds in a layer if it can hold somewhere in the box. Relaxed plan
// extraction goes backwards: fact goals pick their cheapest first achiever,
// numeric goals pick contributing units layer by layer until the deficit in
// the current state is covered.
#include <algorithm>
#include <climits>
#include <cmath>
#include <unordered_set>

#include "planner/heuristic.h"
#include "planner/heuristics/relaxed_units.h"

namespace optio::planner::heuristics {
namespace {

constexpr int UNREACHED = INT_MAX;
constexpr int MAX_NUMERIC_ONLY_LAYERS = 64;
constexpr double GAVE_UP = 1e7;  // numeric growth without new facts: large but not a proven dead end

struct Interval {
    double lo;
    double hi;
};

Interval interval(const LinearExpression& e, const std::vector<double>& lo, const std::vector<double>& hi) {
    Interval out{e.constant, e.constant};
    for (const auto& [v, k] : e.terms) {
        if (k >= 0) {
            out.lo += k * lo[v.index()];
            out.hi += k * hi[v.index()];
        } else {
            out.lo += k * hi[v.index()];
            out.hi += k * lo[v.index()];
        }
    }
    return out;
}

bool may_hold(const NumericCondition& c, const std::vector<double>& lo, const std::vector<double>& hi) {
    const Interval i = interval(c.expression, lo, hi);
    switch (c.comparator) {
        case pddl::Comparator::greater_equal: return i.hi >= -NUMERIC_EPSILON;
        case pddl::Comparator::greater: return i.hi > NUMERIC_EPSILON;
        case pddl::Comparator::less_equal: return i.lo <= NUMERIC_EPSILON;
        case pddl::Comparator::less: return i.lo < -NUMERIC_EPSILON;
        case pddl::Comparator::equal: return i.lo <= NUMERIC_EPSILON && i.hi >= -NUMERIC_EPSILON;
    }
    return false;
}

class FfHeuristic final : public Heuristic {
public:
    FfHeuristic(const GroundTask& task, const Condition& goal, bool use_costs)
        : task_(task), goal_(goal), relaxed_(build_relaxed_task(task, use_costs)) {
        fact_layer_.resize(task.fact_count());
        unit_layer_.resize(relaxed_.units.size());
        counter_.resize(relaxed_.units.size());
        in_pending_.resize(relaxed_.units.size());
        marked_.resize(task.fact_count());
        is_goal_fact_.assign(task.fact_count(), 0);
        for (FactId f : goal_.positive) is_goal_fact_[f.index()] = 1;
    }

    double evaluate(const State& state, std::vector<OperatorId>* preferred) override {
        if (preferred) preferred->clear();
        const int goal_layer = build_graph(state);
        if (goal_layer < 0) return goal_layer == -1 ? DEAD_END : GAVE_UP;
        return extract(state, goal_layer, preferred);
    }

private:
    void try_activate(std::uint32_t u, int layer) {
        for (const NumericCondition* c : relaxed_.units[u].numeric_precondition)
            if (!may_hold(*c, lo_[layer], hi_[layer])) {
                if (!in_pending_[u]) {
                    in_pending_[u] = 1;
                    pending_.push_back(u);
                }
                return;
            }
        unit_layer_[u] = layer;
        activated_.push_back(u);
        if (!relaxed_.units[u].numeric_effects.empty()) numeric_active_.push_back(u);
    }

    bool goal_holds(int layer) const {
        if (goal_remaining_ > 0) return false;
        for (const NumericCondition& c : goal_.numeric)
            if (!may_hold(c, lo_[layer], hi_[layer])) return false;
        return true;
    }

    // Returns the goal layer, -1 for a proven dead end, -2 if numeric growth went on too long.
    int build_graph(const State& state) {
        std::fill(fact_layer_.begin(), fact_layer_.end(), UNREACHED);
        std::fill(unit_layer_.begin(), unit_layer_.end(), UNREACHED);
        std::fill(in_pending_.begin(), in_pending_.end(), 0);
        for (std::size_t u = 0; u < relaxed_.units.size(); ++u)
            counter_[u] = static_cast<std::uint32_t>(relaxed_.units[u].precondition.size());
        lo_.assign(1, state.values);
        hi_.assign(1, state.values);
        activated_.clear();
        numeric_active_.clear();
        pending_.clear();
        frontier_.clear();
        goal_remaining_ = goal_.positive.size();
        for (std::size_t w = 0; w < state.words.size(); ++w) {
            std::uint64_t bits = state.words[w];
            while (bits != 0) {
                const std::size_t f = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
                bits &= bits - 1;
                fact_layer_[f] = 0;
                frontier_.push_back(static_cast<std::uint32_t>(f));
                if (is_goal_fact_[f]) --goal_remaining_;
            }
        }
        int numeric_only = 0;
        bool box_changed = false;
        for (int layer = 0;; ++layer) {
            const std::size_t first_new = activated_.size();
            if (layer == 0)
                for (std::uint32_t u : relaxed_.no_precondition) try_activate(u, 0);
            for (std::uint32_t f : frontier_)
                for (std::uint32_t u : relaxed_.precondition_of[f])
                    if (--counter_[u] == 0) try_activate(u, layer);
            if (box_changed && !pending_.empty()) {
                retry_.clear();
                retry_.swap(pending_);  // try_activate re-queues the ones still failing
                for (std::uint32_t u : retry_) {
                    in_pending_[u] = 0;
                    try_activate(u, layer);
                }
            }
            if (goal_holds(layer)) return layer;
            frontier_.clear();
            for (std::size_t i = first_new; i < activated_.size(); ++i)
                for (FactId f : relaxed_.units[activated_[i]].add)
                    if (fact_layer_[f.index()] == UNREACHED) {
                        fact_layer_[f.index()] = layer + 1;
                        frontier_.push_back(f.value());
                        if (is_goal_fact_[f.index()]) --goal_remaining_;
                    }
            box_changed = next_box(layer);
            if (frontier_.empty()) {
                if (!box_changed || (pending_.empty() && goal_.numeric.empty())) return -1;
                if (++numeric_only > MAX_NUMERIC_ONLY_LAYERS) return -2;
            } else {
                numeric_only = 0;
            }
        }
    }

    bool next_box(int layer) {
        if (numeric_active_.empty() || task_.numeric_count() == 0) {
            lo_.push_back(lo_[layer]);
            hi_.push_back(hi_[layer]);
            return false;
        }
        std::vector<double> lo = lo_[layer];
        std::vector<double> hi = hi_[layer];
        for (std::uint32_t u : numeric_active_)
            for (const NumericEffect* e : relaxed_.units[u].numeric_effects) {
                const std::size_t v = e->variable.index();
                const Interval i = interval(e->value, lo_[layer], hi_[layer]);
                switch (e->kind) {
                    case NumericEffectKind::increase:
                        if (i.hi > 0) hi[v] += i.hi;
                        if (i.lo < 0) lo[v] += i.lo;
                        break;
                    case NumericEffectKind::decrease:
                        if (i.lo < 0) hi[v] -= i.lo;
                        if (i.hi > 0) lo[v] -= i.hi;
                        break;
                    case NumericEffectKind::assign:
                        hi[v] = std::max(hi[v], i.hi);
                        lo[v] = std::min(lo[v], i.lo);
                        break;
                    case NumericEffectKind::scale_up:
                    case NumericEffectKind::scale_down: {
                        const double k = e->kind == NumericEffectKind::scale_up ? i.hi : 1.0 / i.hi;
                        const double a = lo_[layer][v] * k;
                        const double b = hi_[layer][v] * k;
                        hi[v] = std::max({hi[v], a, b});
                        lo[v] = std::min({lo[v], a, b});
                        break;
                    }
                }
            }
        bool changed = false;
        for (std::size_t v = 0; v < lo.size(); ++v)
            if (lo[v] < lo_[layer][v] - NUMERIC_EPSILON || hi[v] > hi_[layer][v] + NUMERIC_EPSILON)
                changed = true;
        lo_.push_back(std::move(lo));
        hi_.push_back(std::move(hi));
        return changed;
    }

    int first_layer(const NumericCondition& c, int upto) const {
        for (int l = 0; l <= upto; ++l)
            if (may_hold(c, lo_[l], hi_[l])) return l;
        return upto;
    }

    void select(std::uint32_t u, int layer, std::vector<OperatorId>* preferred) {
        const RelaxedUnit& unit = relaxed_.units[u];
        // Axioms are keyed by unit (high bit set): they belong to no operator.
        const std::uint64_t owner = unit.axiom ? (std::uint64_t{1} << 31) | u : unit.action.value();
        const std::uint64_t key = (owner << 32) | static_cast<std::uint32_t>(layer);
        if (!selected_.insert(key).second) return;
        value_ += unit.cost;
        if (layer == 0 && preferred && !unit.axiom) preferred->push_back(unit.action);
        for (FactId f : unit.add) mark(f);
        for (FactId p : unit.precondition) {
            const int l = fact_layer_[p.index()];
            if (l > 0 && !marked_[p.index()]) goal_at_[static_cast<std::size_t>(l)].push_back(p);
        }
        for (const NumericCondition* c : unit.numeric_precondition) {
            const int l = first_layer(*c, layer);
            if (l > 0) numeric_at_[static_cast<std::size_t>(l)].push_back(c);
        }
    }

    void mark(FactId f) {
        if (!marked_[f.index()]) {
            marked_[f.index()] = 1;
            touched_.push_back(f.value());
        }
    }

    // Contribution of unit u's effects, in `direction`, to expression e at layer k.
    double contribution(std::uint32_t u, const LinearExpression& e, double direction, int k,
                        const State& state) const {
        double total = 0.0;
        for (const NumericEffect* eff : relaxed_.units[u].numeric_effects) {
            double a = 0.0;
            for (const auto& [v, coefficient] : e.terms)
                if (v == eff->variable) a = coefficient;
            if (a == 0.0) continue;
            const double want_up = direction * a > 0 ? 1.0 : -1.0;
            const Interval i = interval(eff->value, lo_[k], hi_[k]);
            double delta = 0.0;
            const double current = state.values[eff->variable.index()];
            switch (eff->kind) {
                case NumericEffectKind::increase: delta = want_up > 0 ? i.hi : i.lo; break;
                case NumericEffectKind::decrease: delta = want_up > 0 ? -i.lo : -i.hi; break;
                case NumericEffectKind::assign: delta = (want_up > 0 ? i.hi : i.lo) - current; break;
                default:
                    delta = (want_up > 0 ? hi_[k + 1][eff->variable.index()]
                                         : lo_[k + 1][eff->variable.index()]) -
                            current;
                    break;
            }
            total += direction * a * delta;
        }
        return total;
    }

    void achieve_numeric(const NumericCondition& c, int layer, const State& state,
                         std::vector<OperatorId>* preferred) {
        const double v0 = evaluate_expression(c.expression, state);
        double direction = 1.0;
        double need = 0.0;
        switch (c.comparator) {
            case pddl::Comparator::greater_equal: need = -v0; break;
            case pddl::Comparator::greater: need = -v0 + 1e-6; break;
            case pddl::Comparator::less_equal: need = v0, direction = -1.0; break;
            case pddl::Comparator::less: need = v0 + 1e-6, direction = -1.0; break;
            case pddl::Comparator::equal:
                if (v0 < 0)
                    need = -v0;
                else
                    need = v0, direction = -1.0;
                break;
        }
        for (int k = layer - 1; k >= 0 && need > NUMERIC_EPSILON; --k) {
            candidates_.clear();
            for (const auto& [v, coefficient] : c.expression.terms)
                for (std::uint32_t u : relaxed_.numeric_writers[v.index()])
                    if (unit_layer_[u] <= k) candidates_.push_back(u);
            std::sort(candidates_.begin(), candidates_.end());
            candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
            scored_.clear();
            for (std::uint32_t u : candidates_) {
                const double gain = contribution(u, c.expression, direction, k, state);
                if (gain > NUMERIC_EPSILON) scored_.emplace_back(-gain, u);
            }
            std::sort(scored_.begin(), scored_.end());
            for (const auto& [negative_gain, u] : scored_) {
                if (need <= NUMERIC_EPSILON) break;
                select(u, k, preferred);
                need += negative_gain;
            }
        }
    }

    static double evaluate_expression(const LinearExpression& e, const State& state) {
        return planner::evaluate(e, state.values);
    }

    double extract(const State& state, int goal_layer, std::vector<OperatorId>* preferred) {
        value_ = 0.0;
        selected_.clear();
        for (std::uint32_t f : touched_) marked_[f] = 0;
        touched_.clear();
        goal_at_.assign(static_cast<std::size_t>(goal_layer) + 1, {});
        numeric_at_.assign(static_cast<std::size_t>(goal_layer) + 1, {});
        for (FactId f : goal_.positive) {
            const int l = fact_layer_[f.index()];
            if (l > 0) goal_at_[static_cast<std::size_t>(l)].push_back(f);
        }
        for (const NumericCondition& c : goal_.numeric) {
            const int l = first_layer(c, goal_layer);
            if (l > 0) numeric_at_[static_cast<std::size_t>(l)].push_back(&c);
        }
        for (int l = goal_layer; l >= 1; --l) {
            const auto ul = static_cast<std::size_t>(l);
            for (std::size_t i = 0; i < goal_at_[ul].size(); ++i) {
                const FactId f = goal_at_[ul][i];
                if (marked_[f.index()]) continue;
                std::uint32_t best = UINT32_MAX;
                int best_difficulty = INT_MAX;
                for (std::uint32_t u : relaxed_.achievers[f.index()]) {
                    if (unit_layer_[u] != l - 1) continue;
                    int difficulty = 0;
                    for (FactId p : relaxed_.units[u].precondition) difficulty += fact_layer_[p.index()];
                    if (difficulty < best_difficulty) {
                        best_difficulty = difficulty;
                        best = u;
                    }
                }
                if (best != UINT32_MAX) select(best, l - 1, preferred);
            }
            for (std::size_t i = 0; i < numeric_at_[ul].size(); ++i)
                achieve_numeric(*numeric_at_[ul][i], l, state, preferred);
        }
        if (preferred && goal_layer >= 1) {
            // FF's helpful actions: every layer-0 achiever of a layer-1 goal.
            for (FactId f : goal_at_[1])
                for (std::uint32_t u : relaxed_.achievers[f.index()])
                    if (unit_layer_[u] == 0 && !relaxed_.units[u].axiom)
                        preferred->push_back(relaxed_.units[u].action);
            std::sort(preferred->begin(), preferred->end());
            preferred->erase(std::unique(preferred->begin(), preferred->end()), preferred->end());
        }
        // Zero-cost relaxed plans for non-goal states would hide progress: count at least one step.
        if (value_ <= 0.0 && goal_layer > 0) value_ = 1e-3;
        return value_;
    }

    const GroundTask& task_;
    Condition goal_;
    RelaxedTask relaxed_;
    std::vector<int> fact_layer_;
    std::vector<int> unit_layer_;
    std::vector<std::uint32_t> counter_;
    std::vector<char> in_pending_;
    std::vector<char> marked_;
    std::vector<char> is_goal_fact_;
    std::vector<std::uint32_t> touched_;
    std::vector<std::vector<double>> lo_;
    std::vector<std::vector<double>> hi_;
    std::vector<std::uint32_t> activated_;
    std::vector<std::uint32_t> numeric_active_;
    std::vector<std::uint32_t> pending_;
    std::vector<std::uint32_t> retry_;
    std::vector<std::uint32_t> frontier_;
    std::size_t goal_remaining_ = 0;
    std::vector<std::vector<FactId>> goal_at_;
    std::vector<std::vector<const NumericCondition*>> numeric_at_;
    std::unordered_set<std::uint64_t> selected_;
    std::vector<std::uint32_t> candidates_;
    std::vector<std::pair<double, std::uint32_t>> scored_;
    double value_ = 0.0;
};

}  // namespace

std::unique_ptr<Heuristic> make_ff_heuristic(const GroundTask& task, const Condition& goal, bool use_costs);
std::unique_ptr<Heuristic> make_ff_heuristic(const GroundTask& task, const Condition& goal, bool use_costs) {
    return std::make_unique<FfHeuristic>(task, goal, use_costs);
}

}  // namespace optio::planner::heuristics
