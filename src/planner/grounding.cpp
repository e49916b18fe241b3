#include "planner/grounding.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "planner/axioms.h"
#include "planner/condition_axioms.h"

namespace optio::planner {
namespace {

using pddl::ConditionId;
using pddl::ConditionKind;
using pddl::EffectId;
using pddl::EffectKind;
using pddl::ExpressionId;
using pddl::ExpressionKind;
using pddl::ObjectId;
using pddl::Term;

struct TimeUp {};

using Binding = std::vector<ObjectId>;  // per variable; invalid = unbound

struct CoreAtom {
    pddl::PredicateId predicate;
    std::vector<Term> args;
    bool is_static = false;
};

struct Constraint {
    Term a;
    Term b;
    bool equal = true;
};

struct Schema {
    pddl::ActionId id;
    std::vector<CoreAtom> atoms;
    std::vector<Constraint> constraints;
    bool has_fluent_atom = false;
    // Ground in halves (ActionPart): free_parameter[i] for the parameters the precondition does
    // not read; they are bound by the second half only.
    bool split = false;
    std::vector<char> free_parameter;
};

struct Clause {
    std::vector<FactId> positive;
    std::vector<FactId> negative;
    std::vector<NumericCondition> numeric;
};
using Dnf = std::vector<Clause>;  // empty = false; one empty clause = true

// Which formulas and variables a formula refers to (domain action or problem goal).
struct Scope {
    const pddl::Formulas* formulas;
    const std::vector<pddl::Variable>* variables;
};

enum class ExprStatus { ok, undefined, nonlinear, irrelevant };

struct Linear {
    double constant = 0.0;
    std::map<std::uint32_t, double> terms;  // relevant var -> coefficient (ordered: deterministic)
    [[nodiscard]] bool is_constant() const { return terms.empty(); }
};

struct Instance {
    std::uint32_t schema;
    std::vector<ObjectId> args;  // a half leaves the other half's parameters invalid
    ActionPart part = ActionPart::whole;
};

class Grounder {
public:
    Grounder(const pddl::Domain& domain, const pddl::Problem& problem, const GroundingOptions& options)
        : domain_(domain), problem_(problem), options_(options) {}

    GroundTask run();

private:
    void check_time() {
        if (options_.deadline && (++ticks_ & 255) == 0 &&
            std::chrono::steady_clock::now() > *options_.deadline)
            throw TimeUp{};
    }
    // "(move r1 a b)": the action with its parameters bound, for diagnostics.
    static std::string ground_name(const pddl::Action& action, const Binding& binding,
                                   const pddl::Problem& problem) {
        std::string out = "(" + action.name;
        for (std::size_t i = 0; i < action.parameter_count && i < binding.size(); ++i)
            out += " " + (binding[i].valid() ? problem.object(binding[i]).name : std::string("?"));
        return out + ")";
    }
    std::string ground_name(const pddl::Action& action, const Binding& binding) const {
        return ground_name(action, binding, problem_);
    }
    [[noreturn]] void fail(std::string code, const SourceSpan& span, std::string message) {
        Diagnostic d;
        d.code = std::move(code);
        d.span = span;
        d.message = std::move(message);
        throw DiagnosticError(std::move(d));
    }

    // set-up
    void classify_symbols();
    void build_metric();
    void mark_condition_functions(const pddl::Formulas& formulas, ConditionId id);
    void mark_expression_functions(const pddl::Formulas& formulas, ExpressionId id, std::vector<bool>& out);
    void build_type_table();
    void build_schemas();
    void collect_core(const pddl::Formulas& f, ConditionId id, Schema& schema);
    [[nodiscard]] bool has_type(ObjectId object, const pddl::Variable& variable) const;
    [[nodiscard]] std::vector<ObjectId> objects_of(const pddl::Variable& variable) const;
    // Calls body() once per assignment of typed objects to the quantified variables `bound`.
    template <class Body>
    void for_each_binding(const std::vector<pddl::VariableId>& bound,
                          const std::vector<pddl::Variable>& variables, Binding& binding, Body&& body,
                          std::size_t i = 0) {
        if (i == bound.size()) {
            body();
            return;
        }
        const std::size_t v = bound[i].index();
        for (ObjectId o : objects_of(variables[v])) {
            binding[v] = o;
            for_each_binding(bound, variables, binding, body, i + 1);
        }
        binding[v] = ObjectId();
    }

    // atoms and the join index
    std::uint32_t intern_atom(pddl::PredicateId predicate, const std::vector<ObjectId>& args, bool is_static);
    void make_available(std::uint32_t atom);
    [[nodiscard]] const std::vector<std::uint32_t>* candidates(const CoreAtom& atom, const Binding& b) const;

    // relaxed fixpoint
    void trigger(std::uint32_t atom);
    bool unify(const CoreAtom& core, std::uint32_t atom, const pddl::Action& action, Binding& binding,
               std::vector<std::size_t>& bound_here) const;
    void extend(const Schema& schema, std::vector<char>& used, Binding& binding, std::size_t left);
    void bind_free(const Schema& schema, Binding& binding, std::size_t parameter);
    void record(const Schema& schema, const Binding& binding, ActionPart part = ActionPart::whole);
    void record_halves(const Schema& schema, const Binding& binding);
    void decide_split(Schema& schema);
    [[nodiscard]] bool in_part(const std::vector<Term>& args, const Binding& binding) const;
    void close_split_schemas(GroundTask& task);
    void relaxed_effects(const pddl::Action& action, EffectId id, Binding& binding);
    [[nodiscard]] bool may_hold(const pddl::Formulas& f, ConditionId id, const Binding& b,
                                bool negated) const;
    [[nodiscard]] ObjectId resolve(const Term& term, const Binding& b) const {
        return term.is_variable() ? b[term.variable_id().index()] : term.object_id();
    }
    [[nodiscard]] std::vector<ObjectId> resolve_all(const std::vector<Term>& terms, const Binding& b) const;

    // final ground form
    Dnf dnf(const Scope& scope, ConditionId id, Binding& binding, bool negated);
    Dnf quantified_dnf(const Scope& scope, ConditionId id, Binding& binding, bool negated);
    const std::vector<std::uint32_t>& free_variables(const pddl::Formulas& f, ConditionId id);
    void collect_free(const pddl::Formulas& f, ConditionId id, std::vector<std::uint32_t>& bound,
                      std::vector<std::uint32_t>& out) const;
    void collect_free(const pddl::Formulas& f, ExpressionId id, const std::vector<std::uint32_t>& bound,
                      std::vector<std::uint32_t>& out) const;
    Dnf product(const Dnf& a, const Dnf& b);
    void limit(const Dnf& d, const SourceSpan& span);
    ExprStatus linear(const Scope& scope, ExpressionId id, const Binding& b, Linear& out);
    void finish_instance(const Instance& instance, GroundTask& task);
    void ground_effects(const pddl::Action& action, EffectId id, Binding& binding, const Clause* context,
                        GroundAction& out, bool& valid, std::map<std::string, double>* cost_deltas);
    NumericVarId numeric_var(pddl::FunctionId function, const std::vector<ObjectId>& args);
    static LinearExpression to_expression(const Linear& l);

    const pddl::Domain& domain_;
    const pddl::Problem& problem_;
    const GroundingOptions& options_;
    std::uint64_t ticks_ = 0;

