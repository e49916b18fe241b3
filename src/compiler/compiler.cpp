#include "compiler/compiler.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "compiler/bundle.h"
#include "compiler/lifting.h"
#include "compiler/reachability.h"
#include "core/text.h"
#include "core/version.h"
#include "rules/checker.h"
#include "usecase/reader.h"
#include "usecase/validation.h"

namespace optio::compiler {

const char* to_string(ActionKind kind) {
    switch (kind) {
        case ActionKind::nominal: return "nominal";
        case ActionKind::handler: return "handler";
        case ActionKind::recovery: return "recovery";
    }
    return "nominal";
}

const ActionOrigin* Manifest::find_action(std::string_view name) const {
    auto it =
        std::find_if(actions.begin(), actions.end(), [&](const ActionOrigin& a) { return a.action == name; });
    return it == actions.end() ? nullptr : &*it;
}

const EdgeBinding* Manifest::edge_for(std::string_view action, const std::vector<std::string>& args) const {
    const ActionOrigin* origin = find_action(to_lower(action));
    if (origin == nullptr || origin->edges.empty()) return nullptr;
    std::vector<std::string> lower;
    for (const auto& a : args) lower.push_back(to_lower(a));
    for (const auto& e : origin->edges) {
        if (e.arguments == lower) return &e;
    }
    return &origin->edges.front();
}

const CompiledProblem* Bundle::find_problem(std::string_view name) const {
    auto it = std::find_if(problems.begin(), problems.end(),
                           [&](const CompiledProblem& p) { return p.name == name; });
    return it == problems.end() ? nullptr : &*it;
}

namespace {

using lifting::Schema;
using usecase::UseCase;

std::string pddl_name(std::string text) {
    text = to_lower(text);
    for (char& c : text) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
    }
    if (text.empty() || !std::isalpha(static_cast<unsigned char>(text[0]))) text = "x" + text;
    return text;
}

pddl::Comparator comparator(usecase::Comparator c) {
    switch (c) {
        case usecase::Comparator::less: return pddl::Comparator::less;
        case usecase::Comparator::less_equal: return pddl::Comparator::less_equal;
        case usecase::Comparator::equal: return pddl::Comparator::equal;
        case usecase::Comparator::greater_equal: return pddl::Comparator::greater_equal;
        case usecase::Comparator::greater: return pddl::Comparator::greater;
    }
    return pddl::Comparator::equal;
}

pddl::EffectKind effect_kind(usecase::ChangeKind k) {
    switch (k) {
        case usecase::ChangeKind::assign: return pddl::EffectKind::assign;
        case usecase::ChangeKind::increase: return pddl::EffectKind::increase;
        case usecase::ChangeKind::decrease: return pddl::EffectKind::decrease;
    }
    return pddl::EffectKind::assign;
}

class Compiler {
public:
    Compiler(const UseCase& u, const usecase::RobotProfile* robot, const Options& options)
        : u_(u), robot_(robot), options_(options) {}

    Result<Bundle> run() {
        d_ = usecase::validate(u_);
        if (d_.has_errors()) return Result<Bundle>(std::move(d_));
        Bundle& b = bundle_;
        b.manifest.optio_version = optio::version();
        b.manifest.use_case = u_.name;
        b.manifest.robot = u_.robot;
        if (!u_.file.empty()) b.manifest.sources.push_back({"use case", u_.file, ""});
        build_vocabulary();
        build_actions();
        if (d_.has_errors()) return Result<Bundle>(std::move(d_));
        build_recoveries();
        build_problems();
        declare_requirements();
        b.high_to_low = u_.rules.high_to_low;
        b.low_to_high = u_.rules.low_to_high;
        check_rules();
        if (options_.reachability) check_reachability();
        if (d_.has_errors()) return Result<Bundle>(std::move(d_));
        b.diagnostics = d_;
        return Result<Bundle>(std::move(bundle_), std::move(d_));
    }

private:
    pddl::Domain& dom() { return bundle_.domain; }

