#include "pddl/reader.h"

#include <algorithm>
#include <array>
#include <map>

#include "core/file.h"
#include "core/text.h"
#include "pddl/reading/memory.h"
#include "pddl/reading/parser.h"

namespace optio::pddl {

namespace {

using reading::FormulaScope;
using reading::Token;
using reading::TokenKind;

class DomainParser : public reading::Parser {
public:
    DomainParser(std::string_view text, std::string file) : Parser(text, std::move(file)) {
        domain_ = &result_;
        building_ = &result_;
        objects_ = &result_.constants;
        objects_are_constants_ = true;
        Type object;
        object.name = "object";
        result_.types.push_back(object);
        type_index_.emplace("object", 0);
    }

    Domain parse() {
        result_.file = file_;
        const Token open = open_define("'(define (domain NAME) ...)'");
        result_.span = span(open);
        expect_keyword("define");
        expect_open("'(domain NAME)'");
        const Token kind = expect(TokenKind::name, "'domain'");
        if (is_keyword(kind, "problem")) {
            Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.expected-domain", kind,
                                             "this file defines a problem, a domain was expected");
            throw DiagnosticError(std::move(d));
        }
        if (!is_keyword(kind, "domain")) syntax_error(kind, "'domain'");
        result_.name = std::string(folded(expect(TokenKind::name, "the domain name").text));
        element_ = "domain " + result_.name;
        expect_close("')' after the domain name");
        bool seen_requirements = false, seen_types = false, seen_constants = false, seen_predicates = false,
             seen_functions = false;
        while (lexer_.peek().kind == TokenKind::open) {
            expect_open("'('");
            const Token section = expect(TokenKind::name, "a section such as ':predicates' or ':action'");
            const std::string key(folded(section.text));
            auto once = [&](bool& seen) {
                if (seen) error("pddl.duplicate-section", section, "section '" + key + "' appears twice");
                seen = true;
            };
            if (key == ":requirements") {
                once(seen_requirements);
                requirements();
            } else if (key == ":types") {
                once(seen_types);
                types(section);
            } else if (key == ":constants") {
                once(seen_constants);
                constants();
            } else if (key == ":predicates") {
                once(seen_predicates);
                predicates();
            } else if (key == ":functions") {
                once(seen_functions);
                functions(section);
            } else if (key == ":action") {
                action();
            } else if (key == ":durative-action") {
                unsupported(section, "durative action ':durative-action'");
            } else if (key == ":derived") {
                derived(section);
            } else if (key == ":axiom") {
                // The IPC-1998 (PDDL 1.2) form (:axiom :vars :context :implies).
                unsupported(section, "the PDDL 1.2 derived predicate ':axiom' (write it as ':derived')");
            } else if (key == ":constraints") {
                unsupported(section, "':constraints'");
            } else {
                Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.unknown-section", section,
                                                 "unknown domain section '" + key + "'");
                suggest(d, key,
                        {":requirements", ":types", ":constants", ":predicates", ":functions", ":action"});
                d.element = element_;
                throw DiagnosticError(std::move(d));
            }
            close_of(key);
            element_ = "domain " + result_.name;
        }
        expect_close("')' closing the domain definition, or '(' starting a section");
        check_end("domain definition");
        check_axioms();
        result_.requirements = requirements_;
        return std::move(result_);
    }

private:
    void requirements() {
        for (const auto& entry : requirement_list()) result_.requirement_spans.push_back(span(entry.first));
    }