    std::vector<bool> static_predicate_;
    std::vector<bool> promoted_predicate_;  // static in the domain, ground as fluents (options)
    std::vector<bool> static_function_;
    std::vector<bool> relevant_function_;
    std::vector<char> is_of_type_;  // [type * objects + object]
    std::size_t object_count_ = 0;
    std::vector<std::vector<ObjectId>> objects_of_type_;
    std::vector<Schema> schemas_;
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>>
        triggers_;  // predicate -> (schema, atom)

    std::vector<pddl::GroundAtom> atoms_;
    std::vector<bool> atom_static_;
    std::vector<std::int64_t> atom_fact_;  // fact index for fluent atoms
    std::unordered_map<std::string, std::uint32_t> atom_ids_;
    std::vector<std::vector<std::uint32_t>> by_predicate_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> by_argument_;
    std::deque<std::uint32_t> queue_;
    std::vector<GroundFact> fact_table_;

    // Quantified sub-conditions in ground form, by (formulas, node, polarity, values of the node's
    // free variables): a quantifier over all patients in every move is expanded once, not once per
    // ground action (quantified_dnf).
    std::unordered_map<std::string, Dnf> dnf_memo_;
    std::map<std::pair<const pddl::Formulas*, std::uint32_t>, std::vector<std::uint32_t>> free_memo_;

    std::unordered_set<std::string> instance_keys_;
    std::vector<char> second_halves_recorded_;       // per schema
    ActionPart grounding_part_ = ActionPart::whole;  // of the instance being finished
    std::vector<Instance> instances_;
    std::vector<std::size_t> pending_;

