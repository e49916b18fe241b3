#include "planner/condition_axioms.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

namespace optio::planner {
namespace {

using pddl::ConditionId;
using pddl::ConditionKind;
using pddl::ConditionNode;
using pddl::ExpressionId;
using pddl::Formulas;
using pddl::Term;
using pddl::VariableId;

// Formulas nest as deep as the reader lets them; this bounds every walk below.
constexpr std::size_t MAX_DEPTH = 1024;
constexpr double SIZE_CAP = 1e30;  // DNF bounds saturate here (forall: body ^ objects)

using Remap = std::vector<std::uint32_t>;  // old variable index -> new one (UINT32_MAX = unmapped)

// Where a condition lives: its arena and the variable table its terms index.
struct Scope {
    Formulas* formulas;
    const std::vector<pddl::Variable>* variables;
};

// A compiled condition (negation normal form, in the scope's arena) and its DNF bound.
struct Compiled {
    ConditionId id;
    double size = 1.0;
    bool fixed = false;  // only static atoms and equalities: grounds to true or false
};

class Compiler {
public:
    Compiler(const pddl::Domain& domain, const pddl::Problem& problem, const ConditionAxiomOptions& options)
        : original_(domain), problem_(problem), options_(options), out_(domain) {
        classify_predicates();
        count_objects();
    }

    std::optional<CompiledConditions> run() {
        for (std::size_t a = 0; a < out_.actions.size(); ++a) {
            const Scope scope{&out_.formulas, &out_.actions[a].variables};
            out_.actions[a].precondition = compile(scope, out_.actions[a].precondition, true, 0).id;
            compile_effect_conditions(scope, out_.actions[a].effect, 0);
        }
        // Introduced axioms are appended while the domain's own are compiled: index, and a copy of
        // the variable table (the vector may move).
        const std::size_t own_axioms = out_.axioms.size();
        for (std::size_t i = 0; i < own_axioms; ++i) {
            const std::vector<pddl::Variable> variables = out_.axioms[i].variables;
            const Scope scope{&out_.formulas, &variables};
            const ConditionId body = compile(scope, out_.axioms[i].condition, true, 0).id;
            out_.axioms[i].condition = body;
        }
        Formulas goal_formulas = problem_.formulas;
        ConditionId goal = problem_.goal;
        const std::size_t before_goal = introduced_;
        {
            const Scope scope{&goal_formulas, &problem_.goal_variables};
            goal = compile(scope, goal, true, 0).id;
        }
        if (out_.axioms.empty()) return std::nullopt;  // nothing to derive: ground the task as given

        CompiledConditions result;
        if (introduced_ > before_goal) {
            result.problem = problem_;
            result.problem->formulas = std::move(goal_formulas);
            result.problem->goal = goal;
        }
        const std::vector<std::size_t> strata = pddl::axiom_strata(out_);
        if (strata.size() != out_.axioms.size())
            fail("planner.unstratified-axioms", out_.axioms.front().span,
                 "the derived predicates cannot be stratified (a cycle through negation)");
        result.real_actions = out_.actions.size();
        for (std::size_t i = 0; i < out_.axioms.size(); ++i) add_pseudo_actions(i, strata[i], result.strata);
        result.introduced_predicates = introduced_;
        result.derived_predicate.assign(out_.predicates.size(), 0);
        for (const pddl::Axiom& a : out_.axioms) result.derived_predicate[a.predicate.index()] = 1;
        result.domain = std::move(out_);
        return result;
    }

private:
    [[noreturn]] void fail(const std::string& code, SourceSpan span, const std::string& message) const {
        if (span.file.empty()) span.file = original_.file;
        Diagnostic d;
        d.code = code;
        d.span = std::move(span);
        d.message = message;
        throw DiagnosticError(std::move(d));
    }
    void check_depth(std::size_t depth, const SourceSpan& span) const {
        if (depth > MAX_DEPTH)
            fail("planner.condition-too-deep", span,
                 "condition nests deeper than " + std::to_string(MAX_DEPTH) + " levels");
    }

