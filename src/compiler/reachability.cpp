#include "compiler/reachability.h"

#include <algorithm>
#include <functional>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace optio::compiler {

namespace {

using Tuple = std::vector<std::uint32_t>;
constexpr std::uint32_t UNBOUND = 0xffffffffu;

struct TupleHash {
    std::size_t operator()(const Tuple& t) const noexcept {
        std::size_t h = 1469598103934665603ull;
        for (auto v : t) h = (h ^ v) * 1099511628211ull;
        return h;
    }
};

struct Pattern {
    pddl::PredicateId predicate;
    std::vector<pddl::Term> args;
};

struct RelaxedAction {
    std::vector<Pattern> pre;  // positive atoms only
    std::vector<Pattern> add;
    std::size_t parameters = 0;
    std::vector<pddl::TypeId> types;  // per parameter
};

void collect_pre(const pddl::Formulas& f, pddl::ConditionId id, std::vector<Pattern>& out) {
    if (!id.valid()) return;
    const auto& node = f.at(id);
    if (node.kind == pddl::ConditionKind::atom) out.push_back({node.predicate, node.args});
    if (node.kind == pddl::ConditionKind::conjunction) {
        for (auto child : node.children) collect_pre(f, child, out);
    }
}

void collect_add(const pddl::Formulas& f, pddl::EffectId id, std::vector<Pattern>& out) {
    if (!id.valid()) return;
    const auto& node = f.at(id);
    if (node.kind == pddl::EffectKind::add) out.push_back({node.predicate, node.args});
    if (node.kind == pddl::EffectKind::conjunction) {
        for (auto child : node.children) collect_add(f, child, out);
    }
}

class Explorer {
public:
    Explorer(const pddl::Domain& d, const pddl::Problem& p) : d_(d), p_(p) {
        facts_.resize(d.predicates.size());
        sets_.resize(d.predicates.size());
        index_.resize(d.predicates.size());
        for (const auto& a : d.actions) {
            RelaxedAction r;
            collect_pre(d.formulas, a.precondition, r.pre);
            collect_add(d.formulas, a.effect, r.add);
            r.parameters = a.parameter_count;
            for (std::size_t i = 0; i < a.parameter_count; ++i) {
                r.types.push_back(a.variables[i].types.empty() ? pddl::TypeId(0)
                                                               : a.variables[i].types.front());
            }
            actions_.push_back(std::move(r));
        }
        by_type_.resize(d.types.size());
        for (std::size_t t = 0; t < d.types.size(); ++t) {
            for (std::size_t o = 0; o < p.objects.size(); ++o) {
                if (is_of(pddl::ObjectId(o), pddl::TypeId(t)))
                    by_type_[t].push_back(static_cast<std::uint32_t>(o));
            }
        }
    }

    void run() {
        applicable_.assign(actions_.size(), false);
        std::vector<std::pair<std::size_t, Tuple>> delta;
        for (const auto& atom : p_.init) {
            Tuple t;
            for (auto o : atom.args) t.push_back(o.value());
            if (insert(atom.predicate.index(), t)) delta.emplace_back(atom.predicate.index(), t);
        }
        // Actions without positive preconditions fire once, whatever holds.
        std::vector<std::pair<std::size_t, Tuple>> fresh;
        for (std::size_t a = 0; a < actions_.size(); ++a) {
            if (actions_[a].pre.empty()) {
                Tuple binding(actions_[a].parameters, UNBOUND);
                complete(a, binding, 0, fresh);
            }
        }
        for (auto& f : fresh) delta.push_back(std::move(f));
        while (!delta.empty()) {
            std::vector<std::vector<Tuple>> delta_by(d_.predicates.size());
            for (auto& [pred, t] : delta) delta_by[pred].push_back(t);
            std::vector<std::pair<std::size_t, Tuple>> next;
            for (std::size_t a = 0; a < actions_.size(); ++a) {
                const auto& action = actions_[a];
                for (std::size_t pivot = 0; pivot < action.pre.size(); ++pivot) {
                    const auto& candidates = delta_by[action.pre[pivot].predicate.index()];
                    for (const auto& t : candidates) {
                        Tuple binding(action.parameters, UNBOUND);
                        if (!match(a, action.pre[pivot], t, binding)) continue;
                        join(a, pivot, 0, binding, next);
                    }
                }
            }
            delta = std::move(next);
        }
    }

