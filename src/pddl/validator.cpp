#include "pddl/validator.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iterator>
#include <unordered_map>
#include <unordered_set>

namespace optio::pddl {

namespace {

// A ground atom or fluent as one key: {predicate or function, args...}.
using Key = std::vector<std::uint32_t>;
struct KeyHash {
    std::size_t operator()(const Key& key) const noexcept {
        std::size_t h = 1469598103934665603ull;
        for (std::uint32_t v : key) h = (h ^ v) * 1099511628211ull;
        return h;
    }
};

// Raised while evaluating: undefined fluent, division by zero.
struct EvaluationError {
    std::string code;
    std::string message;
};

std::string number_text(double value) {
    if (value == std::floor(value) && std::fabs(value) < 1e15)
        return std::to_string(static_cast<long long>(value));
    char buffer[64];
    auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return ec == std::errc() ? std::string(buffer, ptr) : "nan";
}

struct Changes {
    std::vector<Key> adds;
    std::vector<Key> dels;
    struct Update {
        EffectKind kind;
        Key key;
        double value;
    };
    std::vector<Update> updates;
};

class Validator {
public:
    Validator(const Domain& domain, const Problem& problem) : domain_(domain), problem_(problem) {
        for (const GroundAtom& atom : problem.init) atoms_.insert(key(atom.predicate.value(), atom.args));
        for (const FluentValue& f : problem.init_fluents) fluents_[key(f.function.value(), f.args)] = f.value;
        if (!domain.axioms.empty()) {
            strata_ = axiom_strata(domain);
            derived_.assign(domain.predicates.size(), 0);
            for (const Axiom& a : domain.axioms) derived_[a.predicate.index()] = 1;
            find_recursive_strata();
            derive();
        }
    }

    ValidationReport run(const Plan& plan) {
        ValidationReport report;
        for (std::size_t i = 0; i < plan.steps.size(); ++i) {
            steps_done_ = i;
            if (!step(plan.steps[i], i, report)) {
                report.valid = false;
                report.failed_step = i;
                report.cost = static_cast<double>(i);
                return report;
            }
        }
        steps_done_ = plan.steps.size();
        // Goal.
        Scope goal{&problem_.formulas, &problem_.goal_variables, {}};
        goal.binding.resize(problem_.goal_variables.size());
        try {
            if (problem_.goal.valid() && !holds(goal, problem_.goal)) {
                report.reason = failing(goal, problem_.goal);
                Diagnostic& d = report.diagnostics.error("plan.goal-unsatisfied", problem_.span,
                                                         "goal " + report.reason +
                                                             " is not satisfied after the "
                                                             "last step");
                d.element = "goal";
                report.valid = false;
                report.cost = static_cast<double>(plan.steps.size());
                return report;
            }
        } catch (const EvaluationError& error) {
            report.reason = error.message;
            report.diagnostics.error(error.code, problem_.span, "goal: " + error.message).element = "goal";
            return report;
        }
        report.valid = true;
        report.cost = static_cast<double>(plan.steps.size());
        if (problem_.metric) {
            Scope metric{&problem_.formulas, &problem_.goal_variables, {}};
            try {
                report.cost = eval(metric, problem_.metric->expression);
            } catch (const EvaluationError& error) {
                report.diagnostics
                    .warning("plan.metric-undefined", problem_.metric->span,
                             "metric cannot be evaluated (" + error.message + "); cost is the plan length")
                    .element = "metric";
            }
        }
        if (plan.cost && std::fabs(*plan.cost - report.cost) > 1e-6 * std::max(1.0, std::fabs(report.cost)))
            report.diagnostics
                .warning("plan.cost-mismatch", SourceSpan{},
                         "the plan states cost " + number_text(*plan.cost) + ", the validator computes " +
                             number_text(report.cost))
                .element = "plan";
        return report;
    }

private:
    struct Scope {
        const Formulas* formulas;
        const std::vector<Variable>* variables;
        std::vector<ObjectId> binding;
    };