    std::unordered_map<std::string, double> init_values_;
    std::unordered_map<std::string, NumericVarId> numeric_ids_;
    std::vector<NumericVariable> numeric_vars_;
    std::map<std::string, double> metric_coefficients_;
    bool metric_usable_ = false;
    double time_coefficient_ = 0.0;  // of (total-time) in the metric (minimize; negated for maximize)
    SourceSpan cost_span_;           // first effect on a metric fluent of the action being finished
};

// ---------------------------------------------------------------- set-up

void Grounder::mark_expression_functions(const pddl::Formulas& f, ExpressionId id, std::vector<bool>& out) {
    if (!id.valid()) return;
    const pddl::ExpressionNode& node = f.at(id);
    if (node.kind == ExpressionKind::fluent) out[node.function.index()] = true;
    for (ExpressionId child : node.children) mark_expression_functions(f, child, out);
}

void Grounder::mark_condition_functions(const pddl::Formulas& f, ConditionId id) {
    if (!id.valid()) return;
    const pddl::ConditionNode& node = f.at(id);
    if (node.kind == ConditionKind::compare) {
        mark_expression_functions(f, node.lhs, relevant_function_);
        mark_expression_functions(f, node.rhs, relevant_function_);
    }
    for (ConditionId child : node.children) mark_condition_functions(f, child);
}

void Grounder::classify_symbols() {
    static_predicate_.assign(domain_.predicates.size(), true);
    static_function_.assign(domain_.functions.size(), true);
    relevant_function_.assign(domain_.functions.size(), false);
    for (const pddl::EffectNode& e : domain_.formulas.effects) {
        if (e.kind == EffectKind::add || e.kind == EffectKind::del)
            static_predicate_[e.predicate.index()] = false;
        if (e.kind >= EffectKind::assign) static_function_[e.function.index()] = false;
    }
    promoted_predicate_.assign(domain_.predicates.size(), false);
    for (pddl::PredicateId p : options_.fluent_predicates) {
        if (p.index() >= static_predicate_.size() || !static_predicate_[p.index()]) continue;
        static_predicate_[p.index()] = false;
        promoted_predicate_[p.index()] = true;
    }
    // Relevant: appears in a condition, or feeds a relevant variable (fixpoint).
    for (const pddl::Action& a : domain_.actions) mark_condition_functions(domain_.formulas, a.precondition);
    for (const pddl::EffectNode& e : domain_.formulas.effects)
        if (e.kind == EffectKind::when) mark_condition_functions(domain_.formulas, e.condition);
    mark_condition_functions(problem_.formulas, problem_.goal);
    for (bool changed = true; changed;) {
        changed = false;
        for (const pddl::EffectNode& e : domain_.formulas.effects) {
            if (e.kind < EffectKind::assign || !relevant_function_[e.function.index()]) continue;
            std::vector<bool> used(domain_.functions.size(), false);
            mark_expression_functions(domain_.formulas, e.value, used);
            for (std::size_t i = 0; i < used.size(); ++i)
                if (used[i] && !relevant_function_[i]) relevant_function_[i] = changed = true;
        }
    }
    for (std::size_t i = 0; i < relevant_function_.size(); ++i)
        if (static_function_[i]) relevant_function_[i] = false;
    for (const pddl::FluentValue& v : problem_.init_fluents)
        init_values_[symbol_key(v.function.value(), v.args)] = v.value;
}

void Grounder::build_type_table() {
    object_count_ = problem_.objects.size();
    const std::size_t types = domain_.types.size();
    is_of_type_.assign(types * object_count_, 0);
    objects_of_type_.assign(types, {});
    for (std::size_t t = 0; t < types; ++t)
        for (std::size_t o = 0; o < object_count_; ++o) {
            bool match = t == 0;  // everything is an object
            for (pddl::TypeId ot : problem_.objects[o].types)
                if (domain_.is_subtype(ot, pddl::TypeId(t))) match = true;
            if (match) {
                is_of_type_[t * object_count_ + o] = 1;
                objects_of_type_[t].push_back(ObjectId(o));
            }
        }
}

bool Grounder::has_type(ObjectId object, const pddl::Variable& variable) const {
    if (variable.types.empty()) return true;
    for (pddl::TypeId t : variable.types)
        if (is_of_type_[t.index() * object_count_ + object.index()]) return true;
    return false;
}

std::vector<ObjectId> Grounder::objects_of(const pddl::Variable& variable) const {
    if (variable.types.empty()) return objects_of_type_[0];
    if (variable.types.size() == 1) return objects_of_type_[variable.types[0].index()];
    std::vector<ObjectId> out;
    for (std::size_t o = 0; o < object_count_; ++o)
        if (has_type(ObjectId(o), variable)) out.push_back(ObjectId(o));
    return out;
}

void Grounder::collect_core(const pddl::Formulas& f, ConditionId id, Schema& schema) {
    if (!id.valid()) return;
    const pddl::ConditionNode& node = f.at(id);
    const pddl::Action& action = domain_.action(schema.id);
    auto is_parameter = [&](const Term& t) {
        return !t.is_variable() || t.variable_id().index() < action.parameter_count;
    };
    if (node.kind == ConditionKind::conjunction) {
        for (ConditionId child : node.children) collect_core(f, child, schema);
    } else if (node.kind == ConditionKind::atom) {
        if (!std::all_of(node.args.begin(), node.args.end(), is_parameter)) return;
        CoreAtom atom{node.predicate, node.args, static_predicate_[node.predicate.index()]};
        if (!atom.is_static) schema.has_fluent_atom = true;
        schema.atoms.push_back(std::move(atom));
    } else if (node.kind == ConditionKind::equality) {
        if (is_parameter(node.args[0]) && is_parameter(node.args[1]))
            schema.constraints.push_back({node.args[0], node.args[1], true});
    } else if (node.kind == ConditionKind::negation) {
        const pddl::ConditionNode& inner = f.at(node.children[0]);
        if (inner.kind == ConditionKind::equality && is_parameter(inner.args[0]) &&
            is_parameter(inner.args[1]))
            schema.constraints.push_back({inner.args[0], inner.args[1], false});
    }
}

void Grounder::build_schemas() {
    triggers_.assign(domain_.predicates.size(), {});
    for (std::size_t a = 0; a < domain_.actions.size(); ++a) {
        Schema schema;
        schema.id = pddl::ActionId(a);
        collect_core(domain_.formulas, domain_.actions[a].precondition, schema);
        decide_split(schema);
        for (std::size_t i = 0; i < schema.atoms.size(); ++i)
            if (!schema.atoms[i].is_static)
                triggers_[schema.atoms[i].predicate.index()].emplace_back(static_cast<std::uint32_t>(a),
                                                                          static_cast<std::uint32_t>(i));
        schemas_.push_back(std::move(schema));
    }
}

// ---------------------------------------------------------------- atoms

std::uint32_t Grounder::intern_atom(pddl::PredicateId predicate, const std::vector<ObjectId>& args,
                                    bool is_static) {
    std::string key = symbol_key(predicate.value(), args);
    auto [it, inserted] = atom_ids_.try_emplace(std::move(key), static_cast<std::uint32_t>(atoms_.size()));
    if (!inserted) return it->second;
    atoms_.push_back(pddl::GroundAtom{predicate, args, {}});
    atom_static_.push_back(is_static);
    if (is_static) {
        atom_fact_.push_back(-1);
        make_available(it->second);
    } else {
        atom_fact_.push_back(static_cast<std::int64_t>(fact_table_.size()));
        fact_table_.push_back(GroundFact{predicate, args});
        queue_.push_back(it->second);
    }
    return it->second;
}

static std::uint64_t argument_key(std::uint32_t predicate, std::size_t position, std::uint32_t object) {
    return (static_cast<std::uint64_t>(predicate) << 40) | (static_cast<std::uint64_t>(position) << 32) |
           object;
}

void Grounder::make_available(std::uint32_t atom) {
    const pddl::GroundAtom& a = atoms_[atom];
    if (by_predicate_.size() <= a.predicate.index()) by_predicate_.resize(domain_.predicates.size());
    by_predicate_[a.predicate.index()].push_back(atom);
    for (std::size_t i = 0; i < a.args.size(); ++i)
        by_argument_[argument_key(a.predicate.value(), i, a.args[i].value())].push_back(atom);
}

const std::vector<std::uint32_t>* Grounder::candidates(const CoreAtom& atom, const Binding& b) const {
    static const std::vector<std::uint32_t> NONE;
    const std::vector<std::uint32_t>* best = &by_predicate_[atom.predicate.index()];
    for (std::size_t i = 0; i < atom.args.size(); ++i) {
        const ObjectId o = resolve(atom.args[i], b);
        if (!o.valid()) continue;
        auto it = by_argument_.find(argument_key(atom.predicate.value(), i, o.value()));
        if (it == by_argument_.end()) return &NONE;
        if (it->second.size() < best->size()) best = &it->second;
    }
    return best;
}

std::vector<ObjectId> Grounder::resolve_all(const std::vector<Term>& terms, const Binding& b) const {
    std::vector<ObjectId> out;
    out.reserve(terms.size());
    for (const Term& t : terms) out.push_back(resolve(t, b));
    return out;
}

// ---------------------------------------------------------------- relaxed fixpoint

// Binds the core atom's variables to `atom`'s objects (type-checked); records
// the newly bound variables in `bound_here`. False if they do not match.
bool Grounder::unify(const CoreAtom& core, std::uint32_t atom, const pddl::Action& action, Binding& binding,
                     std::vector<std::size_t>& bound_here) const {
    for (std::size_t i = 0; i < core.args.size(); ++i) {
        const ObjectId value = atoms_[atom].args[i];
        const Term& t = core.args[i];
        if (!t.is_variable()) {
            if (t.object_id() != value) return false;
            continue;
        }
        ObjectId& slot = binding[t.variable_id().index()];
        if (slot.valid()) {
            if (slot != value) return false;
        } else if (has_type(value, action.variable(t.variable_id()))) {
            slot = value;
            bound_here.push_back(t.variable_id().index());
        } else {
            return false;
        }
    }
    return true;
}

void Grounder::extend(const Schema& schema, std::vector<char>& used, Binding& binding, std::size_t left) {
    check_time();
    if (left == 0) {
        bind_free(schema, binding, 0);
        return;
    }
    std::size_t best = schema.atoms.size();
    const std::vector<std::uint32_t>* best_list = nullptr;
    for (std::size_t i = 0; i < schema.atoms.size(); ++i) {
        if (used[i]) continue;
        const std::vector<std::uint32_t>* list = candidates(schema.atoms[i], binding);
        if (best_list == nullptr || list->size() < best_list->size()) {
            best = i;
            best_list = list;
        }
    }
    if (best_list->empty()) return;
    const CoreAtom& core = schema.atoms[best];
    const pddl::Action& action = domain_.action(schema.id);
    used[best] = 1;
    std::vector<std::size_t> bound_here;
    // Index by position: the list is not modified while we iterate (atoms become
    // available only when popped from the queue, never during a join).
    for (std::size_t k = 0; k < best_list->size(); ++k) {
        const std::uint32_t atom = (*best_list)[k];
        bound_here.clear();
        const bool ok = unify(core, atom, action, binding, bound_here);
        if (ok) extend(schema, used, binding, left - 1);
        for (std::size_t v : bound_here) binding[v] = ObjectId();
    }
    used[best] = 0;
}

void Grounder::bind_free(const Schema& schema, Binding& binding, std::size_t parameter) {
    const pddl::Action& action = domain_.action(schema.id);
    if (parameter == action.parameter_count) {
        for (const Constraint& c : schema.constraints)
            if ((resolve(c.a, binding) == resolve(c.b, binding)) != c.equal) return;
        if (schema.split)
            record_halves(schema, binding);
        else
            record(schema, binding);
        return;
    }
    if (binding[parameter].valid() || (schema.split && schema.free_parameter[parameter])) {
        bind_free(schema, binding, parameter + 1);
        return;
    }
    for (ObjectId o : objects_of(action.variables[parameter])) {
        binding[parameter] = o;
        bind_free(schema, binding, parameter + 1);
    }
    binding[parameter] = ObjectId();
}

void Grounder::record(const Schema& schema, const Binding& binding, ActionPart part) {
    const pddl::Action& action = domain_.action(schema.id);
    std::vector<ObjectId> args(binding.begin(),
                               binding.begin() + static_cast<std::ptrdiff_t>(action.parameter_count));
    std::string key = symbol_key(schema.id.value(), args);
    key.push_back(static_cast<char>(part));
    if (!instance_keys_.insert(std::move(key)).second) return;
    // A second half has no precondition of its own (its first half has it).
    if (part != ActionPart::second_half && !may_hold(domain_.formulas, action.precondition, binding, false))
        return;
    pending_.push_back(instances_.size());
    instances_.push_back(Instance{schema.id.value(), std::move(args), part});
}

// The first half for this binding of the precondition's parameters; the second halves (one per
// binding of the free parameters) once per schema, when its first first half is reached.
void Grounder::record_halves(const Schema& schema, const Binding& binding) {
    record(schema, binding, ActionPart::first_half);
    if (second_halves_recorded_[schema.id.index()]) return;
    second_halves_recorded_[schema.id.index()] = 1;
    const pddl::Action& action = domain_.action(schema.id);
    std::vector<pddl::VariableId> free;
    for (std::size_t i = 0; i < action.parameter_count; ++i)
        if (schema.free_parameter[i]) free.emplace_back(i);
    Binding second(action.variables.size());
    for_each_binding(free, action.variables, second,
                     [&] { record(schema, second, ActionPart::second_half); });
}

// Halves pay off when a schema's precondition leaves parameters unread and its effects split
// into literals over those (second half) and literals over the others (first half), without a
// first-half add that a second-half delete could undo (PDDL applies deletes before adds).
void Grounder::decide_split(Schema& schema) {
    if (options_.split_free_parameters == 0) return;
    const pddl::Action& action = domain_.action(schema.id);
    const std::size_t n = action.parameter_count;
    std::vector<char> read(n, 0);
    for (std::uint32_t v : free_variables(domain_.formulas, action.precondition))
        if (v < n) read[v] = 1;
    if (std::count(read.begin(), read.end(), 1) == 0 || std::count(read.begin(), read.end(), 0) == 0) return;
    std::vector<EffectId> todo{action.effect};
    bool first_adds = false;
    bool second_deletes = false;
    while (!todo.empty()) {  // conjunctions of literals only (no forall, when or numeric effect)
        const EffectId id = todo.back();
        todo.pop_back();
        if (!id.valid()) continue;
        const pddl::EffectNode& node = domain_.formulas.at(id);
        if (node.kind == EffectKind::conjunction) {
            todo.insert(todo.end(), node.children.begin(), node.children.end());
            continue;
        }
        if (node.kind != EffectKind::add && node.kind != EffectKind::del) return;
        bool reads = false;
        bool frees = false;
        for (const Term& t : node.args) {
            if (!t.is_variable()) continue;
            if (t.variable_id().index() >= n) return;
            (read[t.variable_id().index()] ? reads : frees) = true;
        }
        if (reads && frees) return;
        if (!frees && node.kind == EffectKind::add) first_adds = true;
        if (frees && node.kind == EffectKind::del) second_deletes = true;
    }
    if (first_adds && second_deletes) return;
    double pairs = 1.0;
    for (std::size_t i = 0; i < n; ++i)
        if (!read[i]) pairs *= static_cast<double>(objects_of(action.variables[i]).size());
    if (pairs < static_cast<double>(options_.split_free_parameters)) return;
    schema.split = true;
    schema.free_parameter.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) schema.free_parameter[i] = read[i] ? 0 : 1;
}

// Whether an effect literal belongs to the half being ground: its variables are bound there;
// a literal without variables goes to the first half.
bool Grounder::in_part(const std::vector<Term>& args, const Binding& binding) const {
    if (grounding_part_ == ActionPart::whole) return true;
    bool has_variable = false;
    for (const Term& t : args) {
        if (!t.is_variable()) continue;
        has_variable = true;
        if (!binding[t.variable_id().index()].valid()) return false;
    }
    return has_variable || grounding_part_ == ActionPart::first_half;
}

// Conservative test: false only if the formula is certainly false in every
// reachable state (static atoms, equality). Fluent atoms count as possible.
bool Grounder::may_hold(const pddl::Formulas& f, ConditionId id, const Binding& b, bool negated) const {
    if (!id.valid()) return true;
    const pddl::ConditionNode& node = f.at(id);
    switch (node.kind) {
        case ConditionKind::truth: return !negated;
        case ConditionKind::atom: {
            if (!static_predicate_[node.predicate.index()]) return true;
            std::vector<ObjectId> args;
            for (const Term& t : node.args) {
                const ObjectId o = resolve(t, b);
                if (!o.valid()) return true;  // quantified variable: unknown here
                args.push_back(o);
            }
            const bool value = atom_ids_.count(symbol_key(node.predicate.value(), args)) != 0;
            return value != negated;
        }
        case ConditionKind::equality: {
            const ObjectId x = resolve(node.args[0], b);
            const ObjectId y = resolve(node.args[1], b);
            if (!x.valid() || !y.valid()) return true;
            return (x == y) != negated;
        }
        case ConditionKind::negation: return may_hold(f, node.children[0], b, !negated);
        case ConditionKind::conjunction:
        case ConditionKind::disjunction: {
            const bool all = (node.kind == ConditionKind::conjunction) != negated;
            for (ConditionId child : node.children) {
                const bool v = may_hold(f, child, b, negated);
                if (all && !v) return false;
                if (!all && v) return true;
            }
            return all;
        }
        default: return true;
    }
}

void Grounder::relaxed_effects(const pddl::Action& action, EffectId id, Binding& binding) {
    if (!id.valid()) return;
    const pddl::EffectNode& node = domain_.formulas.at(id);
    switch (node.kind) {
        case EffectKind::conjunction:
            for (EffectId child : node.children) relaxed_effects(action, child, binding);
            break;
        case EffectKind::add: {
            std::vector<ObjectId> args = resolve_all(node.args, binding);
            // A half binds only its own parameters: the other half's literals are not its own.
            if (std::all_of(args.begin(), args.end(), [](ObjectId o) { return o.valid(); }))
                intern_atom(node.predicate, args, false);
            break;
        }
        case EffectKind::forall: {
            // Expand one bound variable at a time.
            for_each_binding(node.bound, action.variables, binding,
                             [&] { relaxed_effects(action, node.children[0], binding); });
            break;
        }
        case EffectKind::when:
            if (may_hold(domain_.formulas, node.condition, binding, false))
                relaxed_effects(action, node.children[0], binding);
            break;
        default: break;
    }
}

void Grounder::trigger(std::uint32_t atom) {
    const pddl::PredicateId predicate = atoms_[atom].predicate;
    for (const auto& [s, i] : triggers_[predicate.index()]) {
        const Schema& schema = schemas_[s];
        const pddl::Action& action = domain_.action(schema.id);
        Binding binding(action.variables.size());
        std::vector<std::size_t> bound;
        const bool ok = unify(schema.atoms[i], atom, action, binding, bound);
        if (!ok) continue;
        std::vector<char> used(schema.atoms.size(), 0);
        used[i] = 1;
        extend(schema, used, binding, schema.atoms.size() - 1);
    }
}

// ---------------------------------------------------------------- ground form

// A resource guard only: conditions that would exceed GroundingOptions::max_dnf_before_axioms are
// compiled to derived predicates first (condition_axioms.h), so they stay below it.
void Grounder::limit(const Dnf& d, const SourceSpan& span) {
    if (d.size() > options_.max_dnf_alternatives)
        fail("planner.dnf-too-large", span,
             "condition has more than " + std::to_string(options_.max_dnf_alternatives) +
                 " alternatives in disjunctive normal form although its larger parts became derived "
                 "predicates (raise GroundingOptions::max_dnf_alternatives)");
}

// A disjunction with a true alternative is true (static atoms fold to it): one empty clause.
static bool has_empty_clause(const Dnf& d) {
    return std::any_of(d.begin(), d.end(), [](const Clause& c) {
        return c.positive.empty() && c.negative.empty() && c.numeric.empty();
    });
}

Dnf Grounder::product(const Dnf& a, const Dnf& b) {
    Dnf out;
    for (const Clause& x : a)
        for (const Clause& y : b) {
            Clause c = x;
            c.positive.insert(c.positive.end(), y.positive.begin(), y.positive.end());
            c.negative.insert(c.negative.end(), y.negative.begin(), y.negative.end());
            c.numeric.insert(c.numeric.end(), y.numeric.begin(), y.numeric.end());
            bool contradiction = false;
            for (FactId p : c.positive)
                if (std::find(c.negative.begin(), c.negative.end(), p) != c.negative.end())
                    contradiction = true;
            if (!contradiction) out.push_back(std::move(c));
        }
    return out;
}

static pddl::Comparator negate(pddl::Comparator c) {
    switch (c) {
        case pddl::Comparator::less: return pddl::Comparator::greater_equal;
        case pddl::Comparator::less_equal: return pddl::Comparator::greater;
        case pddl::Comparator::greater_equal: return pddl::Comparator::less;
        case pddl::Comparator::greater: return pddl::Comparator::less_equal;
        case pddl::Comparator::equal: return pddl::Comparator::equal;  // handled by the caller
    }
    return c;
}

Dnf Grounder::dnf(const Scope& scope, ConditionId id, Binding& binding, bool negated) {
    const Dnf TRUE{Clause{}};
    const Dnf FALSE{};
    if (!id.valid()) return negated ? FALSE : TRUE;
    const pddl::ConditionNode& node = scope.formulas->at(id);
    switch (node.kind) {
        case ConditionKind::truth: return negated ? FALSE : TRUE;
        case ConditionKind::atom: {
            const std::vector<ObjectId> args = resolve_all(node.args, binding);
            const std::string key = symbol_key(node.predicate.value(), args);
            auto it = atom_ids_.find(key);
            if (it == atom_ids_.end()) return negated ? TRUE : FALSE;  // unreachable or false static
            if (atom_static_[it->second]) return negated ? FALSE : TRUE;
            Clause c;
            (negated ? c.negative : c.positive)
                .push_back(FactId(static_cast<std::size_t>(atom_fact_[it->second])));
            return Dnf{std::move(c)};
        }
        case ConditionKind::equality:
            return ((resolve(node.args[0], binding) == resolve(node.args[1], binding)) != negated) ? TRUE
                                                                                                   : FALSE;
        case ConditionKind::compare: {
            Linear l;
            Linear r;
            const ExprStatus sl = linear(scope, node.lhs, binding, l);
            const ExprStatus sr = linear(scope, node.rhs, binding, r);
            if (sl == ExprStatus::nonlinear || sr == ExprStatus::nonlinear)
                fail("planner.nonlinear-expression", node.span,
                     "numeric condition is not linear in the changing fluents");
            if (sl != ExprStatus::ok || sr != ExprStatus::ok) return FALSE;  // undefined fluent
            Linear d = l;
            d.constant -= r.constant;
            for (const auto& [v, c] : r.terms) d.terms[v] -= c;
            for (auto it = d.terms.begin(); it != d.terms.end();)
                it = std::fabs(it->second) < 1e-12 ? d.terms.erase(it) : std::next(it);
            std::vector<NumericCondition> conditions;
            if (negated && node.comparator == pddl::Comparator::equal) {
                conditions.push_back({to_expression(d), pddl::Comparator::less});
                conditions.push_back({to_expression(d), pddl::Comparator::greater});
            } else {
                conditions.push_back({to_expression(d), negated ? negate(node.comparator) : node.comparator});
            }
            Dnf out;
            for (NumericCondition& c : conditions) {
                if (c.expression.is_constant()) {
                    if (holds(c, {})) return TRUE;
                    continue;
                }
                Clause clause;
                clause.numeric.push_back(std::move(c));
                out.push_back(std::move(clause));
            }
            return out;
        }
        case ConditionKind::negation: return dnf(scope, node.children[0], binding, !negated);
        case ConditionKind::implication: {
            // a -> b  ==  (not a) or b
            if (!negated) {
                Dnf out = dnf(scope, node.children[0], binding, true);
                Dnf b = dnf(scope, node.children[1], binding, false);
                out.insert(out.end(), b.begin(), b.end());
                if (has_empty_clause(out)) return TRUE;
                limit(out, node.span);
                return out;
            }
            return product(dnf(scope, node.children[0], binding, false),
                           dnf(scope, node.children[1], binding, true));
        }
        case ConditionKind::conjunction:
        case ConditionKind::disjunction: {
            const bool is_and = (node.kind == ConditionKind::conjunction) != negated;
            Dnf out = is_and ? TRUE : FALSE;
            for (ConditionId child : node.children) {
                Dnf d = dnf(scope, child, binding, negated);
                if (is_and) {
                    out = product(out, d);
                    if (out.empty()) return out;
                } else {
                    if (has_empty_clause(d)) return TRUE;
                    out.insert(out.end(), d.begin(), d.end());
                }
                limit(out, node.span);
            }
            return out;
        }
        case ConditionKind::exists:
        case ConditionKind::forall: return quantified_dnf(scope, id, binding, negated);
    }
    return FALSE;
}

// Variables of a sub-condition that are not bound inside it (sorted, unique): its ground form
// depends on their values only.
static void add_free_terms(const std::vector<Term>& terms, const std::vector<std::uint32_t>& bound,
                           std::vector<std::uint32_t>& out) {
    for (const Term& t : terms)
        if (t.is_variable() && std::find(bound.begin(), bound.end(), t.variable_id().value()) == bound.end())
            out.push_back(t.variable_id().value());
}

void Grounder::collect_free(const pddl::Formulas& f, ExpressionId id, const std::vector<std::uint32_t>& bound,
                            std::vector<std::uint32_t>& out) const {
    if (!id.valid()) return;
    const pddl::ExpressionNode& node = f.at(id);
    add_free_terms(node.args, bound, out);
    for (ExpressionId child : node.children) collect_free(f, child, bound, out);
}

void Grounder::collect_free(const pddl::Formulas& f, ConditionId id, std::vector<std::uint32_t>& bound,
                            std::vector<std::uint32_t>& out) const {
    if (!id.valid()) return;
    const pddl::ConditionNode& node = f.at(id);
    add_free_terms(node.args, bound, out);
    collect_free(f, node.lhs, bound, out);
    collect_free(f, node.rhs, bound, out);
    const std::size_t depth = bound.size();
    for (pddl::VariableId v : node.bound) bound.push_back(v.value());
    for (ConditionId child : node.children) collect_free(f, child, bound, out);
    bound.resize(depth);
}

const std::vector<std::uint32_t>& Grounder::free_variables(const pddl::Formulas& f, ConditionId id) {
    auto [it, inserted] = free_memo_.try_emplace({&f, id.value()});
    if (inserted) {
        std::vector<std::uint32_t> bound;
        collect_free(f, id, bound, it->second);
        std::sort(it->second.begin(), it->second.end());
        it->second.erase(std::unique(it->second.begin(), it->second.end()), it->second.end());
    }
    return it->second;
}

// forall / exists, expanded over the typed objects; memoised by the values of the free variables
// (conditions are nested at most ConditionAxiomOptions' depth, checked before grounding).
Dnf Grounder::quantified_dnf(const Scope& scope, ConditionId id, Binding& binding, bool negated) {
    constexpr std::size_t MEMO_ENTRIES = 1u << 16;  // bounded: beyond it, later keys are not kept
    const std::vector<std::uint32_t>& free = free_variables(*scope.formulas, id);
    std::string key(sizeof(const pddl::Formulas*) + 4 * (free.size() + 2), '\0');
    const pddl::Formulas* formulas = scope.formulas;
    const std::uint32_t head[2] = {id.value(), negated ? 1u : 0u};
    std::memcpy(key.data(), &formulas, sizeof formulas);
    std::memcpy(key.data() + sizeof formulas, head, sizeof head);
    for (std::size_t i = 0; i < free.size(); ++i) {
        const std::uint32_t value = binding[free[i]].value();
        std::memcpy(key.data() + sizeof formulas + 4 * (i + 2), &value, 4);
    }
    if (auto it = dnf_memo_.find(key); it != dnf_memo_.end()) return it->second;
    const pddl::ConditionNode& node = scope.formulas->at(id);
    const bool is_and = (node.kind == ConditionKind::forall) != negated;
    Dnf out;
    if (is_and) out.emplace_back();  // true
    bool is_true = false;
    for_each_binding(node.bound, *scope.variables, binding, [&] {
        if ((is_and && out.empty()) || is_true) return;  // already decided
        Dnf d = dnf(scope, node.children[0], binding, negated);
        if (is_and) {
            out = product(out, d);
        } else if (has_empty_clause(d)) {
            is_true = true;
        } else {
            out.insert(out.end(), d.begin(), d.end());
        }
        limit(out, node.span);
    });
    if (is_true) out.assign(1, Clause{});
    if (dnf_memo_.size() < MEMO_ENTRIES) dnf_memo_.emplace(std::move(key), out);
    return out;
}

NumericVarId Grounder::numeric_var(pddl::FunctionId function, const std::vector<ObjectId>& args) {
    std::string key = symbol_key(function.value(), args);
    auto [it, inserted] = numeric_ids_.try_emplace(std::move(key), NumericVarId(numeric_vars_.size()));
    if (inserted) numeric_vars_.push_back(NumericVariable{function, args});
    return it->second;
}

ExprStatus Grounder::linear(const Scope& scope, ExpressionId id, const Binding& b, Linear& out) {
    out = Linear{};
    const pddl::ExpressionNode& node = scope.formulas->at(id);
    auto worst = [](ExprStatus a, ExprStatus c) { return static_cast<int>(a) > static_cast<int>(c) ? a : c; };
    switch (node.kind) {
        case ExpressionKind::number: out.constant = node.value; return ExprStatus::ok;
        case ExpressionKind::total_time: return ExprStatus::irrelevant;
        case ExpressionKind::fluent: {
            const std::vector<ObjectId> args = resolve_all(node.args, b);
            if (static_function_[node.function.index()]) {
                auto it = init_values_.find(symbol_key(node.function.value(), args));
                if (it == init_values_.end()) return ExprStatus::undefined;
                out.constant = it->second;
                return ExprStatus::ok;
            }
            if (!relevant_function_[node.function.index()]) return ExprStatus::irrelevant;
            out.terms[numeric_var(node.function, args).value()] = 1.0;
            return ExprStatus::ok;
        }
        case ExpressionKind::add:
        case ExpressionKind::subtract:
        case ExpressionKind::negate: {
            ExprStatus status = ExprStatus::ok;
            for (std::size_t i = 0; i < node.children.size(); ++i) {
                Linear c;
                status = worst(status, linear(scope, node.children[i], b, c));
                const double sign =
                    (node.kind == ExpressionKind::negate || (node.kind == ExpressionKind::subtract && i > 0))
                        ? -1.0
                        : 1.0;
                out.constant += sign * c.constant;
                for (const auto& [v, k] : c.terms) out.terms[v] += sign * k;
            }
            return status;
        }
        case ExpressionKind::multiply: {
            out.constant = 1.0;
            ExprStatus status = ExprStatus::ok;
            for (ExpressionId child : node.children) {
                Linear c;
                status = worst(status, linear(scope, child, b, c));
                if (status != ExprStatus::ok) return status;
                if (!out.is_constant() && !c.is_constant()) return ExprStatus::nonlinear;
                if (c.is_constant()) {
                    for (auto& [v, k] : out.terms) k *= c.constant;
                    out.constant *= c.constant;
                } else {
                    const double s = out.constant;
                    out = c;
                    out.constant *= s;
                    for (auto& [v, k] : out.terms) k *= s;
                }
            }
            return status;
        }
        case ExpressionKind::divide: {
            Linear d;
            ExprStatus status =
                worst(linear(scope, node.children[0], b, out), linear(scope, node.children[1], b, d));
            if (status != ExprStatus::ok) return status;
            if (!d.is_constant()) return ExprStatus::nonlinear;
            if (d.constant == 0.0) return ExprStatus::undefined;
            out.constant /= d.constant;
            for (auto& [v, k] : out.terms) k /= d.constant;
            return status;
        }
    }
    return ExprStatus::undefined;
}

LinearExpression Grounder::to_expression(const Linear& l) {
    LinearExpression e;
    e.constant = l.constant;
    for (const auto& [v, k] : l.terms)
        if (k != 0.0) e.terms.emplace_back(NumericVarId(v), k);
    return e;
}

void Grounder::ground_effects(const pddl::Action& action, EffectId id, Binding& binding,
                              const Clause* context, GroundAction& out, bool& valid,
                              std::map<std::string, double>* cost_deltas) {
    if (!id.valid()) return;
    const pddl::EffectNode& node = domain_.formulas.at(id);
    const Scope scope{&domain_.formulas, &action.variables};
    auto target = [&]() -> ConditionalEffect* {
        if (context == nullptr) return nullptr;
        if (out.conditional.empty() || out.conditional.back().condition.positive != context->positive ||
            out.conditional.back().condition.negative != context->negative ||
            out.conditional.back().condition.numeric.size() != context->numeric.size()) {
            ConditionalEffect e;
            e.condition.positive = context->positive;
            e.condition.negative = context->negative;
            e.condition.numeric = context->numeric;
            out.conditional.push_back(std::move(e));
        }
        return &out.conditional.back();
    };
    switch (node.kind) {
        case EffectKind::conjunction:
            for (EffectId child : node.children)
                ground_effects(action, child, binding, context, out, valid, cost_deltas);
            break;
        case EffectKind::add:
        case EffectKind::del: {
            if (!in_part(node.args, binding)) break;
            auto it = atom_ids_.find(symbol_key(node.predicate.value(), resolve_all(node.args, binding)));
            if (it == atom_ids_.end() || atom_static_[it->second]) break;  // deleting an unreachable fact
            const FactId f(static_cast<std::size_t>(atom_fact_[it->second]));
            ConditionalEffect* c = target();
            if (node.kind == EffectKind::add)
                (c ? c->add : out.add).push_back(f);
            else
                (c ? c->del : out.del).push_back(f);
            break;
        }
        case EffectKind::forall: {
            for_each_binding(node.bound, action.variables, binding, [&] {
                ground_effects(action, node.children[0], binding, context, out, valid, cost_deltas);
            });
            break;
        }
        case EffectKind::when: {
            const Dnf d = dnf(scope, node.condition, binding, false);
            for (const Clause& clause : d) {
                Clause merged = clause;
                if (context != nullptr) {
                    Dnf both = product(Dnf{*context}, Dnf{clause});
                    if (both.empty()) continue;  // contradicts the enclosing condition
                    merged = std::move(both[0]);
                }
                if (merged.positive.empty() && merged.negative.empty() && merged.numeric.empty())
                    ground_effects(action, node.children[0], binding, nullptr, out, valid, cost_deltas);
                else
                    ground_effects(action, node.children[0], binding, &merged, out, valid, cost_deltas);
            }
            break;
        }
        default: {  // numeric effects
            const std::vector<ObjectId> args = resolve_all(node.args, binding);
            const std::string key = symbol_key(node.function.value(), args);
            Linear value;
            const ExprStatus status = linear(scope, node.value, binding, value);
            if (cost_deltas != nullptr && metric_coefficients_.count(key) != 0) {
                // The metric becomes action costs: every change of a metric fluent must be a fixed
                // amount per ground action. Anything else is refused here, never approximated.
                const std::string what = "effect on the metric fluent '" +
                                         domain_.function(node.function).name + "' in action " +
                                         ground_name(action, binding);
                if (context != nullptr)
                    fail("planner.unsupported-metric", node.span,
                         "conditional " + what + ": action costs must not depend on the state");
                if (node.kind != EffectKind::increase && node.kind != EffectKind::decrease)
                    fail("planner.unsupported-metric", node.span,
                         what + " is not 'increase' or 'decrease': action costs must be fixed amounts");
                if (status == ExprStatus::undefined) {
                    valid = false;  // a static fluent without a value: the action cannot be applied
                    break;
                }
                if (status != ExprStatus::ok || !value.is_constant())
                    fail("planner.unsupported-metric", node.span,
                         what +
                             " changes it by an amount that depends on the state (a fluent that actions "
                             "change): costs per state are not supported");
                (*cost_deltas)[key] += node.kind == EffectKind::increase ? value.constant : -value.constant;
                if (!cost_span_.line) cost_span_ = node.span;
            }
            if (!relevant_function_[node.function.index()]) break;
            if (status == ExprStatus::nonlinear)
                fail("planner.nonlinear-expression", node.span,
                     "numeric effect is not linear in the changing fluents");
            if (status != ExprStatus::ok) {
                valid = false;  // undefined value: the action cannot be applied
                break;
            }
            NumericEffect e;
            e.variable = numeric_var(node.function, args);
            e.value = to_expression(value);
            switch (node.kind) {
                case EffectKind::assign: e.kind = NumericEffectKind::assign; break;
                case EffectKind::increase: e.kind = NumericEffectKind::increase; break;
                case EffectKind::decrease: e.kind = NumericEffectKind::decrease; break;
                case EffectKind::scale_up: e.kind = NumericEffectKind::scale_up; break;
                default: e.kind = NumericEffectKind::scale_down; break;
            }
            if ((e.kind == NumericEffectKind::scale_up || e.kind == NumericEffectKind::scale_down) &&
                !e.value.is_constant())
                fail("planner.nonlinear-expression", node.span, "scaling by a changing fluent is not linear");
            ConditionalEffect* c = target();
            (c ? c->numeric : out.numeric).push_back(std::move(e));
            break;
        }
    }
}

static void sort_unique(std::vector<FactId>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
}

void Grounder::finish_instance(const Instance& instance, GroundTask& task) {
    const pddl::Action& action = domain_.actions[instance.schema];
    Binding binding(action.variables.size());
    std::copy(instance.args.begin(), instance.args.end(), binding.begin());
    const Scope scope{&domain_.formulas, &action.variables};
    grounding_part_ = instance.part;
    const Dnf pre = instance.part == ActionPart::second_half
                        ? Dnf{Clause{}}
                        : dnf(scope, action.precondition, binding, false);
    if (pre.empty()) return;
    GroundAction base;
    base.schema = pddl::ActionId(instance.schema);
    base.args = instance.args;
    base.part = instance.part;
    bool valid = true;
    std::map<std::string, double> deltas;
    cost_span_ = SourceSpan{};
    ground_effects(action, action.effect, binding, nullptr, base, valid, metric_usable_ ? &deltas : nullptr);
    if (!valid) return;
    if (metric_usable_) {
        double cost = time_coefficient_;
        for (const auto& [key, delta] : deltas) cost += metric_coefficients_[key] * delta;
        if (cost < 0.0) {
            std::ostringstream amount;
            amount << cost;
            fail("planner.negative-cost", cost_span_.line ? cost_span_ : action.span,
                 "action " + ground_name(action, binding) + " would cost " + amount.str() +
                     " under the metric (" + (problem_.metric->minimize ? "minimize" : "maximize") +
                     "): the search needs non-negative action costs");
        }
        base.cost = cost;
    }
    if (instance.part == ActionPart::first_half) base.cost = 0.0;  // its second half carries the cost
    sort_unique(base.add);
    sort_unique(base.del);
    for (ConditionalEffect& e : base.conditional) {
        sort_unique(e.add);
        sort_unique(e.del);
        sort_unique(e.condition.positive);
        sort_unique(e.condition.negative);
    }
    for (const Clause& clause : pre) {
        GroundAction a = base;
        a.precondition.positive = clause.positive;
        a.precondition.negative = clause.negative;
        a.precondition.numeric = clause.numeric;
        sort_unique(a.precondition.positive);
        sort_unique(a.precondition.negative);
        // An add that is already required and not deleted changes nothing.
        if (a.part == ActionPart::whole && a.add.empty() && a.del.empty() && a.numeric.empty() &&
            a.conditional.empty())
            continue;
        task.actions.push_back(std::move(a));
    }
}

// The metric, linear in the changing fluents and (total-time), as action costs: coefficients of
// its fluents (negated for maximize), refused with its position if it is not linear.
void Grounder::build_metric() {
    if (!problem_.metric || !problem_.metric->expression.valid()) return;
    std::function<bool(ExpressionId, double)> collect = [&](ExpressionId id, double sign) -> bool {
        const pddl::ExpressionNode& n = problem_.formulas.at(id);
        switch (n.kind) {
            case ExpressionKind::number: return true;
            case ExpressionKind::total_time: time_coefficient_ += sign; return true;  // one per step
            case ExpressionKind::fluent:
                if (!static_function_[n.function.index()])
                    metric_coefficients_[symbol_key(n.function.value(), [&] {
                        std::vector<ObjectId> a;
                        for (const Term& t : n.args) a.push_back(t.object_id());
                        return a;
                    }())] += sign;
                return true;
            case ExpressionKind::add:
                for (ExpressionId c : n.children)
                    if (!collect(c, sign)) return false;
                return true;
            case ExpressionKind::subtract:
                return collect(n.children[0], sign) &&
                       (n.children.size() < 2 || collect(n.children[1], -sign));
            case ExpressionKind::negate: return collect(n.children[0], -sign);
            case ExpressionKind::multiply: {
                // constant * fluent only
                double k = 1.0;
                ExpressionId other;
                for (ExpressionId c : n.children) {
                    if (problem_.formulas.at(c).kind == ExpressionKind::number)
                        k *= problem_.formulas.at(c).value;
                    else if (!other.valid())
                        other = c;
                    else
                        return false;
                }
                return !other.valid() || collect(other, sign * k);
            }
            default: return false;
        }
    };
    // (total-time) counts the steps (as the validator does): each action adds its coefficient.
    const pddl::ExpressionNode& top = problem_.formulas.at(problem_.metric->expression);
    if (top.kind == ExpressionKind::total_time && !problem_.metric->minimize)
        fail("planner.unsupported-metric", problem_.metric->span,
             "maximize (total-time) has no best plan (plans can always be made longer)");
    if (!collect(problem_.metric->expression, problem_.metric->minimize ? 1.0 : -1.0))
        fail("planner.unsupported-metric", problem_.metric->span,
             "the metric is not a linear expression over fluents (a constant times a fluent, sums, "
             "differences): it cannot become action costs");
    // A metric over fluents no action changes has the same value for every plan: unit costs.
    metric_usable_ = !metric_coefficients_.empty() || time_coefficient_ != 0.0;
}

// The pending fact of each schema ground in halves: its first halves make it true, its second
// halves need it and make it false, every other action and the goal need it false.
void Grounder::close_split_schemas(GroundTask& task) {
    std::vector<FactId> pending(schemas_.size());
    for (const GroundAction& a : task.actions) {
        if (a.part == ActionPart::whole || pending[a.schema.index()].valid()) continue;
        pending[a.schema.index()] = FactId(task.facts.size());
        task.pending_facts.push_back(FactId(task.facts.size()));
        task.facts.push_back(GroundFact{});
    }
    if (task.pending_facts.empty()) return;
    for (GroundAction& a : task.actions) {
        if (a.part == ActionPart::second_half) {
            a.precondition.positive.push_back(pending[a.schema.index()]);
            a.del.push_back(pending[a.schema.index()]);
            sort_unique(a.precondition.positive);
            sort_unique(a.del);
            continue;
        }
        if (a.part == ActionPart::first_half) {
            a.add.push_back(pending[a.schema.index()]);
            sort_unique(a.add);
        }
        a.precondition.negative.insert(a.precondition.negative.end(), task.pending_facts.begin(),
                                       task.pending_facts.end());
        sort_unique(a.precondition.negative);
    }
    close_halves(task, task.goal);
}

GroundTask Grounder::run() {
    classify_symbols();
    build_type_table();
    build_schemas();
    by_predicate_.assign(domain_.predicates.size(), {});
    second_halves_recorded_.assign(schemas_.size(), 0);

    build_metric();

    for (const pddl::GroundAtom& atom : problem_.init)
        intern_atom(atom.predicate, atom.args, static_predicate_[atom.predicate.index()]);
    // Schemas with only static (or no) precondition atoms: enumerate once.
    for (const Schema& schema : schemas_) {
        if (schema.has_fluent_atom) continue;
        Binding binding(domain_.action(schema.id).variables.size());
        std::vector<char> used(schema.atoms.size(), 0);
        extend(schema, used, binding, schema.atoms.size());
    }
    auto drain_pending = [&] {
        for (std::size_t k = 0; k < pending_.size(); ++k) {
            const Instance& inst = instances_[pending_[k]];
            const pddl::Action& action = domain_.actions[inst.schema];
            Binding binding(action.variables.size());
            std::copy(inst.args.begin(), inst.args.end(), binding.begin());
            relaxed_effects(action, action.effect, binding);
        }
        pending_.clear();
    };
    drain_pending();
    while (!queue_.empty()) {
        const std::uint32_t atom = queue_.front();
        queue_.pop_front();
        make_available(atom);
        trigger(atom);
        drain_pending();
        check_time();
    }

    GroundTask task;
    task.facts = fact_table_;
    for (const Instance& inst : instances_) {
        finish_instance(inst, task);
        check_time();
    }

    // Goal: one alternative is the goal itself; several get an artificial action each.
    {
        Binding binding(problem_.goal_variables.size());
        const Scope scope{&problem_.formulas, &problem_.goal_variables};
        const Dnf goal = dnf(scope, problem_.goal, binding, false);
        if (goal.empty()) {
            task.goal_impossible = true;
        } else if (goal.size() == 1) {
            task.goal.positive = goal[0].positive;
            task.goal.negative = goal[0].negative;
            task.goal.numeric = goal[0].numeric;
            sort_unique(task.goal.positive);
            sort_unique(task.goal.negative);
        } else {
            const FactId reached(task.facts.size());
            task.facts.push_back(GroundFact{});
            for (const Clause& c : goal) {
                GroundAction a;
                a.precondition.positive = c.positive;
                a.precondition.negative = c.negative;
                a.precondition.numeric = c.numeric;
                sort_unique(a.precondition.positive);
                sort_unique(a.precondition.negative);
                a.add.push_back(reached);
                a.cost = 0.0;
                task.actions.push_back(std::move(a));
            }
            task.goal.positive.push_back(reached);
        }
    }

    close_split_schemas(task);

    task.numeric_vars = numeric_vars_;
    task.initial_values.assign(numeric_vars_.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < numeric_vars_.size(); ++i) {
        auto it = init_values_.find(symbol_key(numeric_vars_[i].function.value(), numeric_vars_[i].args));
        if (it != init_values_.end()) task.initial_values[i] = it->second;
    }
    for (const pddl::GroundAtom& atom : problem_.init) {
        auto it = atom_ids_.find(symbol_key(atom.predicate.value(), atom.args));
        if (!atom_static_[it->second])
            task.initial_facts.push_back(FactId(static_cast<std::size_t>(atom_fact_[it->second])));
    }
    sort_unique(task.initial_facts);
    task.has_costs = metric_usable_;
    task.metric_maximize = problem_.metric && !problem_.metric->minimize;

    GroundingIndex& index = task.index;
    for (std::size_t i = 0; i < fact_table_.size(); ++i)
        index.facts.emplace(symbol_key(fact_table_[i].predicate.value(), fact_table_[i].args), FactId(i));
    index.numeric_vars = numeric_ids_;
    for (std::size_t i = 0; i < atoms_.size(); ++i)
        if (atom_static_[i])
            index.static_true.insert(symbol_key(atoms_[i].predicate.value(), atoms_[i].args));
    for (const pddl::FluentValue& v : problem_.init_fluents)
        if (static_function_[v.function.index()])
            index.static_values[symbol_key(v.function.value(), v.args)] = v.value;
    index.static_predicate = static_predicate_;
    index.promoted_predicate = promoted_predicate_;
    index.static_function = static_function_;
    index.relevant_function = relevant_function_;
    return task;
}

}  // namespace

Result<GroundTask> ground(const pddl::Domain& domain, const pddl::Problem& problem,
                          const GroundingOptions& options) {
    try {
        // Derived predicates, and conditions too large for DNF, ground through pseudo-actions.
        ConditionAxiomOptions compile;
        compile.max_dnf = options.max_dnf_before_axioms;
        std::optional<CompiledConditions> compiled = compile_condition_axioms(domain, problem, compile);
        if (!compiled) {
            Grounder grounder(domain, problem, options);
            return grounder.run();
        }
        Grounder grounder(compiled->domain, compiled->problem ? *compiled->problem : problem, options);
        GroundTask task = grounder.run();
        split_axioms(task, compiled->real_actions, compiled->strata, compiled->derived_predicate);
        return task;
    } catch (const DiagnosticError& error) {
        return Result<GroundTask>(error.diagnostic());
    } catch (const TimeUp&) {
        Diagnostic d;
        d.code = "planner.time-limit";
        d.message = "time limit reached while grounding";
        d.span.file = problem.file;
        return Result<GroundTask>(std::move(d));
    }
}

}  // namespace optio::planner