    [[nodiscard]] bool holds(std::size_t predicate, const Tuple& t) const {
        return sets_[predicate].count(t) > 0;
    }
    // Some reached fact fits the pattern (UNBOUND = any).
    [[nodiscard]] bool fits(std::size_t predicate, const Tuple& pattern) const {
        for (const auto& t : facts_[predicate]) {
            bool ok = true;
            for (std::size_t i = 0; i < t.size() && ok; ++i) ok = pattern[i] == UNBOUND || pattern[i] == t[i];
            if (ok) return true;
        }
        return false;
    }
    [[nodiscard]] const std::vector<bool>& applicable() const { return applicable_; }
    [[nodiscard]] const std::vector<RelaxedAction>& actions() const { return actions_; }

private:
    bool is_of(pddl::ObjectId o, pddl::TypeId t) const {
        for (auto type : p_.object(o).types) {
            if (d_.is_subtype(type, t)) return true;
        }
        return false;
    }

    bool insert(std::size_t predicate, const Tuple& t) {
        if (!sets_[predicate].insert(t).second) return false;
        auto& by_position = index_[predicate];
        if (by_position.size() < t.size()) by_position.resize(t.size());
        for (std::size_t i = 0; i < t.size(); ++i) {
            by_position[i][t[i]].push_back(static_cast<std::uint32_t>(facts_[predicate].size()));
        }
        facts_[predicate].push_back(t);
        return true;
    }

    bool match(std::size_t a, const Pattern& pattern, const Tuple& t, Tuple& binding) const {
        for (std::size_t i = 0; i < pattern.args.size(); ++i) {
            const auto& term = pattern.args[i];
            if (!term.is_variable()) {
                if (term.index != t[i]) return false;
                continue;
            }
            auto& slot = binding[term.index];
            if (slot == UNBOUND) {
                if (!is_of(pddl::ObjectId(t[i]), actions_[a].types[term.index])) return false;
                slot = t[i];
            } else if (slot != t[i]) {
                return false;
            }
        }
        return true;
    }

    void join(std::size_t a, std::size_t pivot, std::size_t i, Tuple& binding,
              std::vector<std::pair<std::size_t, Tuple>>& out) {
        const auto& action = actions_[a];
        if (i == action.pre.size()) {
            complete(a, binding, 0, out);
            return;
        }
        if (i == pivot) {
            join(a, pivot, i + 1, binding, out);
            return;
        }
        const Pattern& pattern = action.pre[i];
        // Fully bound: one lookup instead of a scan.
        Tuple key;
        bool bound = true;
        for (const auto& term : pattern.args) {
            const std::uint32_t v = term.is_variable() ? binding[term.index] : term.index;
            if (v == UNBOUND) {
                bound = false;
                break;
            }
            key.push_back(v);
        }
        if (bound) {
            if (holds(pattern.predicate.index(), key)) join(a, pivot, i + 1, binding, out);
            return;
        }
        // Partly bound: walk only the facts sharing the first bound argument (index by position).
        const std::size_t predicate = pattern.predicate.index();
        const auto& facts = facts_[predicate];
        for (std::size_t position = 0; position < pattern.args.size(); ++position) {
            const auto& term = pattern.args[position];
            const std::uint32_t v = term.is_variable() ? binding[term.index] : term.index;
            if (v == UNBOUND) continue;
            const auto& by_position = index_[predicate];
            if (position >= by_position.size()) return;
            auto it = by_position[position].find(v);
            if (it == by_position[position].end()) return;
            const std::vector<std::uint32_t> matches = it->second;  // copy: join may insert facts
            for (auto k : matches) bind_and_join(a, pivot, i, pattern, facts[k], binding, out);
            return;
        }
        const std::size_t count = facts.size();
        for (std::size_t k = 0; k < count; ++k) {
            const Tuple fact = facts_[predicate][k];  // copy: joining may grow the vector
            bind_and_join(a, pivot, i, pattern, fact, binding, out);
        }
    }

