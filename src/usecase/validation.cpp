#include "usecase/validation.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/text.h"

namespace optio::usecase {

namespace {

bool contains(const std::vector<Fact>& facts, const Fact& fact, bool negated) {
    return std::any_of(facts.begin(), facts.end(),
                       [&](const Fact& f) { return f.negated == negated && f.same_atom(fact); });
}

class Validator {
public:
    explicit Validator(const UseCase& u) : u_(u) {}

    DiagnosticList run() {
        check_names();
        check_types();
        for (const auto& o : u_.objects) {
            check_type_name(o.type, o.type_span.known() ? o.type_span : o.span, o.name);
        }
        for (const auto& p : u_.predicates) {
            for (const auto& t : p.parameters) check_type_name(t, p.span, p.name);
        }
        for (const auto& f : u_.functions) {
            for (const auto& t : f.parameters) check_type_name(t, f.span, f.name);
        }
        for (const auto& s : u_.states) {
            if (s.facts.empty() && s.conditions.empty()) {
                d_.warning("usecase.empty-state", s.span, "state '" + s.id.str() + "' has no facts").element =
                    s.id.str();
            }
            for (const auto& f : s.facts) check_fact(f, s.id.str());
            for (const auto& c : s.conditions) check_condition(c, s.id.str());
        }
        for (const auto& e : u_.edges) check_edge(e);
        for (const auto& o : u_.options) {
            for (std::size_t i = 0; i < o.states.size(); ++i) {
                if (!u_.find_state(o.states[i]))
                    unknown_state(o.states[i].str(), o.state_spans[i], o.id.str());
            }
            for (std::size_t i = 0; i < o.edges.size(); ++i) {
                if (!u_.find_edge(o.edges[i])) {
                    std::vector<std::string> ids;
                    for (const auto& e : u_.edges) ids.push_back(e.id.str());
                    suggest(
                        d_.error("usecase.unknown-edge", o.edge_spans[i],
                                 "unknown action '" + o.edges[i].str() + "' in option '" + o.id.str() + "'"),
                        o.edges[i].str(), ids, o.id.str());
                }
            }
        }
        check_events();
        if (u_.problems.empty()) {
            d_.warning("usecase.no-problem", u_.span, "the use case has no problem to plan").element =
                u_.name;
        }
        for (const auto& p : u_.problems) {
            check_parameters(p);
            for (const auto& f : p.init) check_fact(f, p.id.str());
            for (const auto& v : p.init_values) check_term(v.target, v.span, p.id.str());
            for (const auto& f : p.goals) check_fact(f, p.id.str());
            for (const auto& c : p.goal_conditions) check_condition(c, p.id.str());
            if (p.metric) check_term(p.metric->expression, p.metric->span, p.id.str());
        }
        if (u_.fallback) {
            for (const auto& f : u_.fallback->goals) check_fact(f, "fallback");
            for (const auto& c : u_.fallback->conditions) check_condition(c, "fallback");
        }
        check_rules();
        return std::move(d_);
    }

private:
    Diagnostic& suggest(Diagnostic& d, const std::string& name, const std::vector<std::string>& candidates,
                        const std::string& element) {
        d.element = element;
        std::string near = closest_match(name, candidates);
        if (!near.empty()) d.notes.push_back("did you mean '" + near + "'?");
        return d;
    }

    template <class T, class Name>
    void unique(const std::vector<T>& items, Name name, const std::string& what) {
        std::map<std::string, const T*> seen;
        for (const auto& item : items) {
            auto [it, fresh] = seen.emplace(name(item), &item);
            if (!fresh) {
                Diagnostic& d = d_.error("usecase.duplicate-id", item.span,
                                         what + " '" + name(item) + "' is defined twice");
                d.element = name(item);
                d.notes.push_back("first defined at " + it->second->span.to_string());
            }
        }
    }