    static Key key(std::uint32_t head, const std::vector<ObjectId>& args) {
        Key k;
        k.reserve(args.size() + 1);
        k.push_back(head);
        for (ObjectId o : args) k.push_back(o.value());
        return k;
    }
    Key key(const Scope& scope, std::uint32_t head, const std::vector<Term>& args) const {
        Key k;
        k.reserve(args.size() + 1);
        k.push_back(head);
        for (const Term& t : args) k.push_back(resolve(scope, t).value());
        return k;
    }
    static ObjectId resolve(const Scope& scope, const Term& t) {
        return t.is_variable() ? scope.binding[t.index] : t.object_id();
    }

    bool object_fits(ObjectId object, const std::vector<TypeId>& types) const {
        for (TypeId want : types)
            if (objects_of(want)[object.index()]) return true;
        return false;
    }

    const std::vector<ObjectId>& object_list(TypeId type) const {
        if (object_lists_.size() <= type.index()) object_lists_.resize(domain_.types.size());
        std::vector<ObjectId>& list = object_lists_[type.index()];
        if (list.empty()) {
            const std::vector<char>& row = objects_of(type);
            for (std::size_t o = 0; o < row.size(); ++o)
                if (row[o]) list.emplace_back(o);
        }
        return list;
    }

    // Per type, which objects have it: built on first use (the axioms ask for every binding of
    // their parameters in every state, so each test must be cheap).
    const std::vector<char>& objects_of(TypeId type) const {
        if (objects_of_.size() <= type.index()) objects_of_.resize(domain_.types.size());
        std::vector<char>& row = objects_of_[type.index()];
        if (row.empty()) {
            row.assign(problem_.objects.size(), 0);
            for (std::size_t o = 0; o < problem_.objects.size(); ++o)
                for (TypeId have : problem_.objects[o].types)
                    if (domain_.is_subtype(have, type)) row[o] = 1;
        }
        return row;
    }

    std::string fluent_text(const Key& k) const {
        std::string out = "(" + domain_.function(FunctionId(k[0])).name;
        for (std::size_t i = 1; i < k.size(); ++i) out += " " + problem_.object(ObjectId(k[i])).name;
        return out + ")";
    }

    double fluent(const Key& k) const {
        auto it = fluents_.find(k);
        if (it == fluents_.end())
            throw EvaluationError{"plan.fluent-undefined", "fluent " + fluent_text(k) + " has no value"};
        return it->second;
    }

    double eval(const Scope& scope, ExpressionId id) const {
        const ExpressionNode& node = scope.formulas->at(id);
        switch (node.kind) {
            case ExpressionKind::number: return node.value;
            case ExpressionKind::fluent: return fluent(key(scope, node.function.value(), node.args));
            case ExpressionKind::total_time: return static_cast<double>(steps_done_);
            case ExpressionKind::negate: return -eval(scope, node.children[0]);
            case ExpressionKind::subtract:
                return eval(scope, node.children[0]) - eval(scope, node.children[1]);
            case ExpressionKind::divide: {
                const double divisor = eval(scope, node.children[1]);
                if (divisor == 0.0) throw EvaluationError{"plan.division-by-zero", "division by zero"};
                return eval(scope, node.children[0]) / divisor;
            }
            case ExpressionKind::add:
            case ExpressionKind::multiply: {
                double value = node.kind == ExpressionKind::add ? 0.0 : 1.0;
                for (ExpressionId child : node.children) {
                    const double v = eval(scope, child);
                    value = node.kind == ExpressionKind::add ? value + v : value * v;
                }
                return value;
            }
        }
        return 0.0;
    }

    static bool compare(Comparator c, double a, double b) {
        switch (c) {
            case Comparator::less: return a < b;
            case Comparator::less_equal: return a <= b;
            case Comparator::equal: return a == b;
            case Comparator::greater_equal: return a >= b;
            case Comparator::greater: return a > b;
        }
        return false;
    }

    // Calls `body` for every binding of `bound` to objects of the right types; stops when it returns false.
    template <class Body>
    bool for_each_binding(Scope& scope, const std::vector<VariableId>& bound, std::size_t index,
                          Body&& body) const {
        if (index == bound.size()) return body();
        const Variable& variable = (*scope.variables)[bound[index].index()];
        if (variable.types.size() == 1) {  // the usual case: only the objects of that type
            for (ObjectId o : object_list(variable.types[0])) {
                scope.binding[bound[index].index()] = o;
                if (!for_each_binding(scope, bound, index + 1, body)) return false;
            }
            return true;
        }
        for (std::size_t o = 0; o < problem_.objects.size(); ++o) {
            if (!object_fits(ObjectId(o), variable.types)) continue;
            scope.binding[bound[index].index()] = ObjectId(o);
            if (!for_each_binding(scope, bound, index + 1, body)) return false;
        }
        return true;
    }