    void types(const Token& section) {
        element_ = "domain " + result_.name + " :types";
        need(Requirement::typing, section, "':types'");
        // Names declared in this section (object and implicitly declared parents may be named again).
        std::vector<bool> declared(1, true);
        std::vector<Token> pending;
        std::vector<Token> type_tokens(1, section);
        auto remember = [&](std::size_t index, const Token& token) {
            if (type_tokens.size() <= index) type_tokens.resize(index + 1, section);
            type_tokens[index] = token;
        };
        auto declare = [&](const Token& token, TypeId parent) {
            const std::string name(folded(token.text));
            if (name == "object") {
                if (parent != TypeId(0))
                    error("pddl.cyclic-type", token, "the root type 'object' cannot have a supertype");
                return;
            }
            if (auto found = type_index_.find(name)) {
                const std::size_t index = *found;
                declared.resize(result_.types.size(), false);
                Type& type = result_.types[index];
                if (!declared[index]) {  // was implicitly declared as a supertype
                    declared[index] = true;
                    remember(index, token);
                    type.parents = {parent};
                    type.span = span(token);
                    return;
                }
                // Declared again: as Fast Downward's translator reads it, the type gets every parent
                // it is given (multiple inheritance); 'object' adds nothing to a declared parent.
                auto& parents = type.parents;
                const bool known = std::find(parents.begin(), parents.end(), parent) != parents.end();
                if (known || parent == TypeId(0)) {
                    Diagnostic& d = warning("pddl.duplicate-type", token,
                                            "type '" + name + "' is declared twice (the repeat is ignored)");
                    d.notes.push_back("first declared at " + type.span.to_string());
                    return;
                }
                if (parents.size() == 1 && parents[0] == TypeId(0)) {
                    parents[0] = parent;  // first declared without a supertype
                } else {
                    parents.push_back(parent);
                    std::string names;
                    for (TypeId p : parents)
                        names += (names.empty() ? "'" : ", '") + result_.types[p.index()].name + "'";
                    Diagnostic& d =
                        warning("pddl.multiple-supertypes", token,
                                "type '" + name + "' is declared under several supertypes: it is a " +
                                    "subtype of each (" + names + ")");
                    d.notes.push_back("first declared at " + type.span.to_string());
                }
                return;
            }
            Type type;
            type.name = name;
            type.parents = {parent};
            type.span = span(token);
            result_.types.push_back(std::move(type));
            type_index_.emplace(name, static_cast<std::uint32_t>(result_.types.size() - 1));
            declared.resize(result_.types.size(), false);
            declared.back() = true;
            remember(result_.types.size() - 1, token);
        };
        while (lexer_.peek().kind != TokenKind::close) {
            const Token token = lexer_.next();
            if (token.kind == TokenKind::name && token.text == "-") {
                if (pending.empty()) syntax_error(token, "a type name before '-'");
                if (lexer_.peek().kind == TokenKind::open)
                    unsupported(lexer_.peek(), "'either' as a supertype");
                const Token parent_token = expect(TokenKind::name, "a supertype name after '-'");
                // '-' lexes as a name; as a type name it would be written back as "- -".
                if (parent_token.text == "-") syntax_error(parent_token, "a supertype name after '-'");
                const auto parent = resolve_type(parent_token, true);
                for (const Token& child : pending) declare(child, parent.value_or(TypeId(0)));
                pending.clear();
                continue;
            }
            if (token.kind != TokenKind::name) syntax_error(token, "a type name");
            // Ids follow the first appearance in the text, so the writer's output reads back identically.
            if (!is_keyword(token, "object")) resolve_type(token, true);
            pending.push_back(token);
        }
        for (const Token& child : pending) declare(child, TypeId(0));
        break_type_cycles(section, type_tokens);
    }

    // Every chain of supertypes must reach object: a type that is its own ancestor is an error,
    // and its parents are cut back to object so that later lookups terminate.
    void break_type_cycles(const Token& section, const std::vector<Token>& type_tokens) {
        const std::size_t count = result_.types.size();
        // 0 = not visited, 1 = on the current path, 2 = done. Iterative depth-first search.
        std::vector<char> state(count, 0);
        state[0] = 2;
        for (std::size_t root = 1; root < count; ++root) {
            if (state[root] != 0) continue;
            std::vector<std::pair<std::size_t, std::size_t>> stack{{root, 0}};  // type, next parent
            state[root] = 1;
            while (!stack.empty()) {
                auto& [current, next] = stack.back();
                auto& parents = result_.types[current].parents;
                if (next == parents.size()) {
                    state[current] = 2;
                    stack.pop_back();
                    continue;
                }
                const std::size_t parent = parents[next].index();
                if (state[parent] == 1) {  // back to a type on the path: it is its own ancestor
                    const Type& type = result_.types[parent];
                    const Token& where = parent < type_tokens.size() ? type_tokens[parent] : section;
                    error("pddl.cyclic-type", where,
                          "type '" + type.name + "' is its own supertype (cyclic type hierarchy)");
                    parents.erase(parents.begin() + static_cast<std::ptrdiff_t>(next));
                    if (parents.empty()) parents.push_back(TypeId(0));
                    continue;
                }
                ++next;
                if (state[parent] == 0) {
                    state[parent] = 1;
                    stack.emplace_back(parent, 0);
                }
            }
        }
    }

    void constants() {
        element_ = "domain " + result_.name + " :constants";
        for (auto& item : typed_list(TokenKind::name, "a constant name")) {
            if (auto found = object_index_.find(item.name)) {
                Object& first = result_.constants[*found];
                Diagnostic& d = warning(
                    "pddl.duplicate-constant", item.token,
                    "constant '" + item.name + "' is declared twice: it has " + "every type it is given");
                d.notes.push_back("first declared at " + first.span.to_string());
                add_types(first.types, item.types);
                continue;
            }
            object_index_.emplace(item.name, static_cast<std::uint32_t>(result_.constants.size()));
            result_.constants.push_back({std::move(item.name), std::move(item.types), span(item.token)});
        }
    }