    // -------------------------------------------------------- vocabulary
    void build_vocabulary() {
        pddl::Domain& d = dom();
        d.name = pddl_name(u_.name.empty() ? "use_case" : u_.name);
        d.file = "domain.pddl";
        d.types.push_back(pddl::Type{"object", {}, {}});
        type_ids_["object"] = pddl::TypeId(0);
        for (const auto& t : u_.types) {
            type_ids_[t.name] = pddl::TypeId(d.types.size());
            d.types.push_back(pddl::Type{t.name, {}, t.span});
        }
        for (std::size_t i = 0; i < u_.types.size(); ++i) {
            const auto& parent = u_.types[i].parent;
            d.types[i + 1].parents = {parent.empty() ? pddl::TypeId(0) : type_ids_.at(parent)};
        }
        for (const auto& o : u_.objects) {
            if (!o.fixed) continue;
            constant_ids_[o.name] = pddl::ObjectId(d.constants.size());
            d.constants.push_back(pddl::Object{o.name, {type_of(o.type)}, o.span});
        }
        auto variables = [&](const usecase::Signature& s) {
            std::vector<pddl::Variable> vars;
            std::map<std::string, int> count;
            for (const auto& t : s.parameters) {
                vars.push_back(pddl::Variable{"?" + t + std::to_string(++count[t]), {type_of(t)}, s.span});
            }
            return vars;
        };
        for (const auto& p : u_.predicates) {
            predicate_ids_[p.name] = pddl::PredicateId(d.predicates.size());
            d.predicates.push_back(pddl::Predicate{p.name, variables(p), p.span});
            PredicateOrigin origin;
            origin.predicate = p.name;
            if (u_.find_event(p.name)) origin.event = p.name;
            for (const auto& s : u_.states) {
                if (std::any_of(s.facts.begin(), s.facts.end(),
                                [&](const usecase::Fact& f) { return f.predicate == p.name; })) {
                    origin.states.push_back(s.id);
                }
            }
            for (const auto& e : u_.edges) {
                const auto changes = usecase::effective_changes(u_, e);
                auto uses = [&](const std::vector<usecase::Fact>& facts) {
                    return std::any_of(facts.begin(), facts.end(),
                                       [&](const usecase::Fact& f) { return f.predicate == p.name; });
                };
                if (uses(changes.add) || uses(changes.del)) origin.edges.push_back(e.id);
            }
            bundle_.manifest.predicates.push_back(std::move(origin));
        }
        for (const auto& s : u_.states) {
            if (!s.checkpoint) continue;
            std::string name = pddl_name("checkpoint_" + s.id.str());
            while (predicate_ids_.count(name)) name += "_";
            checkpoint_predicates_[s.id.str()] = pddl::PredicateId(d.predicates.size());
            predicate_ids_[name] = pddl::PredicateId(d.predicates.size());
            d.predicates.push_back(pddl::Predicate{name, {}, s.span});
            PredicateOrigin origin;
            origin.predicate = name;
            origin.generated = true;
            origin.states.push_back(s.id);
            bundle_.manifest.predicates.push_back(std::move(origin));
        }
        for (const auto& f : u_.functions) {
            function_ids_[f.name] = pddl::FunctionId(d.functions.size());
            d.functions.push_back(pddl::Function{f.name, variables(f), f.span});
        }
    }

    pddl::TypeId type_of(const std::string& name) const {
        auto it = type_ids_.find(name.empty() ? "object" : name);
        return it == type_ids_.end() ? pddl::TypeId(0) : it->second;
    }

    // ------------------------------------------------------------ terms
    pddl::Term term(const lifting::Arg& a) const {
        if (a.parameter) return pddl::Term::variable(pddl::VariableId(a.index));
        return pddl::Term::object(constant_ids_.at(a.constant));
    }

    std::vector<pddl::Term> terms(const std::vector<lifting::Arg>& args) const {
        std::vector<pddl::Term> out;
        for (const auto& a : args) out.push_back(term(a));
        return out;
    }

    // A number, or the function over `args` (terms of the domain or objects of a problem).
    pddl::ExpressionId numeric_expression(pddl::Formulas& formulas, bool is_number, double number,
                                          const std::string& function, std::vector<pddl::Term> args) const {
        pddl::ExpressionNode node;
        if (is_number) {
            node.kind = pddl::ExpressionKind::number;
            node.value = number;
        } else {
            node.kind = pddl::ExpressionKind::fluent;
            node.function = function_ids_.at(function);
            node.args = std::move(args);
        }
        return formulas.add(std::move(node));
    }

    pddl::ExpressionId expression(const lifting::Term& t) {
        return numeric_expression(dom().formulas, t.is_number, t.number, t.function, terms(t.args));
    }

    pddl::ConditionId atom_condition(const lifting::Atom& a) {
        pddl::ConditionNode node;
        node.kind = pddl::ConditionKind::atom;
        node.predicate = predicate_ids_.at(a.predicate);
        node.args = terms(a.args);
        node.span = a.span;
        pddl::ConditionId id = dom().formulas.add(std::move(node));
        if (!a.negated) return id;
        pddl::ConditionNode negation;
        negation.kind = pddl::ConditionKind::negation;
        negation.children.push_back(id);
        return dom().formulas.add(std::move(negation));
    }

    pddl::EffectId atom_effect(const lifting::Atom& a, bool add) {
        pddl::EffectNode node;
        node.kind = add ? pddl::EffectKind::add : pddl::EffectKind::del;
        node.predicate = predicate_ids_.at(a.predicate);
        node.args = terms(a.args);
        node.span = a.span;
        return dom().formulas.add(std::move(node));
    }

    pddl::EffectId plain_effect(pddl::PredicateId predicate, bool add) {
        pddl::EffectNode node;
        node.kind = add ? pddl::EffectKind::add : pddl::EffectKind::del;
        node.predicate = predicate;
        return dom().formulas.add(std::move(node));
    }

    // (not (event ...)), quantified over the event's parameters when it has some.
    pddl::ConditionId event_blocker(pddl::Action& action, const usecase::ExogenousEvent& event) {
        const pddl::PredicateId predicate = predicate_ids_.at(event.predicate);
        const auto& params = dom().predicate(predicate).parameters;
        pddl::ConditionNode atom;
        atom.kind = pddl::ConditionKind::atom;
        atom.predicate = predicate;
        std::vector<pddl::VariableId> bound;
        for (const auto& p : params) {
            pddl::VariableId v(action.variables.size());
            action.variables.push_back(pddl::Variable{"?ev" + std::to_string(v.value()), p.types, {}});
            bound.push_back(v);
            atom.args.push_back(pddl::Term::variable(v));
        }
        pddl::ConditionNode negation;
        negation.kind = pddl::ConditionKind::negation;
        negation.children.push_back(dom().formulas.add(std::move(atom)));
        pddl::ConditionId id = dom().formulas.add(std::move(negation));
        if (bound.empty()) return id;
        uses_universal_ = true;
        pddl::ConditionNode forall;
        forall.kind = pddl::ConditionKind::forall;
        forall.bound = bound;
        forall.children.push_back(id);
        return dom().formulas.add(std::move(forall));
    }