    bool holds(Scope& scope, ConditionId id) const {
        const ConditionNode& node = scope.formulas->at(id);
        switch (node.kind) {
            case ConditionKind::truth: return true;
            case ConditionKind::atom: {
                // A scratch key: atoms are looked up for every binding of every axiom in every state.
                scratch_.clear();
                scratch_.push_back(node.predicate.value());
                for (const Term& t : node.args) scratch_.push_back(resolve(scope, t).value());
                return atoms_.count(scratch_) != 0;
            }
            case ConditionKind::equality: return resolve(scope, node.args[0]) == resolve(scope, node.args[1]);
            case ConditionKind::compare:
                return compare(node.comparator, eval(scope, node.lhs), eval(scope, node.rhs));
            case ConditionKind::negation: return !holds(scope, node.children[0]);
            case ConditionKind::conjunction:
                return std::all_of(node.children.begin(), node.children.end(),
                                   [&](ConditionId c) { return holds(scope, c); });
            case ConditionKind::disjunction:
                return std::any_of(node.children.begin(), node.children.end(),
                                   [&](ConditionId c) { return holds(scope, c); });
            case ConditionKind::implication:
                return !holds(scope, node.children[0]) || holds(scope, node.children[1]);
            case ConditionKind::forall:
                return for_each_binding(scope, node.bound, 0, [&] { return holds(scope, node.children[0]); });
            case ConditionKind::exists:
                return !for_each_binding(scope, node.bound, 0,
                                         [&] { return !holds(scope, node.children[0]); });
        }
        return false;
    }

    // The innermost conjunct that fails, as ground PDDL text.
    std::string failing(Scope& scope, ConditionId id) const {
        const ConditionNode& node = scope.formulas->at(id);
        if (node.kind == ConditionKind::conjunction)
            for (ConditionId child : node.children)
                if (!holds(scope, child)) return failing(scope, child);
        return render(scope, id);
    }

    std::string term_text(const Scope& scope, const Term& t) const {
        if (t.is_variable() && !scope.binding[t.index].valid()) return (*scope.variables)[t.index].name;
        return problem_.object(resolve(scope, t)).name;
    }

    std::string render(const Scope& scope, ExpressionId id) const {
        const ExpressionNode& node = scope.formulas->at(id);
        std::string out;
        switch (node.kind) {
            case ExpressionKind::number: return number_text(node.value);
            case ExpressionKind::total_time: return "(total-time)";
            case ExpressionKind::fluent:
                out = "(" + domain_.function(node.function).name;
                for (const Term& t : node.args) out += " " + term_text(scope, t);
                return out + ")";
            case ExpressionKind::add: out = "(+"; break;
            case ExpressionKind::subtract:
            case ExpressionKind::negate: out = "(-"; break;
            case ExpressionKind::multiply: out = "(*"; break;
            case ExpressionKind::divide: out = "(/"; break;
        }
        for (ExpressionId child : node.children) out += " " + render(scope, child);
        return out + ")";
    }

    std::string render(const Scope& scope, ConditionId id) const {
        const ConditionNode& node = scope.formulas->at(id);
        static constexpr const char* COMPARATORS[] = {"<", "<=", "=", ">=", ">"};
        std::string out;
        switch (node.kind) {
            case ConditionKind::truth: return "(and)";
            case ConditionKind::atom:
                out = "(" + domain_.predicate(node.predicate).name;
                for (const Term& t : node.args) out += " " + term_text(scope, t);
                return out + ")";
            case ConditionKind::equality:
                return "(= " + term_text(scope, node.args[0]) + " " + term_text(scope, node.args[1]) + ")";
            case ConditionKind::compare:
                return std::string("(") + COMPARATORS[static_cast<int>(node.comparator)] + " " +
                       render(scope, node.lhs) + " " + render(scope, node.rhs) + ")";
            case ConditionKind::negation: out = "(not"; break;
            case ConditionKind::conjunction: out = "(and"; break;
            case ConditionKind::disjunction: out = "(or"; break;
            case ConditionKind::implication: out = "(imply"; break;
            case ConditionKind::exists:
            case ConditionKind::forall:
                out = node.kind == ConditionKind::exists ? "(exists (" : "(forall (";
                for (std::size_t i = 0; i < node.bound.size(); ++i)
                    out += (i ? " " : "") + (*scope.variables)[node.bound[i].index()].name;
                out += ")";
                break;
        }
        for (ConditionId child : node.children) out += " " + render(scope, child);
        return out + ")";
    }