    void check_names() {
        unique(
            u_.types, [](const TypeDecl& t) { return t.name; }, "type");
        unique(
            u_.objects, [](const ObjectDecl& o) { return o.name; }, "object");
        unique(
            u_.predicates, [](const Signature& s) { return s.name; }, "predicate");
        unique(
            u_.functions, [](const Signature& s) { return s.name; }, "function");
        unique(
            u_.states, [](const PartialState& s) { return s.id.str(); }, "state");
        unique(
            u_.edges, [](const Edge& e) { return e.id.str(); }, "action");
        unique(
            u_.options, [](const Option& o) { return o.id.str(); }, "option");
        unique(
            u_.events, [](const ExogenousEvent& e) { return e.predicate; }, "event");
        unique(
            u_.problems, [](const Problem& p) { return p.id.str(); }, "problem");
        static const std::set<std::string> reserved = {"object", "and",    "or",        "not",
                                                       "either", "forall", "exists",    "when",
                                                       "imply",  "number", "total-cost"};
        auto check = [&](const std::string& name, const SourceSpan& span, const std::string& what) {
            if (reserved.count(name)) {
                d_.error("usecase.reserved-name", span,
                         "'" + name + "' is reserved in PDDL and cannot name a " + what)
                    .element = name;
            }
        };
        for (const auto& t : u_.types) check(t.name, t.span, "type");
        for (const auto& o : u_.objects) check(o.name, o.span, "object");
        for (const auto& p : u_.predicates) check(p.name, p.span, "predicate");
        for (const auto& f : u_.functions) check(f.name, f.span, "function");
        for (const auto& e : u_.edges) check(e.action, e.action_span, "action");
    }

    std::vector<std::string> type_names() const {
        std::vector<std::string> names = {"object"};
        for (const auto& t : u_.types) names.push_back(t.name);
        return names;
    }

    void check_type_name(const std::string& type, const SourceSpan& span, const std::string& element) {
        if (type.empty() || type == "object" || u_.find_type(type)) return;
        suggest(d_.error("usecase.unknown-type", span, "unknown type '" + type + "'"), type, type_names(),
                element);
    }

    void check_types() {
        for (const auto& t : u_.types) {
            check_type_name(t.parent, t.span, t.name);
            // Follow parents; coming back to the start is a cycle.
            std::string current = t.parent;
            for (std::size_t steps = 0; !current.empty() && steps <= u_.types.size(); ++steps) {
                if (current == t.name) {
                    d_.error("usecase.type-cycle", t.span, "type '" + t.name + "' is its own ancestor")
                        .element = t.name;
                    break;
                }
                const TypeDecl* parent = u_.find_type(current);
                current = parent ? parent->parent : "";
            }
        }
    }

    void unknown_state(const std::string& id, const SourceSpan& span, const std::string& element) {
        std::vector<std::string> ids;
        for (const auto& s : u_.states) ids.push_back(s.id.str());
        suggest(d_.error("usecase.unknown-state", span, "unknown state '" + id + "'"), id, ids, element);
    }

    void check_object(const std::string& name, const std::string& expected_type, const SourceSpan& span,
                      const std::string& context, const std::string& element) {
        const ObjectDecl* object = u_.find_object(name);
        if (object == nullptr) {
            std::vector<std::string> names;
            for (const auto& o : u_.objects) names.push_back(o.name);
            suggest(d_.error("usecase.unknown-object", span, "unknown object '" + name + "' in " + context),
                    name, names, element);
            return;
        }
        if (!expected_type.empty() && u_.find_type(object->type) &&
            !u_.is_subtype(object->type, expected_type)) {
            d_.error(
                  "usecase.wrong-argument-type", span,
                  "'" + name + "' is a " + object->type + " but " + context + " expects a " + expected_type)
                .element = element;
        }
    }