    // ---------------------------------------------------------- actions
    void build_actions() {
        // Group edges by action name, in order of first appearance.
        std::vector<std::string> order;
        std::map<std::string, std::vector<std::pair<const usecase::Edge*, Schema>>> groups;
        for (const auto& e : u_.edges) {
            if (!groups.count(e.action)) order.push_back(e.action);
            groups[e.action].emplace_back(&e, lifting::lift_edge(u_, e));
        }
        for (const auto& name : order) {
            auto& group = groups[name];
            if (!consistent(group)) {
                // Arrows that differ only where one names a fixed object and another a
                // parameter still make one action: the fixed object becomes an argument.
                std::vector<std::pair<const usecase::Edge*, Schema>> relifted;
                for (const auto& [edge, schema] : group)
                    relifted.emplace_back(edge, lifting::lift_edge(u_, *edge, false));
                if (!consistent(relifted)) {
                    report_conflicts(group);
                    continue;
                }
                group = std::move(relifted);
            }
            add_action(name, group);
        }
    }

    static bool consistent(const std::vector<std::pair<const usecase::Edge*, Schema>>& group) {
        const auto reference = group.front().second.canonical_lines();
        return std::all_of(group.begin() + 1, group.end(),
                           [&](const auto& member) { return member.second.canonical_lines() == reference; });
    }

    void report_conflicts(const std::vector<std::pair<const usecase::Edge*, Schema>>& group) {
        const auto& [first_edge, first] = group.front();
        const auto reference = first.canonical_lines();
        for (std::size_t i = 1; i < group.size(); ++i) {
            const auto& [edge, schema] = group[i];
            const auto lines = schema.canonical_lines();
            if (lines != reference) report_conflict(*first_edge, reference, *edge, lines);
        }
    }

    void report_conflict(const usecase::Edge& a, const std::vector<std::string>& la, const usecase::Edge& b,
                         const std::vector<std::string>& lb) {
        Diagnostic& d =
            d_.error("compiler.conflicting-schema", b.action_span.known() ? b.action_span : b.span,
                     "actions '" + a.id.str() + "' and '" + b.id.str() + "' are both named '" + a.action +
                         "' but derive different PDDL actions");
        d.element = b.id.str();
        d.notes.push_back("'" + a.id.str() + "' is at " + a.span.to_string());
        for (const auto& line : la) {
            if (std::find(lb.begin(), lb.end(), line) == lb.end())
                d.notes.push_back("only '" + a.id.str() + "' " + line);
        }
        for (const auto& line : lb) {
            if (std::find(la.begin(), la.end(), line) == la.end())
                d.notes.push_back("only '" + b.id.str() + "' " + line);
        }
        d.notes.push_back("give the edges different names, or make their states and changes match");
    }

    void add_action(const std::string& name,
                    const std::vector<std::pair<const usecase::Edge*, Schema>>& group) {
        const Schema& s = group.front().second;
        pddl::Action action;
        action.name = name;
        action.span = group.front().first->span;
        for (std::size_t i = 0; i < s.parameter_names.size(); ++i) {
            action.variables.push_back(
                pddl::Variable{s.parameter_names[i], {type_of(s.parameter_types[i])}, {}});
        }
        action.parameter_count = action.variables.size();

        ActionOrigin origin;
        origin.action = name;
        origin.kind = s.handler ? ActionKind::handler : ActionKind::nominal;
        for (std::size_t i = 0; i < s.parameter_names.size(); ++i) {
            origin.parameters.emplace_back(s.parameter_names[i], s.parameter_types[i]);
        }
        origin.bookkeeping = true;
        for (const auto& [edge, schema] : group) {
            origin.edges.push_back(EdgeBinding{edge->id, edge->source, edge->target, schema.arguments});
            origin.bookkeeping = origin.bookkeeping && edge->bookkeeping;
        }

        pddl::ConditionNode pre;
        pre.kind = pddl::ConditionKind::conjunction;
        for (const auto& a : s.preconditions) {
            if (a.negated) uses_negative_ = true;
            pre.children.push_back(atom_condition(a));
            origin.preconditions.push_back({s.text(a), a.origin});
        }
        for (const auto& c : s.conditions) {
            pddl::ConditionNode node;
            node.kind = pddl::ConditionKind::compare;
            node.comparator = comparator(c.comparator);
            node.lhs = expression(c.lhs);
            node.rhs = expression(c.rhs);
            pre.children.push_back(dom().formulas.add(std::move(node)));
            origin.preconditions.push_back({s.text(c), c.origin});
            uses_numeric_ = true;
        }
        if (!s.handler) {
            for (const auto& event : u_.events) {
                pre.children.push_back(event_blocker(action, event));
                uses_negative_ = true;
                origin.preconditions.push_back(
                    {"(not (" + event.predicate + " ...))", "event:" + event.predicate});
            }
        }
        action.precondition = dom().formulas.add(std::move(pre));

        pddl::EffectNode eff;
        eff.kind = pddl::EffectKind::conjunction;
        for (const auto& a : s.add) {
            eff.children.push_back(atom_effect(a, true));
            origin.effects.push_back({s.text(a), a.origin});
        }
        for (const auto& a : s.del) {
            eff.children.push_back(atom_effect(a, false));
            origin.effects.push_back({"(not " + s.text(a) + ")", a.origin});
        }
        for (const auto& c : s.numeric) {
            pddl::EffectNode node;
            node.kind = effect_kind(c.kind);
            node.function = function_ids_.at(c.target.function);
            node.args = terms(c.target.args);
            node.value = expression(c.value);
            eff.children.push_back(dom().formulas.add(std::move(node)));
            origin.effects.push_back({s.text(c), c.origin});
            uses_numeric_ = true;
        }
        if (s.checkpoint) {
            const std::string& cp = s.checkpoint->str();
            for (const auto& [state, predicate] : checkpoint_predicates_) {
                const bool reached = state == cp;
                eff.children.push_back(plain_effect(predicate, reached));
                const std::string text = "(" + dom().predicate(predicate).name + ")";
                origin.effects.push_back({reached ? text : "(not " + text + ")", "checkpoint:" + cp});
            }
        }
        action.effect = dom().formulas.add(std::move(eff));
        dom().actions.push_back(std::move(action));
        bundle_.manifest.actions.push_back(std::move(origin));
    }