    void collect(Scope& scope, EffectId id, Changes& changes) const {
        const EffectNode& node = scope.formulas->at(id);
        switch (node.kind) {
            case EffectKind::conjunction:
                for (EffectId child : node.children) collect(scope, child, changes);
                return;
            case EffectKind::add:
                changes.adds.push_back(key(scope, node.predicate.value(), node.args));
                return;
            case EffectKind::del:
                changes.dels.push_back(key(scope, node.predicate.value(), node.args));
                return;
            case EffectKind::forall:
                for_each_binding(scope, node.bound, 0, [&] {
                    collect(scope, node.children[0], changes);
                    return true;
                });
                return;
            case EffectKind::when:
                if (holds(scope, node.condition)) collect(scope, node.children[0], changes);
                return;
            case EffectKind::assign:
            case EffectKind::increase:
            case EffectKind::decrease:
            case EffectKind::scale_up:
            case EffectKind::scale_down: {
                Key k = key(scope, node.function.value(), node.args);
                const double value = eval(scope, node.value);
                if (node.kind != EffectKind::assign) (void)fluent(k);  // must be defined before it changes
                changes.updates.push_back({node.kind, std::move(k), value});
                return;
            }
        }
    }

    bool step(const PlanStep& step, std::size_t index, ValidationReport& report) {
        const Action& action = domain_.action(step.action);
        const std::string step_text =
            "step " + std::to_string(index) + " " + step_to_string(step, domain_, problem_);
        auto fail = [&](std::string code, std::string reason, std::string message) {
            report.reason = std::move(reason);
            Diagnostic& d = report.diagnostics.error(std::move(code), step.span, std::move(message));
            d.element = step_text;
            return false;
        };
        if (step.args.size() != action.parameter_count)
            return fail("plan.wrong-arity", "wrong number of arguments",
                        step_text + ": action '" + action.name + "' takes " +
                            std::to_string(action.parameter_count) + " arguments");
        Scope scope{&domain_.formulas, &action.variables, {}};
        scope.binding.assign(action.variables.size(), ObjectId());
        for (std::size_t i = 0; i < step.args.size(); ++i) {
            if (step.args[i].index() >= problem_.objects.size())
                return fail("plan.unknown-object", "unknown object", step_text + ": argument out of range");
            if (!object_fits(step.args[i], action.variables[i].types)) {
                std::string reason = "argument " + std::to_string(i + 1) + " '" +
                                     problem_.object(step.args[i]).name + "' is not of type " +
                                     domain_.type(action.variables[i].types[0]).name;
                return fail("plan.type-mismatch", reason, step_text + ": " + reason);
            }
            scope.binding[i] = step.args[i];
        }
        try {
            if (action.precondition.valid() && !holds(scope, action.precondition)) {
                std::string reason = failing(scope, action.precondition);
                return fail("plan.precondition-unsatisfied", reason,
                            step_text + ": precondition " + reason + " is false");
            }
            if (!action.effect.valid()) return true;
            Changes changes;
            collect(scope, action.effect, changes);
            // PDDL semantics: deletes first, then adds; numeric values computed in the old state.
            for (const Key& k : changes.dels) atoms_.erase(k);
            for (Key& k : changes.adds) atoms_.insert(std::move(k));
            if (!domain_.axioms.empty()) derive();
            for (auto& update : changes.updates) {
                double& value = fluents_[update.key];
                switch (update.kind) {
                    case EffectKind::assign: value = update.value; break;
                    case EffectKind::increase: value += update.value; break;
                    case EffectKind::decrease: value -= update.value; break;
                    case EffectKind::scale_up: value *= update.value; break;
                    case EffectKind::scale_down: value /= update.value; break;
                    default: break;
                }
            }
        } catch (const EvaluationError& error) {
            return fail(error.code, error.message, step_text + ": " + error.message);
        }
        return true;
    }

