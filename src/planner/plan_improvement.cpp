#include "planner/plan_improvement.h"

#include <cstring>
#include <optional>
#include <string>
#include <unordered_map>

namespace optio::planner {
namespace {

using Step = std::vector<OperatorId>;  // one action, or a first half and its second half

class Improver {
public:
    Improver(const GroundTask& task, const SuccessorGenerator& generator, const State& initial,
             const Condition& goal, const PlanImprovementOptions& options, PlanImprovementStatistics& stats)
        : task_(task),
          generator_(generator),
          initial_(initial),
          goal_(goal),
          options_(options),
          stats_(stats),
          unit_(1 + initial.words.size() + initial.values.size() + task.axioms.size()) {}

    std::vector<Step> run(std::vector<Step> steps) {
        for (bool changed = true; changed && within_budget();) {
            changed = shortcut(steps);
            changed = eliminate(steps) || changed;
        }
        return steps;
    }

private:
    [[nodiscard]] bool within_budget() const { return stats_.work < options_.work_budget; }

    State apply(const State& state, OperatorId op) {
        stats_.work += unit_;
        return successor(task_, task_.actions[op.index()], state);
    }

    [[nodiscard]] double cost(const Step& step) const {
        double c = 0.0;
        for (OperatorId op : step) {
            const GroundAction& a = task_.actions[op.index()];
            if (a.is_step())
                c += task_.has_costs ? a.cost : 1.0;
            else if (task_.has_costs)
                c += a.cost;
        }
        return c;
    }

    static std::string key(const State& state) {
        std::string k(state.words.size() * 8 + state.values.size() * 8, '\0');
        if (!state.words.empty()) std::memcpy(k.data(), state.words.data(), state.words.size() * 8);
        if (!state.values.empty())
            std::memcpy(k.data() + state.words.size() * 8, state.values.data(), state.values.size() * 8);
        return k;
    }

    // The states before each step and after the last; nullopt if a step does not apply.
    std::optional<std::vector<State>> replay(const std::vector<Step>& steps) {
        std::vector<State> states{initial_};
        states.reserve(steps.size() + 1);
        for (const Step& step : steps) {
            State s = states.back();
            for (OperatorId op : step) {
                if (!applicable(task_.actions[op.index()], s)) return std::nullopt;
                s = apply(s, op);
            }
            states.push_back(std::move(s));
        }
        return states;
    }

    // One step from `state`: every applicable action, and every first half with each second
    // half applicable after it. Calls visit(step, state after it).
    template <class Visit>
    void one_step(const State& state, Visit&& visit) {
        std::vector<OperatorId> ops;
        generator_.applicable_operators(state, ops);
        std::vector<OperatorId> seconds;
        for (OperatorId op : ops) {
            if (!within_budget()) return;
            const State next = apply(state, op);
            if (task_.actions[op.index()].part != ActionPart::first_half) {
                visit(Step{op}, next);
                continue;
            }
            generator_.applicable_operators(next, seconds);
            for (OperatorId second : seconds) {
                if (task_.actions[second.index()].part != ActionPart::second_half) continue;
                if (!within_budget()) return;
                visit(Step{op, second}, apply(next, second));
            }
        }
    }

    bool shortcut(std::vector<Step>& steps) {
        bool any = false;
        std::optional<std::vector<State>> states;
        std::unordered_map<std::string, std::size_t> last;  // state -> its last position
        for (std::size_t i = 0; i < steps.size() && within_budget(); ++i) {
            if (!states) {  // after a change
                states = replay(steps);
                if (!states) return any;
                last.clear();
                for (std::size_t j = 0; j < states->size(); ++j) last[key((*states)[j])] = j;
            }
            // A loop: the state before step i comes back later.
            if (const std::size_t j = last[key((*states)[i])]; j > i) {
                steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(i),
                            steps.begin() + static_cast<std::ptrdiff_t>(j));
                ++stats_.shortcuts;
                any = true;
                states.reset();
                --i;  // i again (unsigned wrap is undone by ++i)
                continue;
            }
            std::optional<Step> best;
            std::size_t best_end = i;
            double best_saving = 0.0;
            one_step((*states)[i], [&](const Step& step, const State& next) {
                auto it = last.find(key(next));
                if (it == last.end() || it->second <= i + 1) return;
                double replaced = 0.0;
                for (std::size_t k = i; k < it->second; ++k) replaced += cost(steps[k]);
                const double saving = replaced - cost(step);
                const bool shorter = it->second - i > 1;
                if (saving < 0.0 || (saving == 0.0 && !shorter)) return;
                if (!best || saving > best_saving || (saving == best_saving && it->second > best_end)) {
                    best = step;
                    best_end = it->second;
                    best_saving = saving;
                }
            });
            if (!best) continue;
            steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(i),
                        steps.begin() + static_cast<std::ptrdiff_t>(best_end));
            steps.insert(steps.begin() + static_cast<std::ptrdiff_t>(i), *best);
            ++stats_.shortcuts;
            any = true;
            states.reset();
        }
        return any;
    }

    bool eliminate(std::vector<Step>& steps) {
        bool any = false;
        for (std::size_t i = 0; i < steps.size() && within_budget(); ++i) {
            // Replay without step i, skipping the steps that no longer apply.
            State s = initial_;
            std::vector<Step> kept(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(i));
            for (const Step& step : kept)
                for (OperatorId op : step) s = apply(s, op);
            double removed = cost(steps[i]);
            for (std::size_t k = i + 1; k < steps.size(); ++k) {
                State t = s;
                bool ok = true;
                for (OperatorId op : steps[k]) {
                    if (!applicable(task_.actions[op.index()], t)) {
                        ok = false;
                        break;
                    }
                    t = apply(t, op);
                }
                if (ok) {
                    s = std::move(t);
                    kept.push_back(steps[k]);
                } else {
                    removed += cost(steps[k]);
                }
            }
            if (!holds(goal_, s) || removed < 0.0) continue;
            if (removed == 0.0 && kept.size() + 1 > steps.size()) continue;
            stats_.eliminations += steps.size() - kept.size();
            steps = std::move(kept);
            any = true;
            if (i > 0)
                --i;  // the step now at i, and the one before it, again
            else
                i = static_cast<std::size_t>(-1);
        }
        return any;
    }

    const GroundTask& task_;
    const SuccessorGenerator& generator_;
    const State& initial_;
    const Condition& goal_;
    const PlanImprovementOptions& options_;
    PlanImprovementStatistics& stats_;
    std::uint64_t unit_;  // the work of one successor: the state's words and the axioms evaluated
};

}  // namespace

std::vector<OperatorId> improve_plan(const GroundTask& task, const SuccessorGenerator& generator,
                                     const State& initial, const Condition& goal,
                                     std::vector<OperatorId> plan, const PlanImprovementOptions& options,
                                     PlanImprovementStatistics* statistics) {
    PlanImprovementStatistics own;
    PlanImprovementStatistics& stats = statistics ? *statistics : own;
    std::vector<Step> steps;
    for (std::size_t i = 0; i < plan.size(); ++i) {
        Step step{plan[i]};
        if (task.actions[plan[i].index()].part == ActionPart::first_half && i + 1 < plan.size())
            step.push_back(plan[++i]);
        steps.push_back(std::move(step));
    }
    Improver improver(task, generator, initial, goal, options, stats);
    steps = improver.run(std::move(steps));
    std::vector<OperatorId> out;
    for (const Step& step : steps) out.insert(out.end(), step.begin(), step.end());
    return out;
}

}  // namespace optio::planner