    // Static: never changed by an effect and not derived; grounding folds these atoms to true/false.
    void classify_predicates() {
        static_.assign(original_.predicates.size(), 1);
        for (const pddl::EffectNode& e : original_.formulas.effects)
            if ((e.kind == pddl::EffectKind::add || e.kind == pddl::EffectKind::del) && e.predicate.valid())
                static_[e.predicate.index()] = 0;
        for (const pddl::Axiom& a : original_.axioms)
            if (a.predicate.valid()) static_[a.predicate.index()] = 0;
    }

    void count_objects() {
        type_count_.assign(original_.types.size(), 0.0);
        for (std::size_t t = 0; t < original_.types.size(); ++t)
            for (const pddl::Object& o : problem_.objects) {
                bool match = t == 0;
                for (pddl::TypeId ot : o.types)
                    if (original_.is_subtype(ot, pddl::TypeId(t))) match = true;
                if (match) type_count_[t] += 1.0;
            }
    }

    [[nodiscard]] double objects_of(const pddl::Variable& v) const {
        if (v.types.empty()) return type_count_.empty() ? 0.0 : type_count_[0];
        double n = 0.0;  // (either a b): at most the sum
        for (pddl::TypeId t : v.types) n += type_count_[t.index()];
        return n;
    }

    [[nodiscard]] bool is_static(pddl::PredicateId p) const {
        return p.index() < static_.size() && static_[p.index()] != 0;
    }

    static ConditionId add(const Scope& s, ConditionNode node) { return s.formulas->add(std::move(node)); }
    static ConditionId negation_of(const Scope& s, ConditionId id, const SourceSpan& span) {
        ConditionNode n;
        n.kind = ConditionKind::negation;
        n.children = {id};
        n.span = span;
        return add(s, std::move(n));
    }
    static ConditionId constant(const Scope& s, bool value, const SourceSpan& span) {
        ConditionNode n;  // (and) is true, (or) is false
        n.kind = value ? ConditionKind::conjunction : ConditionKind::disjunction;
        n.span = span;
        return add(s, std::move(n));
    }

    Compiled compile(const Scope& s, ConditionId id, bool positive, std::size_t depth) {
        if (!id.valid()) return {positive ? id : constant(s, false, {}), 1.0, true};
        const ConditionNode node = s.formulas->at(id);  // a copy: the arena grows below
        check_depth(depth, node.span);
        switch (node.kind) {
            case ConditionKind::truth: return {positive ? id : constant(s, false, node.span), 1.0, true};
            case ConditionKind::atom:
                return {positive ? id : negation_of(s, id, node.span), 1.0, is_static(node.predicate)};
            case ConditionKind::equality: return {positive ? id : negation_of(s, id, node.span), 1.0, true};
            case ConditionKind::compare:
                // (not (= a b)) grounds to a < b or a > b.
                return {positive ? id : negation_of(s, id, node.span),
                        !positive && node.comparator == pddl::Comparator::equal ? 2.0 : 1.0, false};
            case ConditionKind::negation: return compile(s, node.children[0], !positive, depth + 1);
            case ConditionKind::implication: {
                // a -> b is (not a) or b; negated, a and (not b).
                std::vector<Compiled> parts{compile(s, node.children[0], !positive, depth + 1),
                                            compile(s, node.children[1], positive, depth + 1)};
                return junction(s, !positive, std::move(parts), node.span);
            }
            case ConditionKind::conjunction:
            case ConditionKind::disjunction: {
                std::vector<Compiled> parts;
                for (ConditionId child : node.children)
                    parts.push_back(compile(s, child, positive, depth + 1));
                return junction(s, (node.kind == ConditionKind::conjunction) == positive, std::move(parts),
                                node.span);
            }
            case ConditionKind::exists:
            case ConditionKind::forall: {
                Compiled body = compile(s, node.children[0], positive, depth + 1);
                return quantifier(s, (node.kind == ConditionKind::forall) == positive, node.bound, body,
                                  node.span);
            }
        }
        return {id, 1.0, false};
    }