    void predicates() {
        element_ = "domain " + result_.name + " :predicates";
        while (lexer_.peek().kind != TokenKind::close) {
            expect_open("'(' starting a predicate declaration");
            const Token name_token = expect(TokenKind::name, "a predicate name");
            Predicate predicate;
            predicate.name = std::string(folded(name_token.text));
            predicate.span = span(name_token);
            predicate.parameters = variable_list("a parameter variable");
            expect_close("')' closing the predicate declaration");
            const auto id = static_cast<std::uint32_t>(result_.predicates.size());
            if (!predicate_index_.emplace(predicate.name, id).second) {
                Diagnostic& d = error("pddl.duplicate-predicate", name_token,
                                      "predicate '" + predicate.name + "' is declared twice");
                d.notes.push_back(
                    "first declared at " +
                    result_.predicates[*predicate_index_.find(predicate.name)].span.to_string());
                continue;
            }
            result_.predicates.push_back(std::move(predicate));
        }
    }

    void functions(const Token& section) {
        element_ = "domain " + result_.name + " :functions";
        bool only_cost = true;
        while (lexer_.peek().kind != TokenKind::close) {
            if (lexer_.peek().kind == TokenKind::name && lexer_.peek().text == "-") {
                lexer_.next();
                const Token type = expect(TokenKind::name, "'number' after '-'");
                if (!is_keyword(type, "number"))
                    unsupported(type, "object fluent (function of type '" + std::string(type.text) + "')");
                continue;
            }
            expect_open("'(' starting a function declaration");
            const Token name_token = expect(TokenKind::name, "a function name");
            Function function;
            function.name = std::string(folded(name_token.text));
            function.span = span(name_token);
            function.parameters = variable_list("a parameter variable");
            expect_close("')' closing the function declaration");
            if (function.name != "total-cost") only_cost = false;
            const auto id = static_cast<std::uint32_t>(result_.functions.size());
            if (!function_index_.emplace(function.name, id).second) {
                Diagnostic& d = error("pddl.duplicate-function", name_token,
                                      "function '" + function.name + "' is declared twice");
                d.notes.push_back("first declared at " +
                                  result_.functions[*function_index_.find(function.name)].span.to_string());
                continue;
            }
            result_.functions.push_back(std::move(function));
        }
        if (!requirements_.allows(Requirement::numeric_fluents) &&
            !(only_cost && requirements_.allows(Requirement::action_costs)) &&
            !requirements_.allows(Requirement::action_costs))
            need(only_cost ? Requirement::action_costs : Requirement::numeric_fluents, section,
                 "':functions'");
    }

    // (:derived (p ?x - t ...) condition): p must be declared in :predicates, with these parameters.
    void derived(const Token& section) {
        need(Requirement::derived_predicates, section, "':derived'");
        expect_open("'(' starting the derived atom");
        const Token head = expect(TokenKind::name, "a predicate name");
        Axiom axiom;
        axiom.span = span(head);
        axiom.actions_before = result_.actions.size();
        element_ = "derived predicate " + std::string(folded(head.text));
        const auto predicate = resolve_predicate(head);
        axiom.variables = variable_list("a parameter variable");
        axiom.parameter_count = axiom.variables.size();
        expect_close("')' closing the derived atom");
        FormulaScope scope;
        scope.formulas = &result_.formulas;
        scope.variables = &axiom.variables;
        for (std::size_t i = 0; i < axiom.variables.size(); ++i)
            scope.visible.emplace_back(axiom.variables[i].name, VariableId(i));
        axiom.condition = condition(scope);
        if (!predicate) return;
        axiom.predicate = *predicate;
        const Predicate& p = result_.predicate(*predicate);
        if (p.parameters.size() != axiom.parameter_count) {
            error("pddl.wrong-arity", head,
                  "predicate '" + p.name + "' takes " + std::to_string(p.parameters.size()) + " argument" +
                      (p.parameters.size() == 1 ? "" : "s") + ", the derived atom has " +
                      std::to_string(axiom.parameter_count));
            return;
        }
        for (std::size_t i = 0; i < axiom.parameter_count; ++i)
            if (!fits(axiom.variables[i].types, p.parameters[i].types, false))
                error("pddl.type-mismatch", head,
                      "parameter " + std::to_string(i + 1) + " of the derived atom '" + p.name +
                          "' is of type " + type_names(axiom.variables[i].types) +
                          ", the predicate declares " + type_names(p.parameters[i].types));
        result_.axioms.push_back(std::move(axiom));
    }