    // ------------------------------------------------------- recoveries
    // Edges reachable from `checkpoint` without leaving through another checkpoint.
    std::vector<const usecase::Edge*> segment(const usecase::StateId& checkpoint) const {
        std::vector<const usecase::Edge*> edges;
        std::set<usecase::StateId> visited = {checkpoint};
        std::vector<usecase::StateId> queue = {checkpoint};
        // Breadth first, so that edges come in flow order from the checkpoint.
        for (std::size_t next = 0; next < queue.size(); ++next) {
            const usecase::StateId state = queue[next];
            for (const auto& e : u_.edges) {
                if (e.source != state) continue;
                edges.push_back(&e);
                const usecase::PartialState* target = u_.find_state(e.target);
                if (target == nullptr || target->checkpoint || !visited.insert(e.target).second) continue;
                queue.push_back(e.target);
            }
        }
        return edges;
    }

    static bool is_checkpoint_fact(const usecase::PartialState& checkpoint, const usecase::Fact& fact) {
        return std::any_of(checkpoint.facts.begin(), checkpoint.facts.end(),
                           [&](const usecase::Fact& c) { return !c.negated && c.same_atom(fact); });
    }

    bool over_constants(const usecase::Fact& fact) const {
        return std::all_of(fact.args.begin(), fact.args.end(), [&](const std::string& a) {
            const usecase::ObjectDecl* object = u_.find_object(a);
            return object != nullptr && object->fixed;
        });
    }

    // Some arrow adds a fact of this predicate; predicates an arrow replaces (adds and
    // deletes, as a move does with the location) are recorded in `replaced`.
    bool achieved_by_some_edge(const usecase::Fact& fact, std::set<std::string>& replaced) const {
        bool achieved = false;
        for (const auto& e : u_.edges) {
            const auto changes = usecase::effective_changes(u_, e);
            for (const auto& f : changes.add) {
                if (f.predicate != fact.predicate) continue;
                achieved = true;
                if (std::any_of(changes.del.begin(), changes.del.end(),
                                [&](const usecase::Fact& d) { return d.predicate == f.predicate; }))
                    replaced.insert(f.predicate);
            }
        }
        return achieved;
    }

    void build_recoveries() {
        for (const auto& event : u_.events) {
            if (event.recovery != usecase::Recovery::checkpoint) continue;
            for (const auto& state : u_.states) {
                if (state.checkpoint) add_recovery(event, state);
            }
        }
    }