    const Domain& domain_;
    const Problem& problem_;
    void find_recursive_strata() {
        if (strata_.empty()) return;
        std::vector<std::size_t> level(domain_.predicates.size(), SIZE_MAX);
        for (std::size_t i = 0; i < domain_.axioms.size(); ++i)
            level[domain_.axioms[i].predicate.index()] = strata_[i];
        recursive_.assign(*std::max_element(strata_.begin(), strata_.end()) + 1, 0);
        for (std::size_t i = 0; i < domain_.axioms.size(); ++i) {
            std::vector<ConditionId> stack{domain_.axioms[i].condition};  // explicit stack, no recursion
            while (!stack.empty()) {
                const ConditionId id = stack.back();
                stack.pop_back();
                if (!id.valid()) continue;
                const ConditionNode& node = domain_.formulas.at(id);
                if (node.kind == ConditionKind::atom && node.predicate.valid() &&
                    node.predicate.index() < level.size() && level[node.predicate.index()] == strata_[i])
                    recursive_[strata_[i]] = 1;
                stack.insert(stack.end(), node.children.begin(), node.children.end());
            }
        }
    }

    // The derived atoms of the current state: the least fixpoint of the axioms, stratum by stratum
    // (a stratum's negative uses are of lower strata, complete when it starts). Axioms over
    // undefined fluents do not fire.
    void derive() {
        for (auto it = atoms_.begin(); it != atoms_.end();)
            it = derived_[it->front()] ? atoms_.erase(it) : std::next(it);
        if (strata_.empty()) return;  // not stratified: refused by the reader
        const std::size_t top = *std::max_element(strata_.begin(), strata_.end());
        for (std::size_t stratum = 0; stratum <= top; ++stratum) {
            // A stratum without recursion is complete after one pass.
            for (bool changed = true; changed;) {
                changed = false;
                const bool again = recursive_[stratum] != 0;
                for (std::size_t i = 0; i < domain_.axioms.size(); ++i) {
                    if (strata_[i] != stratum) continue;
                    const Axiom& axiom = domain_.axioms[i];
                    Scope scope{&domain_.formulas, &axiom.variables, {}};
                    scope.binding.resize(axiom.variables.size());
                    std::vector<VariableId> parameters;
                    for (std::size_t p = 0; p < axiom.parameter_count; ++p) parameters.emplace_back(p);
                    Key k;
                    for_each_binding(scope, parameters, 0, [&] {
                        k.assign(1, axiom.predicate.value());
                        for (std::size_t p = 0; p < axiom.parameter_count; ++p)
                            k.push_back(scope.binding[p].value());
                        if (atoms_.count(k) != 0) return true;
                        bool fires = false;
                        try {
                            fires = holds(scope, axiom.condition);
                        } catch (const EvaluationError&) {
                            fires = false;
                        }
                        if (fires) {
                            atoms_.insert(k);
                            changed = again;
                        }
                        return true;
                    });
                }
            }
        }
    }

    mutable std::vector<std::vector<char>> objects_of_;        // per type, per object (objects_of)
    mutable std::vector<std::vector<ObjectId>> object_lists_;  // per type, its objects (object_list)
    std::vector<std::size_t> strata_;                          // of each axiom
    std::vector<char> recursive_;  // per stratum: an axiom uses a predicate of its own stratum
    mutable Key scratch_;          // holds(): the atom looked up
    std::vector<char> derived_;    // per predicate
    std::unordered_set<Key, KeyHash> atoms_;
    std::unordered_map<Key, double, KeyHash> fluents_;
    std::size_t steps_done_ = 0;
};

}  // namespace

ValidationReport validate_plan(const Domain& domain, const Problem& problem, const Plan& plan) {
    return Validator(domain, problem).run(plan);
}

}  // namespace optio::pddl