    static double bound_of(bool is_and, const std::vector<Compiled>& parts) {
        double size = is_and ? 1.0 : 0.0;
        for (const Compiled& p : parts) {
            if (p.fixed) continue;  // true or false once grounded: a factor of 1 or 0, a term of 0 or all
            size = is_and ? std::min(SIZE_CAP, size * p.size) : std::min(SIZE_CAP, size + p.size);
        }
        return std::max(1.0, size);
    }

    Compiled junction(const Scope& s, bool is_and, std::vector<Compiled> parts, const SourceSpan& span) {
        const auto limit = static_cast<double>(options_.max_dnf);
        double size = bound_of(is_and, parts);
        while (size > limit) {
            // The largest part becomes a derived predicate (a factor or a term of 1).
            auto largest = parts.end();
            for (auto it = parts.begin(); it != parts.end(); ++it)
                if (!it->fixed && it->size > 1.0 && (largest == parts.end() || it->size > largest->size))
                    largest = it;
            if (largest == parts.end()) break;
            *largest = Compiled{derive(s, largest->id, span), 1.0, false};
            size = bound_of(is_and, parts);
        }
        ConditionNode n;
        n.kind = is_and ? ConditionKind::conjunction : ConditionKind::disjunction;
        n.span = span;
        bool fixed = true;
        for (const Compiled& p : parts) {
            n.children.push_back(p.id);
            fixed = fixed && p.fixed;
        }
        const ConditionId id = add(s, std::move(n));
        if (size > limit) return {derive(s, id, span), 1.0, false};  // many small terms: one predicate
        return {id, fixed ? 1.0 : size, fixed};
    }

    Compiled quantifier(const Scope& s, bool is_forall, const std::vector<VariableId>& bound, Compiled body,
                        const SourceSpan& span) {
        const auto limit = static_cast<double>(options_.max_dnf);
        double objects = 1.0;
        for (VariableId v : bound)
            objects = std::min(SIZE_CAP, objects * objects_of((*s.variables)[v.index()]));
        double size = 1.0;
        if (!body.fixed) {
            size = is_forall ? (body.size <= 1.0 ? 1.0 : std::min(SIZE_CAP, std::pow(body.size, objects)))
                             : std::min(SIZE_CAP, objects * body.size);
        }
        if (is_forall && size > limit) {  // each object's alternatives multiply: derive the body
            body = Compiled{derive(s, body.id, span), 1.0, false};
            size = 1.0;
        }
        ConditionNode n;
        n.kind = is_forall ? ConditionKind::forall : ConditionKind::exists;
        n.bound = bound;
        n.children = {body.id};
        n.span = span;
        const ConditionId id = add(s, std::move(n));
        // An existential that does not fit becomes a predicate whose axiom has its variables as
        // parameters: grounding joins them instead of enumerating them.
        if (size > limit) return {derive(s, id, span), 1.0, false};
        return {id, body.fixed ? 1.0 : size, body.fixed};
    }

    // Variables a condition uses (free) and binds, in order of first appearance; explicit stack.
    void collect_variables(const Formulas& f, ConditionId root, std::vector<std::uint32_t>& used,
                           std::vector<std::uint32_t>& bound) const {
        std::set<std::uint32_t> seen_used;
        std::set<std::uint32_t> seen_bound;
        auto use_term = [&](const Term& t) {
            if (t.is_variable() && seen_used.insert(t.index).second) used.push_back(t.index);
        };
        std::vector<ExpressionId> expressions;
        std::vector<ConditionId> stack{root};
        while (!stack.empty()) {
            const ConditionId id = stack.back();
            stack.pop_back();
            if (!id.valid()) continue;
            const ConditionNode& n = f.at(id);
            for (const Term& t : n.args) use_term(t);
            for (VariableId v : n.bound)
                if (seen_bound.insert(v.value()).second) bound.push_back(v.value());
            if (n.kind == ConditionKind::compare) expressions.insert(expressions.end(), {n.lhs, n.rhs});
            for (auto it = n.children.rbegin(); it != n.children.rend(); ++it) stack.push_back(*it);
        }
        while (!expressions.empty()) {
            const ExpressionId id = expressions.back();
            expressions.pop_back();
            if (!id.valid()) continue;
            const pddl::ExpressionNode& e = f.at(id);
            for (const Term& t : e.args) use_term(t);
            expressions.insert(expressions.end(), e.children.begin(), e.children.end());
        }
        std::erase_if(used, [&](std::uint32_t v) { return seen_bound.count(v) != 0; });
    }