    // Binds the pattern's free variables to `fact`, joins the rest, then unbinds them.
    void bind_and_join(std::size_t a, std::size_t pivot, std::size_t i, const Pattern& pattern,
                       const Tuple& fact, Tuple& binding, std::vector<std::pair<std::size_t, Tuple>>& out) {
        std::uint32_t bound[8];
        std::size_t count = 0;
        bool ok = true;
        for (std::size_t p = 0; p < pattern.args.size() && ok; ++p) {
            const auto& term = pattern.args[p];
            if (!term.is_variable()) {
                ok = term.index == fact[p];
            } else if (binding[term.index] == UNBOUND) {
                ok = is_of(pddl::ObjectId(fact[p]), actions_[a].types[term.index]) && count < 8;
                if (ok) {
                    binding[term.index] = fact[p];
                    bound[count++] = term.index;
                }
            } else {
                ok = binding[term.index] == fact[p];
            }
        }
        if (ok) join(a, pivot, i + 1, binding, out);
        for (std::size_t k = 0; k < count; ++k) binding[bound[k]] = UNBOUND;
    }

    void complete(std::size_t a, Tuple& binding, std::size_t param,
                  std::vector<std::pair<std::size_t, Tuple>>& out) {
        const auto& action = actions_[a];
        while (param < action.parameters && binding[param] != UNBOUND) ++param;
        if (param == action.parameters) {
            applicable_[a] = true;
            for (const auto& eff : action.add) {
                Tuple t;
                for (const auto& term : eff.args)
                    t.push_back(term.is_variable() ? binding[term.index] : term.index);
                if (std::find(t.begin(), t.end(), UNBOUND) != t.end()) continue;
                if (insert(eff.predicate.index(), t)) out.emplace_back(eff.predicate.index(), t);
            }
            return;
        }
        for (auto o : by_type_[action.types[param].index()]) {
            binding[param] = o;
            complete(a, binding, param + 1, out);
        }
        binding[param] = UNBOUND;
    }

    const pddl::Domain& d_;
    const pddl::Problem& p_;
    std::vector<RelaxedAction> actions_;
    std::vector<std::vector<Tuple>> facts_;
    std::vector<std::unordered_set<Tuple, TupleHash>> sets_;
    std::vector<std::vector<std::unordered_map<std::uint32_t, std::vector<std::uint32_t>>>> index_;
    std::vector<std::vector<std::uint32_t>> by_type_;
    std::vector<bool> applicable_;
};

std::string pattern_text(const pddl::Domain& d, const pddl::Problem& p, std::size_t predicate, const Tuple& t,
                         const std::vector<std::string>& names) {
    std::string out = "(" + d.predicates[predicate].name;
    for (std::size_t i = 0; i < t.size(); ++i) {
        out +=
            " " + (t[i] == UNBOUND ? (i < names.size() ? names[i] : std::string("?")) : p.objects[t[i]].name);
    }
    return out + ")";
}

}  // namespace