    // No action changes a derived predicate, and the axioms are stratified (no cycle through negation).
    void check_axioms() {
        if (result_.axioms.empty()) return;
        for (const Action& action : result_.actions) {
            std::vector<EffectId> stack{action.effect};  // explicit stack over the effect tree
            while (!stack.empty()) {
                const EffectId id = stack.back();
                stack.pop_back();
                if (!id.valid()) continue;
                const EffectNode& node = result_.formulas.at(id);
                for (EffectId c : node.children) stack.push_back(c);
                if ((node.kind != EffectKind::add && node.kind != EffectKind::del) ||
                    !result_.is_derived(node.predicate))
                    continue;
                Diagnostic d;
                d.code = "pddl.derived-in-effect";
                d.span = node.span;
                d.message = "action '" + action.name + "' changes the derived predicate '" +
                            result_.predicate(node.predicate).name + "' (only its axioms define it)";
                d.element = "action " + action.name;
                diagnostics_.add(std::move(d));
            }
        }
        // Stratified only once every predicate resolved: an unknown one is reported already.
        if (!diagnostics_.has_errors() && axiom_strata(result_).empty()) {
            Diagnostic d;
            d.code = "pddl.unstratified-axioms";
            d.span = result_.axioms.front().span;
            d.message = "the derived predicates depend on themselves through negation (not stratified)";
            d.element = "domain " + result_.name;
            diagnostics_.add(std::move(d));
        }
    }

    void action() {
        const Token name_token = expect(TokenKind::name, "the action name");
        Action action;
        action.name = std::string(folded(name_token.text));
        action.span = span(name_token);
        element_ = "action " + action.name;
        for (const Action& other : result_.actions)
            if (other.name == action.name) {
                Diagnostic& d = error("pddl.duplicate-action", name_token,
                                      "action '" + action.name + "' is declared twice");
                d.notes.push_back("first declared at " + other.span.to_string());
            }
        FormulaScope scope;
        scope.formulas = &result_.formulas;
        scope.variables = &action.variables;
        bool seen_parameters = false, seen_precondition = false, seen_effect = false;
        while (lexer_.peek().kind != TokenKind::close) {
            const Token key_token = expect(TokenKind::name, "':parameters', ':precondition' or ':effect'");
            const std::string key(folded(key_token.text));
            auto once = [&](bool& seen) {
                if (seen)
                    error("pddl.duplicate-section", key_token, "'" + key + "' appears twice in the action");
                seen = true;
            };
            if (key == ":parameters") {
                once(seen_parameters);
                if (!action.variables.empty() || action.precondition.valid() || action.effect.valid())
                    syntax_error(key_token, "':parameters' before ':precondition' and ':effect'");
                expect_open("'(' starting the parameter list");
                action.variables = variable_list("a parameter variable");
                expect_close("')' closing the parameter list");
                action.parameter_count = action.variables.size();
                for (std::size_t i = 0; i < action.variables.size(); ++i)
                    scope.visible.emplace_back(action.variables[i].name, VariableId(i));
            } else if (key == ":vars") {
                // PDDL 1.2 (IPC-1998): variables chosen like parameters. Read as further parameters.
                if (action.precondition.valid() || action.effect.valid())
                    syntax_error(key_token, "':vars' before ':precondition' and ':effect'");
                warning("pddl.vars", key_token,
                        "':vars' (PDDL 1.2) is read as further parameters: plans name them after the "
                        "parameters");
                expect_open("'(' starting the variable list");
                std::vector<Variable> more = variable_list("a variable");
                expect_close("')' closing the variable list");
                for (Variable& v : more) {
                    if (std::any_of(action.variables.begin(), action.variables.end(),
                                    [&](const Variable& p) { return p.name == v.name; }))
                        error("pddl.duplicate-variable", key_token,
                              "variable '" + v.name + "' is declared twice");
                    scope.visible.emplace_back(v.name, VariableId(action.variables.size()));
                    action.variables.push_back(std::move(v));
                }
                action.parameter_count = action.variables.size();
            } else if (key == ":precondition") {
                once(seen_precondition);
                action.precondition = condition(scope);
            } else if (key == ":effect") {
                once(seen_effect);
                action.effect = effect(scope);
            } else if (key == ":duration") {
                unsupported(key_token, "':duration' (durative actions)");
            } else {
                Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.unknown-section", key_token,
                                                 "unknown action part '" + key + "'");
                suggest(d, key, {":parameters", ":precondition", ":effect"});
                d.element = element_;
                throw DiagnosticError(std::move(d));
            }
        }
        result_.actions.push_back(std::move(action));
    }

    Domain result_;
};