    void add_recovery(const usecase::ExogenousEvent& event, const usecase::PartialState& checkpoint) {
        const auto edges = segment(checkpoint.id);
        // What the flow changed since the checkpoint, by each fact's first change in flow
        // order: first added, it did not hold at the checkpoint and is deleted; first
        // deleted, it held and is added back. Values that an edge replaces (it adds and
        // deletes the same predicate, as a move does with the robot's location) stay as
        // observed.
        std::set<std::string> replaced;
        std::vector<usecase::Fact> added;
        std::vector<usecase::Fact> restored;
        std::set<std::string> seen;
        for (const auto* e : edges) {
            const auto changes = usecase::effective_changes(u_, *e);
            for (const auto& f : changes.add) {
                if (std::any_of(changes.del.begin(), changes.del.end(),
                                [&](const usecase::Fact& d) { return d.predicate == f.predicate; }))
                    replaced.insert(f.predicate);
            }
            for (const auto& f : changes.del) {
                if (seen.insert(f.text()).second) restored.push_back(f);
            }
            for (const auto& f : changes.add) {
                if (seen.insert(f.text()).second) added.push_back(f);
            }
        }
        pddl::Action action;
        std::string name = pddl_name("recover_" + checkpoint.id.str() + "_after_" + event.predicate);
        while (dom().find_action(name)) name += "_";
        action.name = name;
        action.span = checkpoint.span;
        ActionOrigin origin;
        origin.action = name;
        origin.kind = ActionKind::recovery;
        origin.checkpoint = checkpoint.id;
        origin.event = event.predicate;
        const std::string from = "checkpoint:" + checkpoint.id.str();

        const pddl::PredicateId event_predicate = predicate_ids_.at(event.predicate);
        std::vector<pddl::Term> event_args;
        std::string event_text = "(" + event.predicate;
        for (const auto& p : dom().predicate(event_predicate).parameters) {
            event_args.push_back(pddl::Term::variable(pddl::VariableId(action.variables.size())));
            action.variables.push_back(p);
            origin.parameters.emplace_back(p.name, dom().type(p.types.front()).name);
            event_text += " " + p.name;
        }
        event_text += ")";
        action.parameter_count = action.variables.size();

        pddl::ConditionNode pre;
        pre.kind = pddl::ConditionKind::conjunction;
        pddl::ConditionNode event_atom;
        event_atom.kind = pddl::ConditionKind::atom;
        event_atom.predicate = event_predicate;
        event_atom.args = event_args;
        pre.children.push_back(dom().formulas.add(event_atom));
        origin.preconditions.push_back({event_text, "event:" + event.predicate});
        const pddl::PredicateId reached = checkpoint_predicates_.at(checkpoint.id.str());
        pddl::ConditionNode reached_atom;
        reached_atom.kind = pddl::ConditionKind::atom;
        reached_atom.predicate = reached;
        pre.children.push_back(dom().formulas.add(reached_atom));
        origin.preconditions.push_back({"(" + dom().predicate(reached).name + ")", from});
        action.precondition = dom().formulas.add(std::move(pre));

        pddl::EffectNode eff;
        eff.kind = pddl::EffectKind::conjunction;
        pddl::EffectNode clear;
        clear.kind = pddl::EffectKind::del;
        clear.predicate = event_predicate;
        clear.args = event_args;
        eff.children.push_back(dom().formulas.add(clear));
        origin.effects.push_back({"(not " + event_text + ")", "event:" + event.predicate});
        const bool keep = checkpoint.checkpoint_recovery == usecase::CheckpointRecovery::keep;
        if (!keep) {
            // Re-achieve: the checkpoint's facts that the flow achieves go too (the ones no arrow
            // adds are static, the use case's ground truth, and stay).
            for (const auto& c : checkpoint.facts) {
                if (!c.negated && achieved_by_some_edge(c, replaced)) added.push_back(c);
            }
        }
        std::set<std::string> done;
        for (const auto& f : added) {
            // Keep: facts of the checkpoint itself hold for the restart, so they stay.
            const bool at_checkpoint = is_checkpoint_fact(checkpoint, f);
            if ((keep && at_checkpoint) || replaced.count(f.predicate) || u_.find_event(f.predicate))
                continue;
            // Every non-fixed argument is quantified: the restart must not depend on a binding choice.
            pddl::EffectNode del;
            del.kind = pddl::EffectKind::del;
            del.predicate = predicate_ids_.at(f.predicate);
            std::vector<pddl::VariableId> bound;
            std::string text = "(" + f.predicate;
            const auto& params = dom().predicate(del.predicate).parameters;
            for (std::size_t i = 0; i < f.args.size(); ++i) {
                const usecase::ObjectDecl* object = u_.find_object(f.args[i]);
                if (object != nullptr && object->fixed) {
                    del.args.push_back(pddl::Term::object(constant_ids_.at(f.args[i])));
                    text += " " + f.args[i];
                    continue;
                }
                pddl::VariableId v(action.variables.size());
                action.variables.push_back(
                    pddl::Variable{"?rv" + std::to_string(v.value()), params[i].types, {}});
                bound.push_back(v);
                del.args.push_back(pddl::Term::variable(v));
                text += " *";
            }
            text += ")";
            if (!done.insert(text).second) {
                action.variables.resize(action.variables.size() - bound.size());
                continue;
            }
            pddl::EffectId id = dom().formulas.add(std::move(del));
            if (!bound.empty()) {
                pddl::EffectNode forall;
                forall.kind = pddl::EffectKind::forall;
                forall.bound = bound;
                forall.children.push_back(id);
                id = dom().formulas.add(std::move(forall));
                uses_conditional_ = true;
            }
            eff.children.push_back(id);
            origin.effects.push_back({"(not " + text + ")", from});
        }
        for (const auto& f : restored) {
            if (!keep && is_checkpoint_fact(checkpoint, f)) continue;  // re-achieved, not restored
            if (replaced.count(f.predicate) || u_.find_event(f.predicate) || !over_constants(f)) continue;
            // Only facts over fixed objects (or none) can be added back: the others name
            // objects the recovery does not bind, and stay as observed.
            pddl::EffectNode add;
            add.kind = pddl::EffectKind::add;
            add.predicate = predicate_ids_.at(f.predicate);
            for (const auto& a : f.args) add.args.push_back(pddl::Term::object(constant_ids_.at(a)));
            eff.children.push_back(dom().formulas.add(std::move(add)));
            origin.effects.push_back({f.text(), from});
        }
        action.effect = dom().formulas.add(std::move(eff));
        dom().actions.push_back(std::move(action));
        bundle_.manifest.actions.push_back(std::move(origin));
    }

    // ---------------------------------------------------------- problems
    pddl::GroundAtom ground(const usecase::Fact& f, const pddl::Problem& problem) const {
        pddl::GroundAtom atom;
        atom.predicate = predicate_ids_.at(f.predicate);
        for (const auto& a : f.args) atom.args.push_back(*problem.find_object(a));
        atom.span = f.span;
        return atom;
    }