ReachabilityReport relaxed_reachability(const pddl::Domain& d, const pddl::Problem& p) {
    Explorer explorer(d, p);
    explorer.run();
    ReachabilityReport report;
    report.applicable = explorer.applicable();
    if (!p.goal.valid()) return report;
    std::vector<pddl::ConditionId> goals;
    const auto& root = p.formulas.at(p.goal);
    if (root.kind == pddl::ConditionKind::conjunction) {
        goals = root.children;
    } else {
        goals.push_back(p.goal);
    }
    for (std::size_t g = 0; g < goals.size(); ++g) {
        const auto& node = p.formulas.at(goals[g]);
        if (node.kind != pddl::ConditionKind::atom) continue;
        Tuple t;
        for (const auto& term : node.args) t.push_back(term.index);
        if (explorer.holds(node.predicate.index(), t)) continue;
        ReachabilityReport::Unreachable u;
        u.goal = g;
        u.goal_text = pattern_text(d, p, node.predicate.index(), t, {});
        // Walk back: the first adder of the fact, its first precondition that cannot hold, and so on.
        std::size_t predicate = node.predicate.index();
        Tuple pattern = t;
        std::vector<std::string> names;
        std::set<std::pair<std::size_t, Tuple>> seen;
        for (int depth = 0; depth < 32; ++depth) {
            const std::string here = pattern_text(d, p, predicate, pattern, names);
            if (!seen.insert({predicate, pattern}).second) {
                u.blocking_fact = here;
                u.chain.push_back(here + " is only reachable through itself");
                break;
            }
            std::optional<std::size_t> adder;
            Tuple binding;
            for (std::size_t a = 0; a < explorer.actions().size() && !adder; ++a) {
                const auto& action = explorer.actions()[a];
                for (const auto& eff : action.add) {
                    if (eff.predicate.index() != predicate) continue;
                    Tuple b(action.parameters, UNBOUND);
                    bool ok = true;
                    for (std::size_t i = 0; i < eff.args.size() && ok; ++i) {
                        const auto& term = eff.args[i];
                        if (pattern[i] == UNBOUND) continue;
                        if (!term.is_variable()) {
                            ok = term.index == pattern[i];
                        } else if (b[term.index] == UNBOUND) {
                            b[term.index] = pattern[i];
                        } else {
                            ok = b[term.index] == pattern[i];
                        }
                    }
                    if (ok) {
                        adder = a;
                        binding = b;
                        break;
                    }
                }
            }
            if (!adder) {
                u.blocking_fact = here;
                u.chain.push_back("no action adds " + here);
                break;
            }
            const auto& action = explorer.actions()[*adder];
            const auto& pddl_action = d.actions[*adder];
            std::optional<std::pair<std::size_t, Tuple>> missing;
            std::vector<std::string> missing_names;
            for (const auto& pre : action.pre) {
                Tuple q;
                std::vector<std::string> qnames;
                for (const auto& term : pre.args) {
                    q.push_back(term.is_variable() ? binding[term.index] : term.index);
                    qnames.push_back(term.is_variable() ? pddl_action.variables[term.index].name : "?");
                }
                if (!explorer.fits(pre.predicate.index(), q)) {
                    missing = {pre.predicate.index(), q};
                    missing_names = qnames;
                    break;
                }
            }
            if (!missing) {
                u.blocking_fact = here;
                u.chain.push_back(here + " is added by " + pddl_action.name +
                                  ", whose preconditions each hold but never together");
                break;
            }
            u.chain.push_back(here + " is added by " + pddl_action.name + ", which needs " +
                              pattern_text(d, p, missing->first, missing->second, missing_names));
            predicate = missing->first;
            pattern = missing->second;
            names = missing_names;
        }
        report.unreachable.push_back(std::move(u));
    }
    return report;
}

std::vector<Diagnostic> unreachable_goal_diagnostics(const ReachabilityReport& report,
                                                     const usecase::Problem& problem) {
    std::vector<Diagnostic> out;
    const usecase::Problem* source = &problem;
    for (const auto& u : report.unreachable) {
        Diagnostic d;
        d.code = "compiler.unreachable-goal";
        d.severity = Severity::error;
        d.message = "goal " + u.goal_text + " cannot be reached: no action can add " + u.blocking_fact;
        d.notes = u.chain;
        if (source != nullptr) {
            d.element = source->id.str();
            d.span = u.goal < source->goals.size() ? source->goals[u.goal].span : source->span;
        }
        out.push_back(std::move(d));
    }
    return out;
}

}  // namespace optio::compiler