    [[nodiscard]] Term remap_term(const Term& t, const Remap& remap) const {
        if (!t.is_variable()) return t;
        return Term::variable(VariableId(remap.at(t.index)));
    }

    ExpressionId copy_expression(const Formulas& from, ExpressionId id, Formulas& to, const Remap& remap,
                                 std::size_t depth) {
        if (!id.valid()) return id;
        pddl::ExpressionNode e = from.at(id);
        check_depth(depth, e.span);
        for (Term& t : e.args) t = remap_term(t, remap);
        for (ExpressionId& c : e.children) c = copy_expression(from, c, to, remap, depth + 1);
        return to.add(std::move(e));
    }

    // A copy of the condition `id` of `from` in `to`, its variables renumbered.
    ConditionId copy_condition(const Formulas& from, ConditionId id, Formulas& to, const Remap& remap,
                               std::size_t depth) {
        if (!id.valid()) return id;
        ConditionNode n = from.at(id);
        check_depth(depth, n.span);
        for (Term& t : n.args) t = remap_term(t, remap);
        for (VariableId& v : n.bound) v = VariableId(remap.at(v.index()));
        for (ConditionId& c : n.children) c = copy_condition(from, c, to, remap, depth + 1);
        if (n.kind == ConditionKind::compare) {
            n.lhs = copy_expression(from, n.lhs, to, remap, depth + 1);
            n.rhs = copy_expression(from, n.rhs, to, remap, depth + 1);
        }
        return to.add(std::move(n));
    }

    // A new derived predicate over the free variables of the compiled condition `id`, defined by an
    // axiom with that body; returns its atom, in the scope's arena and numbering.
    ConditionId derive(const Scope& s, ConditionId id, const SourceSpan& span) {
        std::vector<std::uint32_t> free;
        std::vector<std::uint32_t> bound;
        collect_variables(*s.formulas, id, free, bound);
        std::sort(free.begin(), free.end());
        pddl::Predicate predicate;
        predicate.name =
            "optio-condition-" + std::to_string(out_.predicates.size() - original_.predicates.size());
        predicate.span = span;
        pddl::Axiom axiom;
        Remap remap(s.variables->size(), UINT32_MAX);
        for (std::uint32_t v : free) {
            remap[v] = static_cast<std::uint32_t>(axiom.variables.size());
            axiom.variables.push_back((*s.variables)[v]);
            predicate.parameters.push_back((*s.variables)[v]);
        }
        axiom.parameter_count = free.size();
        for (std::uint32_t v : bound) {
            remap[v] = static_cast<std::uint32_t>(axiom.variables.size());
            axiom.variables.push_back((*s.variables)[v]);
        }
        axiom.predicate = pddl::PredicateId(out_.predicates.size());
        axiom.condition = copy_condition(*s.formulas, id, out_.formulas, remap, 0);
        axiom.actions_before = out_.actions.size();
        axiom.span = span;
        out_.predicates.push_back(std::move(predicate));
        out_.axioms.push_back(std::move(axiom));
        static_.push_back(0);
        ++introduced_;
        ConditionNode atom;
        atom.kind = ConditionKind::atom;
        atom.predicate = out_.axioms.back().predicate;
        for (std::uint32_t v : free) atom.args.push_back(Term::variable(VariableId(v)));
        atom.span = span;
        return add(s, std::move(atom));
    }

    void compile_effect_conditions(const Scope& s, pddl::EffectId id, std::size_t depth) {
        if (!id.valid()) return;
        check_depth(depth, out_.formulas.at(id).span);
        const std::vector<pddl::EffectId> children = out_.formulas.at(id).children;
        if (out_.formulas.at(id).kind == pddl::EffectKind::when) {
            const ConditionId condition = out_.formulas.at(id).condition;
            const ConditionId compiled = compile(s, condition, true, 0).id;
            out_.formulas.effects[id.index()].condition = compiled;
        }
        for (pddl::EffectId child : children) compile_effect_conditions(s, child, depth + 1);
    }