class ProblemParser : public reading::Parser {
public:
    ProblemParser(std::string_view text, std::string file, const Domain& domain)
        : Parser(text, std::move(file)) {
        domain_ = &domain;
        objects_ = &result_.objects;
        objects_are_constants_ = false;
        requirements_ = domain.requirements;
        index_domain_tables();
        result_.objects = domain.constants;
        result_.constant_count = domain.constants.size();
        object_index_.reserve(domain.constants.size());
        for (std::size_t i = 0; i < domain.constants.size(); ++i)
            object_index_.emplace(domain.constants[i].name, static_cast<std::uint32_t>(i));
    }

    Problem parse() {
        result_.file = file_;
        const Token open = open_define("'(define (problem NAME) ...)'");
        result_.span = span(open);
        expect_keyword("define");
        expect_open("'(problem NAME)'");
        const Token kind = expect(TokenKind::name, "'problem'");
        if (is_keyword(kind, "domain")) {
            Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.expected-problem", kind,
                                             "this file defines a domain, a problem was expected");
            throw DiagnosticError(std::move(d));
        }
        if (!is_keyword(kind, "problem")) syntax_error(kind, "'problem'");
        result_.name = std::string(folded(expect(TokenKind::name, "the problem name").text));
        element_ = "problem " + result_.name;
        expect_close("')' after the problem name");
        bool seen_domain = false, seen_requirements = false, seen_objects = false, seen_init = false,
             seen_goal = false, seen_metric = false;
        while (lexer_.peek().kind == TokenKind::open) {
            expect_open("'('");
            const Token section = expect(TokenKind::name, "a section such as ':objects' or ':init'");
            const std::string key(folded(section.text));
            auto once = [&](bool& seen) {
                if (seen) error("pddl.duplicate-section", section, "section '" + key + "' appears twice");
                seen = true;
            };
            if (key == ":domain") {
                once(seen_domain);
                const Token name = expect(TokenKind::name, "the domain name");
                result_.domain_name = std::string(folded(name.text));
                if (result_.domain_name != domain_->name) {
                    Diagnostic& d = error("pddl.domain-mismatch", name,
                                          "problem is for domain '" + result_.domain_name +
                                              "', but domain '" + domain_->name + "' was given");
                    if (!domain_->file.empty()) d.notes.push_back("domain read from " + domain_->file);
                }
            } else if (key == ":requirements") {
                once(seen_requirements);
                requirements();
            } else if (key == ":objects") {
                once(seen_objects);
                objects();
            } else if (key == ":init") {
                once(seen_init);
                init();
            } else if (key == ":goal") {
                once(seen_goal);
                goal();
            } else if (key == ":metric") {
                once(seen_metric);
                metric(section);
            } else if (key == ":constraints") {
                unsupported(section, "':constraints'");
            } else {
                Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.unknown-section", section,
                                                 "unknown problem section '" + key + "'");
                suggest(d, key, {":domain", ":requirements", ":objects", ":init", ":goal", ":metric"});
                d.element = element_;
                throw DiagnosticError(std::move(d));
            }
            close_of(key);
            element_ = "problem " + result_.name;
        }
        const Token close = expect_close("')' closing the problem definition, or '(' starting a section");
        if (!seen_domain) error("pddl.missing-section", close, "problem has no '(:domain NAME)' section");
        if (!seen_goal) error("pddl.missing-section", close, "problem has no ':goal' section");
        check_end("problem definition");
        result_.requirements = own_requirements_;
        return std::move(result_);
    }