    void build_problems() {
        std::set<std::string> files;
        for (const auto& p : u_.problems) {
            CompiledProblem compiled;
            compiled.name = p.id.str();
            compiled.file = "problem-" + pddl_name(p.id.str()) + ".pddl";
            while (!files.insert(compiled.file).second) compiled.file.insert(compiled.file.size() - 5, "_");
            pddl::Problem& problem = compiled.problem;
            problem.name = pddl_name(p.id.str());
            problem.domain_name = dom().name;
            problem.file = compiled.file;
            problem.span = p.span;
            problem.objects = dom().constants;
            problem.constant_count = dom().constants.size();
            for (const auto& o : u_.objects) {
                if (!o.fixed) problem.objects.push_back(pddl::Object{o.name, {type_of(o.type)}, o.span});
            }
            for (const auto& f : p.init) problem.init.push_back(ground(f, problem));
            for (const auto& v : p.init_values) {
                pddl::FluentValue value;
                value.function = function_ids_.at(v.target.function);
                for (const auto& a : v.target.args) value.args.push_back(*problem.find_object(a));
                value.value = v.value;
                value.span = v.span;
                problem.init_fluents.push_back(std::move(value));
            }
            problem.goal = goal(problem, p.goals, p.goal_conditions);
            if (p.metric) {
                pddl::ExpressionNode node;
                node.kind = pddl::ExpressionKind::fluent;
                node.function = function_ids_.at(p.metric->expression.function);
                for (const auto& a : p.metric->expression.args) {
                    node.args.push_back(pddl::Term::object(*problem.find_object(a)));
                }
                pddl::Metric metric;
                metric.minimize = p.metric->minimize;
                metric.expression = problem.formulas.add(std::move(node));
                metric.span = p.metric->span;
                problem.metric = metric;
                uses_numeric_ = true;
            }
            if (!p.init_values.empty()) uses_numeric_ = true;
            bundle_.manifest.problems.emplace_back(compiled.name, compiled.file);
            bundle_.problems.push_back(std::move(compiled));
        }
        if (u_.fallback && !bundle_.problems.empty()) {
            for (const auto& f : u_.fallback->goals) {
                if (f.negated) continue;
                bundle_.fallback.push_back(ground(f, bundle_.problems.front().problem));
                bundle_.manifest.fallback.push_back(f.text());
            }
        } else if (u_.fallback) {
            for (const auto& f : u_.fallback->goals) bundle_.manifest.fallback.push_back(f.text());
        }
        if (u_.fallback) {
            for (const auto& c : u_.fallback->conditions) {
                auto normal = fallback_condition(c);
                if (!normal) continue;
                bundle_.fallback_conditions.push_back(*normal);
                bundle_.manifest.fallback.push_back(normal->text());
                uses_numeric_ = true;
            }
        }
    }

    // The executor pursues a fallback with the planner's numeric goals, one
    // function against a number: "(< 20 (f))" is turned into "(> (f) 20)",
    // two functions or two numbers are refused.
    std::optional<usecase::NumericCondition> fallback_condition(const usecase::NumericCondition& c) {
        if (!c.lhs.is_number && c.rhs.is_number) return c;
        if (c.lhs.is_number && !c.rhs.is_number) {
            usecase::NumericCondition flipped = c;
            std::swap(flipped.lhs, flipped.rhs);
            switch (c.comparator) {
                case usecase::Comparator::less: flipped.comparator = usecase::Comparator::greater; break;
                case usecase::Comparator::less_equal:
                    flipped.comparator = usecase::Comparator::greater_equal;
                    break;
                case usecase::Comparator::greater_equal:
                    flipped.comparator = usecase::Comparator::less_equal;
                    break;
                case usecase::Comparator::greater: flipped.comparator = usecase::Comparator::less; break;
                case usecase::Comparator::equal: break;
            }
            return flipped;
        }
        Diagnostic& d =
            d_.error("compiler.fallback-numeric-goal", c.span,
                     "the fallback goal " + c.text() + " must compare one function with a number");
        d.element = "fallback";
        d.notes.push_back("for example (>= (battery_level) 20)");
        return std::nullopt;
    }

    pddl::ExpressionId ground_expression(const usecase::NumericTerm& t, pddl::Problem& problem) const {
        std::vector<pddl::Term> args;
        for (const auto& a : t.args) args.push_back(pddl::Term::object(*problem.find_object(a)));
        return numeric_expression(problem.formulas, t.is_number, t.number, t.function, std::move(args));
    }

    pddl::ConditionId goal(pddl::Problem& problem, const std::vector<usecase::Fact>& goals,
                           const std::vector<usecase::NumericCondition>& conditions) {
        pddl::ConditionNode conj;
        conj.kind = pddl::ConditionKind::conjunction;
        for (const auto& f : goals) {
            const pddl::GroundAtom atom = ground(f, problem);
            pddl::ConditionNode node;
            node.kind = pddl::ConditionKind::atom;
            node.predicate = atom.predicate;
            for (auto o : atom.args) node.args.push_back(pddl::Term::object(o));
            node.span = f.span;
            pddl::ConditionId id = problem.formulas.add(std::move(node));
            if (f.negated) {
                pddl::ConditionNode negation;
                negation.kind = pddl::ConditionKind::negation;
                negation.children.push_back(id);
                id = problem.formulas.add(std::move(negation));
                uses_negative_ = true;
            }
            conj.children.push_back(id);
        }
        // After the facts: reachability reports goals by their place among the facts.
        for (const auto& c : conditions) {
            pddl::ConditionNode node;
            node.kind = pddl::ConditionKind::compare;
            node.comparator = comparator(c.comparator);
            node.lhs = ground_expression(c.lhs, problem);
            node.rhs = ground_expression(c.rhs, problem);
            node.span = c.span;
            conj.children.push_back(problem.formulas.add(std::move(node)));
            uses_numeric_ = true;
        }
        return problem.formulas.add(std::move(conj));
    }