    // Disjuncts of the body, each with its top-level existential variables lifted out.
    void split_body(const Formulas& f, ConditionId id, std::vector<ConditionId>& disjuncts,
                    std::size_t depth) {
        const ConditionNode& n = f.at(id);
        check_depth(depth, n.span);
        if (n.kind == ConditionKind::disjunction && !n.children.empty()) {
            const std::vector<ConditionId> children = n.children;
            for (ConditionId c : children) split_body(f, c, disjuncts, depth + 1);
        } else {
            disjuncts.push_back(id);
        }
    }
    void strip_exists(const Formulas& f, ConditionId id, std::vector<std::uint32_t>& lifted,
                      std::vector<ConditionId>& conjuncts, std::size_t depth) {
        const ConditionNode& n = f.at(id);
        check_depth(depth, n.span);
        if (n.kind == ConditionKind::exists) {
            for (VariableId v : n.bound) lifted.push_back(v.value());
            strip_exists(f, n.children[0], lifted, conjuncts, depth + 1);
        } else if (n.kind == ConditionKind::conjunction) {
            const std::vector<ConditionId> children = n.children;
            for (ConditionId c : children) strip_exists(f, c, lifted, conjuncts, depth + 1);
        } else {
            conjuncts.push_back(id);
        }
    }

    void add_pseudo_actions(std::size_t index, std::size_t stratum, std::vector<std::uint32_t>& strata) {
        const pddl::Axiom axiom = out_.axioms[index];
        std::vector<ConditionId> disjuncts;
        if (axiom.condition.valid())
            split_body(out_.formulas, axiom.condition, disjuncts, 0);
        else
            disjuncts.push_back(axiom.condition);
        for (ConditionId disjunct : disjuncts) {
            std::vector<std::uint32_t> lifted;
            std::vector<ConditionId> conjuncts;
            if (disjunct.valid()) strip_exists(out_.formulas, disjunct, lifted, conjuncts, 0);
            // Head parameters keep their numbers, lifted variables follow, the rest after them.
            Remap remap(axiom.variables.size(), UINT32_MAX);
            pddl::Action action;
            action.name = "derive " + out_.predicates[axiom.predicate.index()].name;
            action.span = axiom.span;
            auto place = [&](std::uint32_t v) {
                if (remap[v] != UINT32_MAX) return;
                remap[v] = static_cast<std::uint32_t>(action.variables.size());
                action.variables.push_back(axiom.variables[v]);
            };
            for (std::uint32_t v = 0; v < axiom.parameter_count; ++v) place(v);
            for (std::uint32_t v : lifted) place(v);
            action.parameter_count = action.variables.size();
            for (std::uint32_t v = 0; v < axiom.variables.size(); ++v) place(v);
            ConditionNode body;
            body.kind = ConditionKind::conjunction;
            body.span = axiom.span;
            for (ConditionId c : conjuncts)
                body.children.push_back(copy_condition(out_.formulas, c, out_.formulas, remap, 0));
            action.precondition = out_.formulas.add(std::move(body));
            pddl::EffectNode head;
            head.kind = pddl::EffectKind::add;
            head.predicate = axiom.predicate;
            for (std::uint32_t v = 0; v < axiom.parameter_count; ++v)
                head.args.push_back(Term::variable(VariableId(v)));
            head.span = axiom.span;
            action.effect = out_.formulas.add(std::move(head));
            out_.actions.push_back(std::move(action));
            strata.push_back(static_cast<std::uint32_t>(stratum));
        }
    }

    const pddl::Domain& original_;
    const pddl::Problem& problem_;
    const ConditionAxiomOptions& options_;
    pddl::Domain out_;
    std::vector<char> static_;        // per predicate of out_
    std::vector<double> type_count_;  // objects per type
    std::size_t introduced_ = 0;
};

}  // namespace

std::optional<CompiledConditions> compile_condition_axioms(const pddl::Domain& domain,
                                                           const pddl::Problem& problem,
                                                           const ConditionAxiomOptions& options) {
    return Compiler(domain, problem, options).run();
}

}  // namespace optio::planner