    // A parameter names a problem object a mission may replace: declared, not
    // fixed (a constant of the domain stays), each object and name once; an
    // existing object as default must have the parameter's type.
    void check_parameters(const Problem& problem) {
        std::map<std::string, const ProblemParameter*> names;
        std::map<std::string, const ProblemParameter*> objects;
        for (const auto& parameter : problem.parameters) {
            if (const auto [it, fresh] = names.emplace(parameter.name, &parameter); !fresh) {
                Diagnostic& d = d_.error(
                    "usecase.duplicate-id", parameter.span,
                    "problem '" + problem.id.str() + "' declares parameter '" + parameter.name + "' twice");
                d.element = parameter.name;
                d.notes.push_back("first declared at " + it->second->span.to_string());
            }
            const SourceSpan& at = parameter.object_span.known() ? parameter.object_span : parameter.span;
            check_object(parameter.object, "", at, "parameter '" + parameter.name + "'", parameter.name);
            const ObjectDecl* object = u_.find_object(parameter.object);
            if (object == nullptr) continue;
            if (object->fixed) {
                d_.error("usecase.bad-parameter", at,
                         "parameter '" + parameter.name + "' names '" + parameter.object +
                             "', a fixed object (a constant of the domain): only problem objects can be "
                             "replaced")
                    .element = parameter.name;
            }
            if (const auto [it, fresh] = objects.emplace(parameter.object, &parameter); !fresh) {
                d_.error("usecase.bad-parameter", at,
                         "parameters '" + it->second->name + "' and '" + parameter.name + "' both replace '" +
                             parameter.object + "'")
                    .element = parameter.name;
            }
            if (parameter.default_value.empty()) continue;
            if (const ObjectDecl* value = u_.find_object(parameter.default_value);
                value != nullptr && !u_.is_subtype(value->type, object->type)) {
                d_.error("usecase.wrong-argument-type",
                         parameter.default_span.known() ? parameter.default_span : parameter.span,
                         "the default '" + value->name + "' of parameter '" + parameter.name + "' is a " +
                             value->type + ", the parameter takes a " + object->type)
                    .element = parameter.name;
            }
        }
    }

    void check_fact(const Fact& fact, const std::string& element) {
        const Signature* predicate = u_.find_predicate(fact.predicate);
        if (predicate == nullptr && is_checkpoint_fact(fact)) return;
        if (predicate == nullptr) {
            std::vector<std::string> names;
            for (const auto& p : u_.predicates) names.push_back(p.name);
            suggest(d_.error("usecase.unknown-predicate", fact.span,
                             "unknown predicate '" + fact.predicate + "'"),
                    fact.predicate, names, element);
            return;
        }
        if (predicate->parameters.size() != fact.args.size()) {
            d_.error("usecase.wrong-arity", fact.span,
                     "'" + fact.predicate + "' takes " + std::to_string(predicate->parameters.size()) +
                         " argument(s), " + fact.text() + " has " + std::to_string(fact.args.size()))
                .element = element;
            return;
        }
        for (std::size_t i = 0; i < fact.args.size(); ++i) {
            const SourceSpan& span = i < fact.arg_spans.size() ? fact.arg_spans[i] : fact.span;
            check_object(fact.args[i], predicate->parameters[i], span, "'" + fact.predicate + "'", element);
        }
    }

    // "(checkpoint_<state>)": the generated fact that marks a checkpoint as reached
    // (compiler/compiler.h); problems may start from an interrupted state that holds it.
    bool is_checkpoint_fact(const Fact& fact) const {
        if (!fact.args.empty() || fact.predicate.rfind("checkpoint_", 0) != 0) return false;
        const std::string id = fact.predicate.substr(11);
        return std::any_of(u_.states.begin(), u_.states.end(),
                           [&](const PartialState& s) { return s.checkpoint && to_lower(s.id.str()) == id; });
    }

    void check_condition(const NumericCondition& c, const std::string& element) {
        check_term(c.lhs, c.span, element);
        check_term(c.rhs, c.span, element);
    }

    void check_term(const NumericTerm& term, const SourceSpan& span, const std::string& element) {
        if (term.is_number) return;
        const Signature* function = u_.find_function(term.function);
        if (function == nullptr) {
            std::vector<std::string> names;
            for (const auto& f : u_.functions) names.push_back(f.name);
            suggest(d_.error("usecase.unknown-function", span, "unknown function '" + term.function + "'"),
                    term.function, names, element);
            return;
        }
        if (function->parameters.size() != term.args.size()) {
            d_.error("usecase.wrong-arity", span,
                     "'" + term.function + "' takes " + std::to_string(function->parameters.size()) +
                         " argument(s), " + term.text() + " has " + std::to_string(term.args.size()))
                .element = element;
            return;
        }
        for (std::size_t i = 0; i < term.args.size(); ++i) {
            check_object(term.args[i], function->parameters[i], span, "'" + term.function + "'", element);
        }
    }