    void declare_requirements() {
        pddl::Requirements& r = dom().requirements;
        r.add(pddl::Requirement::strips);
        if (dom().types.size() > 1) r.add(pddl::Requirement::typing);
        if (uses_negative_) r.add(pddl::Requirement::negative_preconditions);
        if (uses_universal_) r.add(pddl::Requirement::universal_preconditions);
        if (uses_conditional_) r.add(pddl::Requirement::conditional_effects);
        if (uses_numeric_ || !dom().functions.empty()) r.add(pddl::Requirement::fluents);
    }

    void check_reachability() {
        std::vector<bool> ever(dom().actions.size(), false);
        // A problem with no start facts is a start not written yet (a new use case's
        // empty `main`): what can never apply is only said once some start exists.
        bool any_start = false;
        for (std::size_t i = 0; i < bundle_.problems.size(); ++i) {
            const ReachabilityReport report = relaxed_reachability(dom(), bundle_.problems[i].problem);
            const usecase::Problem& problem = u_.problems[i];
            if (!problem.init.empty() || !problem.init_values.empty()) {
                any_start = true;
                for (std::size_t a = 0; a < ever.size(); ++a) ever[a] = ever[a] || report.applicable[a];
            }
            for (auto& diagnostic : unreachable_goal_diagnostics(report, u_.problems[i]))
                d_.add(std::move(diagnostic));
        }
        if (!any_start) return;
        for (std::size_t a = 0; a < ever.size(); ++a) {
            const ActionOrigin& origin = bundle_.manifest.actions[a];
            // Handlers and recoveries wait for an event, which no initial state holds.
            if (ever[a] || origin.kind != ActionKind::nominal) continue;
            const usecase::Edge* edge = u_.find_edge(origin.edges.front().edge);
            Diagnostic& d = d_.warning("compiler.action-never-applies", edge->span,
                                       "action '" + origin.action + "' can never apply in any problem");
            d.element = edge->id.str();
            d.notes.push_back("no sequence of actions makes the facts of state '" + edge->source.str() +
                              "' true");
        }
    }

    // ------------------------------------------------------------- rules
    static std::string rule_head(const ActionOrigin& origin) {
        std::string params;
        for (const auto& [p, t] : origin.parameters) params += (params.empty() ? "" : ", ") + p.substr(1);
        return "High: " + origin.action + "(" + params + ")";
    }

    // Lows bind `$name` by the head's positions, so each head parameter must
    // be the compiled parameter at its place: by name (`point2` for ?point2)
    // or by type (`point` for the one ?point1 - point). A name that belongs
    // to another place is a misordered head, which would send the wrong object.
    void check_rule_head(const rules::HighToLowRule& rule, const ActionOrigin& origin) {
        for (std::size_t i = 0; i < rule.parameters.size(); ++i) {
            const std::string& written = rule.parameters[i];
            // Plain references, not a structured binding: clang 14 cannot capture those in a lambda.
            const std::string& name = origin.parameters[i].first;
            const std::string& type = origin.parameters[i].second;
            if (to_lower(written) == to_lower(name.substr(1))) continue;
            const bool names_other =
                std::any_of(origin.parameters.begin(), origin.parameters.end(),
                            [&](const auto& p) { return to_lower(p.first.substr(1)) == to_lower(written); });
            const auto of_type = std::count_if(origin.parameters.begin(), origin.parameters.end(),
                                               [&](const auto& p) { return p.second == type; });
            if (!names_other && to_lower(written) == to_lower(type) && of_type == 1) continue;
            std::string message = "the rule for '" + rule.action + "' names '" + written + "' as parameter " +
                                  std::to_string(i + 1) + ", where the action has " + name.substr(1) +
                                  " (a " + type + ")";
            if (names_other) message += "; '" + written + "' is another of its parameters";
            Diagnostic& d = d_.error("compiler.rule-head-mismatch", rule.span, message);
            d.element = "rules.high_to_low";
            d.notes.push_back("the action's parameters, in order: write " + rule_head(origin));
            d.notes.push_back(
                "a parameter is named as in the action, or by its type when only one has that type");
            return;
        }
    }