private:
    void requirements() {
        for (const auto& entry : requirement_list()) own_requirements_.add(entry.second);
    }

    // Straight into the model (no intermediate typed list): problems can declare 10^5+ objects.
    // An object declared again (or a constant of the domain repeated) is one object with every
    // type it is given, as Metric-FF reads it; a warning says so.
    void objects() {
        element_ = "problem " + result_.name + " :objects";
        std::size_t untyped_from = result_.objects.size();
        std::size_t declared_here = 0;  // names read, duplicates included (for "name before '-'")
        std::size_t declared_at_dash = 0;
        std::vector<std::uint32_t> repeated;  // earlier objects named again in the current group
        std::size_t repeats = 0;
        Token first_repeat;
        std::string repeat_message, repeat_note;
        while (lexer_.peek().kind != TokenKind::close) {
            const Token& next = lexer_.peek();
            if (next.kind == TokenKind::name && next.text == "-") {
                const Token dash = lexer_.next();
                need(Requirement::typing, dash, "a typed list");
                if (declared_here == declared_at_dash) syntax_error(dash, "an object name before '-'");
                const std::vector<TypeId> types = type_after_dash(false);
                for (std::size_t i = untyped_from; i < result_.objects.size(); ++i)
                    result_.objects[i].types = types;
                for (std::uint32_t i : repeated) add_types(result_.objects[i].types, types);
                repeated.clear();
                untyped_from = result_.objects.size();
                declared_at_dash = declared_here;
                continue;
            }
            const Token token = expect(TokenKind::name, "an object name");
            ++declared_here;
            if (declared_here == 1) {
                // Room for every name up to the next ')' (the section, or its first '(either'): a
                // cheap word count saves the regrowth of the table and the vector.
                const std::size_t guess = count_words(token.offset);
                result_.objects.reserve(result_.objects.size() + guess);
                reading::prepare_for_writing(result_.objects.data() + result_.objects.size(),
                                             guess * sizeof(Object));
                object_index_.reserve(result_.objects.size() + guess);
            }
            const auto id = static_cast<std::uint32_t>(result_.objects.size());
            const auto [found, inserted] = object_index_.emplace(token.text, id);
            if (!inserted) {
                // One warning for the section (pathways repeats dozens of constants), at the first repeat.
                if (repeats++ == 0) {
                    const Object& first = result_.objects[found];
                    const std::string name(folded(token.text));
                    first_repeat = token;
                    SourceSpan where = first.span;  // objects' spans leave the file to Problem::file
                    if (found >= result_.constant_count) where.file = file_;
                    repeat_message =
                        found < result_.constant_count
                            ? "object '" + name + "' repeats a constant of the domain: it is that constant"
                            : "object '" + name + "' is declared twice: it has every type it is given";
                    repeat_note =
                        (found < result_.constant_count ? "constant declared at " : "first declared at ") +
                        where.to_string();
                }
                if (found < untyped_from) repeated.push_back(found);  // else typed with this group anyway
                continue;
            }
            result_.objects.push_back({std::string(folded(token.text)), {}, object_span(token)});
        }
        for (std::size_t i = untyped_from; i < result_.objects.size(); ++i)
            result_.objects[i].types = {TypeId(0)};
        if (repeats > 0) {
            if (repeats > 1)
                repeat_message += " (" + std::to_string(repeats) + " names are repeated in :objects)";
            warning("pddl.duplicate-object", first_repeat, std::move(repeat_message))
                .notes.push_back(std::move(repeat_note));
        }
    }

    // What the rest of the current section holds (up to its closing ')', comments skipped),
    // counted cheaply to reserve with: every '(', and the top-level lists split into atoms and
    // '(= ...)' fluent values.
    struct SectionCount {
        std::size_t opens = 0;
        std::size_t atoms = 0;
        std::size_t fluents = 0;
    };
    SectionCount count_section(std::size_t offset) const {
        const std::string_view text = lexer_.text();
        SectionCount count;
        std::size_t depth = 1;
        for (std::size_t i = offset; i < text.size(); ++i) {
            const char c = text[i];
            if (c == '(') {
                ++count.opens;
                if (depth++ == 1) {
                    std::size_t j = i + 1;
                    while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
                    const bool fluent = j + 1 < text.size() && text[j] == '=' &&
                                        (text[j + 1] == ' ' || text[j + 1] == '(' || text[j + 1] == '\t');
                    ++(fluent ? count.fluents : count.atoms);
                }
            } else if (c == ')') {
                if (--depth == 0) break;
            } else if (c == ';') {
                const std::size_t newline = text.find('\n', i);
                if (newline == std::string_view::npos) break;
                i = newline;
            }
        }
        return count;
    }

    // Whitespace-separated words from `offset` to the next parenthesis.
    std::size_t count_words(std::size_t offset) const {
        const std::string_view text = lexer_.text();
        std::size_t words = 0;
        bool in_word = false;
        for (std::size_t i = offset; i < text.size(); ++i) {
            const char c = text[i];
            if (c == '(' || c == ')' || c == ';') break;
            const bool space = c == ' ' || c == '\n' || c == '\t' || c == '\r';
            if (!space && !in_word) ++words;
            in_word = !space;
        }
        return words;
    }

    // Arguments of a ground atom or fluent: objects only.
    void ground_args(std::vector<ObjectId>& args, std::vector<Token>& tokens, bool& ok) {
        while (lexer_.peek().kind != TokenKind::close) {
            const Token token = lexer_.next();
            if (token.kind == TokenKind::variable) {
                error("pddl.free-variable", token, "variable '" + std::string(token.text) + "' in :init");
                ok = false;
                continue;
            }
            if (token.kind != TokenKind::name) syntax_error(token, "an object name");
            tokens.push_back(token);
            if (lexer_.peek().kind == TokenKind::name) object_index_.prefetch(lexer_.peek().text);
            if (auto id = resolve_object(token))
                args.push_back(*id);
            else
                ok = false;
        }
    }

    void check_ground(const Token& head, std::string_view kind, const std::string& name,
                      const std::vector<Variable>& parameters, const std::vector<ObjectId>& args,
                      const std::vector<Token>& tokens) {
        if (args.size() != parameters.size()) {
            error("pddl.wrong-arity", head,
                  std::string(kind) + " '" + name + "' takes " + std::to_string(parameters.size()) +
                      " argument" + (parameters.size() == 1 ? "" : "s") + ", given " +
                      std::to_string(args.size()));
            return;
        }
        for (std::size_t i = 0; i < args.size(); ++i) {
            const Object& object = result_.objects[args[i].index()];
            if (fits(object.types, parameters[i].types, true)) continue;
            error("pddl.type-mismatch", tokens[i],
                  "argument " + std::to_string(i + 1) + " of " + std::string(kind) + " '" + name +
                      "' must be of type " + type_names(parameters[i].types) + ", but '" + object.name +
                      "' is of type " + type_names(object.types));
        }
    }

    // Like initial facts, objects of big problems are many: their span leaves the file to
    // Problem::file (no copy of the path per object).
    static SourceSpan object_span(const Token& token) {
        SourceSpan s;
        s.line = s.end_line = token.line;
        s.column = token.column;
        s.end_column = token.column + static_cast<std::uint32_t>(token.text.size() - 1);
        return s;
    }

    // Initial facts carry line and column only: their file is Problem::file. This saves
    // an allocation per fact on problems with millions of them.
    static SourceSpan fact_span(const Token& open) {
        SourceSpan s;
        s.line = open.line;
        s.column = open.column;
        return s;
    }

    void init() {
        element_ = "problem " + result_.name + " :init";
        // One allocation per kind of fact, prepared in one call (see memory.h).
        const SectionCount count = count_section(lexer_.peek().offset);
        result_.init.reserve(result_.init.size() + count.atoms);
        reading::prepare_for_writing(result_.init.data() + result_.init.size(),
                                     count.atoms * sizeof(GroundAtom));
        auto& fluents = result_.init_fluents;
        fluents.reserve(fluents.size() + count.fluents);
        reading::prepare_for_writing(fluents.data() + fluents.size(), count.fluents * sizeof(FluentValue));
        std::vector<Token> tokens;
        std::map<std::vector<std::uint32_t>, Token> negatives;  // (not ...) literals read, by atom
        while (lexer_.peek().kind != TokenKind::close) {
            const Token open = expect_open("'(' starting an initial fact");
            const Token head = expect(TokenKind::name, "a predicate name or '='");
            tokens.clear();
            bool ok = true;
            if (head.text == "=") {
                FluentValue fluent;
                fluent.span = fact_span(open);
                expect_open("'(' starting the function");
                const Token name_token = expect(TokenKind::name, "a function name");
                const auto function = resolve_function(name_token);
                if (function) fluent.args.reserve(domain_->function(*function).parameters.size());
                ground_args(fluent.args, tokens, ok);
                expect_close("')'");
                const Token value = expect(TokenKind::number, "a number (the initial value)");
                fluent.value = value.number;
                if (function) {
                    fluent.function = *function;
                    cost_context_ = true;
                    need_function(*function, name_token);
                    cost_context_ = false;
                    const Function& f = domain_->function(*function);
                    if (ok) check_ground(name_token, "function", f.name, f.parameters, fluent.args, tokens);
                    result_.init_fluents.push_back(std::move(fluent));
                }
            } else if (is_keyword(head, "at") && lexer_.peek().kind == TokenKind::number) {
                unsupported(head, "timed initial literal '(at " + std::string(lexer_.peek().text) + " ...)'");
            } else if (is_keyword(head, "not")) {
                // Closed world: the atom is false unless listed. Checked like any fact, then dropped.
                if (negative_init_++ == 0)
                    warning("pddl.negative-init", head,
                            "negative literal in :init is dropped (the initial state is closed-world: "
                            "every atom not listed is false)");
                expect_open("'(' starting the negated atom");
                const Token atom_head = expect(TokenKind::name, "a predicate name");
                GroundAtom atom;
                if (ground_atom(open, atom_head, atom, tokens, ok) && ok)
                    negatives.emplace(atom_key(atom), atom_head);
                expect_close("')' closing the negated atom");
            } else {
                GroundAtom atom;
                if (ground_atom(open, head, atom, tokens, ok)) result_.init.push_back(std::move(atom));
            }
            expect_close("')' closing the initial fact");
        }
        // An atom both listed and negated is a contradiction (Fast Downward's translator refuses it too).
        if (negatives.empty()) return;
        for (const GroundAtom& atom : result_.init) {
            const auto found = negatives.find(atom_key(atom));
            if (found == negatives.end()) continue;
            std::string text = "(" + domain_->predicate(atom.predicate).name;
            for (ObjectId o : atom.args) text += " " + result_.objects[o.index()].name;
            SourceSpan where = atom.span;  // facts' spans leave the file to Problem::file
            where.file = file_;
            error("pddl.contradictory-init", found->second,
                  "atom " + text + ")" + " is both listed and negated in :init")
                .notes.push_back("listed at " + where.to_string());
        }
    }

    static std::vector<std::uint32_t> atom_key(const GroundAtom& atom) {
        std::vector<std::uint32_t> key{atom.predicate.value()};
        for (ObjectId o : atom.args) key.push_back(o.value());
        return key;
    }

    // Reads the arguments of the atom `head` and checks them; false if the predicate is unknown.
    bool ground_atom(const Token& open, const Token& head, GroundAtom& atom, std::vector<Token>& tokens,
                     bool& ok) {
        atom.span = fact_span(open);
        const auto predicate = resolve_predicate(head);
        if (predicate) atom.args.reserve(domain_->predicate(*predicate).parameters.size());
        ground_args(atom.args, tokens, ok);
        if (!predicate) return false;
        atom.predicate = *predicate;
        const Predicate& p = domain_->predicate(*predicate);
        if (!domain_->axioms.empty() && domain_->is_derived(*predicate))
            error("pddl.derived-in-init", head,
                  "derived predicate '" + p.name + "' in :init (its axioms define it in every state)");
        if (ok) check_ground(head, "predicate", p.name, p.parameters, atom.args, tokens);
        return true;
    }

    void goal() {
        element_ = "problem " + result_.name + " :goal";
        FormulaScope scope;
        scope.formulas = &result_.formulas;
        scope.variables = &result_.goal_variables;
        // Goals of big problems have thousands of atoms: at most one node per '('.
        auto& nodes = result_.formulas.conditions;
        const std::size_t count = count_section(lexer_.peek().offset).opens;
        nodes.reserve(nodes.size() + count);
        reading::prepare_for_writing(nodes.data() + nodes.size(), count * sizeof(ConditionNode));
        result_.goal = condition(scope);
    }

    void metric(const Token& section) {
        element_ = "problem " + result_.name + " :metric";
        Metric metric;
        metric.span = span(section);
        const Token direction = expect(TokenKind::name, "'minimize' or 'maximize'");
        if (is_keyword(direction, "minimize"))
            metric.minimize = true;
        else if (is_keyword(direction, "maximize"))
            metric.minimize = false;
        else
            syntax_error(direction, "'minimize' or 'maximize'");
        FormulaScope scope;
        scope.formulas = &result_.formulas;
        scope.variables = &result_.goal_variables;
        cost_context_ = true;
        metric.expression = expression(scope, true);
        cost_context_ = false;
        result_.metric = metric;
    }

    Problem result_;
    Requirements own_requirements_;  // the problem's own :requirements (requirements_ adds the domain's)
    std::size_t negative_init_ = 0;  // (not ...) literals dropped from :init
};