    void check_edge(const Edge& e) {
        const std::string element = e.id.str();
        const PartialState* source = u_.find_state(e.source);
        const PartialState* target = u_.find_state(e.target);
        if (!e.source.empty() && !source) unknown_state(e.source.str(), e.source_span, element);
        if (!e.target.empty() && !target) unknown_state(e.target.str(), e.target_span, element);
        for (std::size_t i = 0; i < e.parameters.size(); ++i) {
            const SourceSpan at = i < e.parameter_spans.size() ? e.parameter_spans[i] : e.span;
            check_object(e.parameters[i], "", at, "the parameters of action '" + element + "'", element);
            for (std::size_t j = 0; j < i; ++j) {
                if (e.parameters[j] == e.parameters[i]) {
                    d_.error("usecase.duplicate-id", at,
                             "object '" + e.parameters[i] +
                                 "' is listed twice in the parameters of action '" + element + "'")
                        .element = element;
                }
            }
        }
        for (const auto& f : e.add) check_fact(f, element);
        for (const auto& f : e.del) check_fact(f, element);
        for (const auto& n : e.numeric) {
            check_term(n.target, n.span, element);
            check_term(n.value, n.span, element);
        }
        for (const auto& f : e.add) {
            if (contains(e.del, f, false)) {
                d_.error("usecase.contradicting-change", f.span,
                         "action '" + element + "' both adds and deletes " + f.text())
                    .element = element;
            }
        }
        if (!source || !target) return;
        const Changes changes = effective_changes(u_, e);
        if (changes.add.empty() && changes.del.empty() && changes.numeric.empty()) {
            d_.warning("usecase.no-change", e.span, "action '" + element + "' changes nothing").element =
                element;
        }
        for (const auto& f : changes.add) {
            if (contains(target->facts, f, true)) {
                Diagnostic& d =
                    d_.error("usecase.contradicting-change", f.span.known() ? f.span : e.span,
                             "action '" + element + "' adds " + f.text() + " but its target state '" +
                                 target->id.str() + "' requires it to be false");
                d.element = element;
            }
        }
        for (const auto& f : changes.del) {
            if (contains(target->facts, f, false)) {
                Diagnostic& d = d_.error("usecase.contradicting-change", f.span.known() ? f.span : e.span,
                                         "action '" + element + "' deletes " + f.text() +
                                             " but its target state '" + target->id.str() + "' holds it");
                d.element = element;
            }
        }
    }

    void check_events() {
        for (const auto& ev : u_.events) {
            const Signature* predicate = u_.find_predicate(ev.predicate);
            if (predicate == nullptr) {
                std::vector<std::string> names;
                for (const auto& p : u_.predicates) names.push_back(p.name);
                suggest(d_.error("usecase.unknown-event-predicate", ev.span,
                                 "event '" + ev.predicate + "' names no declared predicate"),
                        ev.predicate, names, ev.predicate);
                continue;
            }
            if (ev.recovery == Recovery::checkpoint) {
                if (std::none_of(u_.states.begin(), u_.states.end(),
                                 [](const PartialState& s) { return s.checkpoint; })) {
                    d_.error("usecase.no-checkpoint", ev.span,
                             "event '" + ev.predicate +
                                 "' recovers at a checkpoint, but no state is a checkpoint")
                        .element = ev.predicate;
                }
                continue;
            }
            // Handlers: edges whose source state holds the event; one of them must clear it.
            bool cleared = false;
            for (const auto& e : u_.edges) {
                const PartialState* source = u_.find_state(e.source);
                if (!source) continue;
                const bool handler =
                    std::any_of(source->facts.begin(), source->facts.end(),
                                [&](const Fact& f) { return !f.negated && f.predicate == ev.predicate; });
                if (!handler) continue;
                const Changes changes = effective_changes(u_, e);
                if (std::any_of(changes.del.begin(), changes.del.end(),
                                [&](const Fact& f) { return f.predicate == ev.predicate; })) {
                    cleared = true;
                }
            }
            if (!cleared) {
                Diagnostic& d = d_.error("usecase.event-never-cleared", ev.span,
                                         "no handler action deletes event '" + ev.predicate +
                                             "': once it happens, every nominal action stays blocked");
                d.element = ev.predicate;
                d.notes.push_back("draw an action leaving a state that holds (" + ev.predicate +
                                  " ...) and delete the event there, or use recovery: checkpoint");
            }
        }
    }