    void check_rules() {
        const auto& h2l = u_.rules.high_to_low.high_to_low;
        for (const auto& origin : bundle_.manifest.actions) {
            const pddl::Action& action =
                *std::find_if(dom().actions.begin(), dom().actions.end(),
                              [&](const pddl::Action& a) { return a.name == origin.action; });
            bool found = false;
            for (const auto& rule : h2l) {
                if (to_lower(rule.action) != origin.action) continue;
                found = true;
                if (rule.parameters.size() != action.parameter_count) {
                    Diagnostic& d = d_.error(
                        "compiler.rule-arity", rule.span,
                        "the rule for '" + rule.action + "' names " + std::to_string(rule.parameters.size()) +
                            " parameter(s), the action has " + std::to_string(action.parameter_count));
                    d.element = "rules.high_to_low";
                    d.notes.push_back("write " + rule_head(origin));
                } else {
                    check_rule_head(rule, origin);
                }
            }
            if (!found && origin.kind != ActionKind::recovery && !origin.bookkeeping) {
                const usecase::Edge* edge = u_.find_edge(origin.edges.front().edge);
                Diagnostic& d = d_.warning(
                    "compiler.missing-rule", edge->action_span.known() ? edge->action_span : edge->span,
                    "action '" + origin.action +
                        "' has no high-to-low rule: a run will not start until it has one");
                d.element = edge->id.str();
                d.notes.push_back(
                    "add a rule `" + rule_head(origin) +
                    "`, or mark the action `bookkeeping: true` if the robot has nothing to do for it");
            }
        }
        if (robot_ == nullptr) {
            d_.warning("compiler.no-robot", u_.span,
                       "no robot profile: rules are not checked against the robot")
                .element = u_.robot;
            return;
        }
        rules::RuleSet merged = u_.rules.high_to_low;
        merged.low_to_high = u_.rules.low_to_high.low_to_high;
        rules::CheckOptions check;
        check.report_unused = options_.unused_catalogue;
        // What the executor binds `$name` to in low-to-high effects: a type (the one object
        // of that type the plan uses) or an action parameter.
        std::vector<std::string> bindings;
        for (const auto& t : dom().types) bindings.push_back(t.name);
        for (const auto& a : dom().actions) {
            for (std::size_t i = 0; i < a.parameter_count; ++i)
                bindings.push_back(a.variables[i].name.substr(1));
        }
        check.bindings = std::move(bindings);
        for (auto diagnostic : rules::check_rules(merged, robot_->catalogue, check)) {
            if (diagnostic.element.empty()) diagnostic.element = "rules";
            d_.add(std::move(diagnostic));
        }
    }

    const UseCase& u_;
    const usecase::RobotProfile* robot_;
    Options options_;
    DiagnosticList d_;
    Bundle bundle_;
    std::map<std::string, pddl::TypeId> type_ids_;
    std::map<std::string, pddl::ObjectId> constant_ids_;
    std::map<std::string, pddl::PredicateId> predicate_ids_;
    std::map<std::string, pddl::FunctionId> function_ids_;
    std::map<std::string, pddl::PredicateId> checkpoint_predicates_;  // state id -> generated fact
    bool uses_negative_ = false;
    bool uses_universal_ = false;
    bool uses_conditional_ = false;
    bool uses_numeric_ = false;
};

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

}  // namespace

Result<Bundle> compile(const UseCase& use_case, const usecase::RobotProfile* robot, const Options& options) {
    if (options.extension.empty()) return Compiler(use_case, robot, options).run();
    UseCase extended = use_case;
    DiagnosticList diagnostics = usecase::extend_problem(extended, options.extension);
    if (diagnostics.has_errors()) return Result<Bundle>(std::move(diagnostics));
    auto result = Compiler(extended, robot, options).run();
    diagnostics.append(result.diagnostics());
    if (!result.ok()) return Result<Bundle>(std::move(diagnostics));
    return Result<Bundle>(std::move(result).value(), std::move(diagnostics));
}

Result<Bundle> compile_file(const std::string& use_case_path, const std::string& robot_dir,
                            const Options& options) {
    auto read = usecase::read_use_case_file(use_case_path);
    if (!read.ok()) return Result<Bundle>(read.diagnostics());
    DiagnosticList diagnostics = read.diagnostics();
    const UseCase& use_case = read.value();
    namespace fs = std::filesystem;
    std::string folder = robot_dir;
    if (folder.empty()) {
        folder = (fs::path(use_case_path).parent_path() / ".." / "robots" / use_case.robot)
                     .lexically_normal()
                     .string();
    }
    std::optional<usecase::RobotProfile> robot;
    if (!use_case.robot.empty()) {
        auto profile = usecase::read_robot_profile(folder);
        diagnostics.append(profile.diagnostics());
        if (!profile.ok()) {
            Diagnostic& d = diagnostics.error("compiler.robot-unavailable", use_case.span,
                                              "cannot read robot '" + use_case.robot + "' from " + folder);
            d.element = use_case.robot;
            d.notes.push_back("pass --robot-dir to name the robot's folder");
        } else {
            robot = std::move(profile.value());
        }
    }
    // Without its robot the use case is still checked, so every error shows at once.
    auto result = compile(use_case, robot ? &*robot : nullptr, options);
    for (const auto& d : result.diagnostics()) {
        if (d.code == "compiler.no-robot" && diagnostics.has_errors()) continue;
        diagnostics.add(d);
    }
    if (!result.ok() || diagnostics.has_errors()) return Result<Bundle>(std::move(diagnostics));
    Bundle bundle = std::move(result.value());
    auto& sources = bundle.manifest.sources;
    sources.clear();
    sources.push_back({"use case", use_case_path, content_hash(read_text(use_case_path))});
    if (robot) {
        const auto& f = robot->files;
        for (const auto& [role, path] :
             std::vector<std::pair<std::string, std::string>>{{"robot.yaml", f.robot_yaml},
                                                              {"LowActions.csv", f.low_actions},
                                                              {"Variables.csv", f.variables},
                                                              {"Speech.csv", f.speech},
                                                              {"Animations.csv", f.animations}}) {
            if (!path.empty()) sources.push_back({role, path, content_hash(read_text(path))});
        }
    }
    bundle.diagnostics = diagnostics;
    return Result<Bundle>(std::move(bundle), std::move(diagnostics));
}

}  // namespace optio::compiler