template <class Parser, class... Args>
auto run(Args&&... args) -> Result<decltype(std::declval<Parser&>().parse())> {
    using Model = decltype(std::declval<Parser&>().parse());
    DiagnosticList diagnostics;
    try {
        Parser parser(std::forward<Args>(args)...);
        try {
            Model model = parser.parse();
            diagnostics = std::move(parser.diagnostics());
            if (diagnostics.has_errors()) return diagnostics;
            return Result<Model>(std::move(model), std::move(diagnostics));
        } catch (const DiagnosticError& error) {
            diagnostics = std::move(parser.diagnostics());
            diagnostics.add(error.diagnostic());
        }
    } catch (const DiagnosticError& error) {  // from the lexer's first token
        diagnostics.add(error.diagnostic());
    }
    return diagnostics;
}

}  // namespace

Result<Domain> read_domain(std::string_view text, std::string file) {
    return run<DomainParser>(text, std::move(file));
}

Result<Problem> read_problem(std::string_view text, const Domain& domain, std::string file) {
    return run<ProblemParser>(text, std::move(file), domain);
}

Result<Domain> read_domain_file(const std::string& path) {
    auto text = read_text_file(path, "pddl.file-not-readable", "PDDL file");
    if (!text) return text.diagnostics();
    return read_domain(*text, path);
}

Result<Problem> read_problem_file(const std::string& path, const Domain& domain) {
    auto text = read_text_file(path, "pddl.file-not-readable", "PDDL file");
    if (!text) return text.diagnostics();
    return read_problem(*text, domain, path);
}

}  // namespace optio::pddl