    void check_rules() {
        std::set<std::string> actions;
        for (const auto& e : u_.edges) actions.insert(e.action);
        std::vector<std::string> names(actions.begin(), actions.end());
        for (const auto& rule : u_.rules.high_to_low.high_to_low) {
            const std::string name = to_lower(rule.action);
            if (actions.count(name) || name.rfind("recover_", 0) == 0) continue;
            suggest(d_.warning("usecase.rule-unknown-action", rule.span,
                               "high-to-low rule for '" + rule.action +
                                   "', which no action of the use case is named"),
                    name, names, "rules.high_to_low");
        }
        for (const auto& rule : u_.rules.low_to_high.low_to_high) {
            for (const auto& effect : rule.effects) {
                const std::string name = to_lower(effect.name);
                const Signature* signature =
                    effect.numeric() ? u_.find_function(name) : u_.find_predicate(name);
                if (signature == nullptr) {
                    std::vector<std::string> candidates;
                    for (const auto& s : effect.numeric() ? u_.functions : u_.predicates)
                        candidates.push_back(s.name);
                    suggest(
                        d_.error(effect.numeric() ? "usecase.unknown-function" : "usecase.unknown-predicate",
                                 effect.span,
                                 std::string("low-to-high rule names unknown ") +
                                     (effect.numeric() ? "function '" : "predicate '") + effect.name + "'"),
                        name, candidates, "rules.low_to_high");
                    continue;
                }
                if (signature->parameters.size() != effect.args.size()) {
                    d_.error("usecase.wrong-arity", effect.span,
                             "'" + name + "' takes " + std::to_string(signature->parameters.size()) +
                                 " argument(s), the rule gives " + std::to_string(effect.args.size()))
                        .element = "rules.low_to_high";
                    continue;
                }
                for (std::size_t i = 0; i < effect.args.size(); ++i) {
                    const auto& arg = effect.args[i];
                    if (arg.kind != rules::Argument::Kind::constant) continue;
                    check_object(to_lower(arg.constant), signature->parameters[i],
                                 arg.span.known() ? arg.span : effect.span, "'" + name + "'",
                                 "rules.low_to_high");
                }
            }
        }
    }

    const UseCase& u_;
    DiagnosticList d_;
};

}  // namespace

DiagnosticList validate(const UseCase& use_case) {
    return Validator(use_case).run();
}

Changes effective_changes(const UseCase& use_case, const Edge& edge) {
    Changes changes;
    if (edge.changes_given) {
        changes.add = edge.add;
        changes.del = edge.del;
        changes.numeric = edge.numeric;
        return changes;
    }
    const PartialState* source = use_case.find_state(edge.source);
    const PartialState* target = use_case.find_state(edge.target);
    if (!source || !target) return changes;
    for (const auto& f : target->facts) {
        Fact atom = f;
        atom.negated = false;
        if (!f.negated) {
            if (!contains(source->facts, f, false)) changes.add.push_back(atom);
        } else if (contains(source->facts, atom, false)) {
            changes.del.push_back(atom);
        }
    }
    // A source fact whose predicate the target states with other arguments is replaced (a location).
    for (const auto& f : source->facts) {
        if (f.negated || contains(target->facts, f, false) || contains(changes.del, f, false)) continue;
        const bool replaced = std::any_of(target->facts.begin(), target->facts.end(), [&](const Fact& t) {
            return !t.negated && t.predicate == f.predicate && t.args != f.args;
        });
        if (replaced) changes.del.push_back(f);
    }
    return changes;
}

}  // namespace optio::usecase
