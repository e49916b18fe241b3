#include "pddl/reading/parser.h"

#include <algorithm>
#include <array>

#include "core/text.h"

namespace optio::pddl::reading {

namespace {

// Raises the nesting level for the lifetime of a list being parsed.
class DepthGuard {
public:
    DepthGuard(std::vector<Token>& open, const Lexer& lexer) : open_(open) {
        if (open_.size() > MAX_DEPTH) {
            Diagnostic d =
                lexer.diagnostic(Severity::error, "pddl.nesting-too-deep", open_.back(),
                                 "formula nested deeper than " + std::to_string(MAX_DEPTH) + " levels");
            d.notes.push_back("split the formula; no planning task needs this depth");
            throw DiagnosticError(std::move(d));
        }
    }

private:
    std::vector<Token>& open_;
};

template <class Table>
std::vector<std::string> names_of(const Table& table) {
    std::vector<std::string> out;
    out.reserve(table.size());
    for (const auto& entry : table) out.push_back(entry.name);
    return out;
}

bool is_comparator(std::string_view k) {
    return k == "<" || k == "<=" || k == ">" || k == ">=" || k == "=";
}

Comparator comparator_of(std::string_view k) {
    if (k == "<") return Comparator::less;
    if (k == "<=") return Comparator::less_equal;
    if (k == ">") return Comparator::greater;
    if (k == ">=") return Comparator::greater_equal;
    return Comparator::equal;
}

}  // namespace

Parser::Parser(std::string_view text, std::string file) : file_(std::move(file)), lexer_(text, file_) {}

// ---------------------------------------------------------------- tokens

void Parser::syntax_error(const Token& token, std::string_view expected) {
    if (token.kind == TokenKind::end) {
        Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.unexpected-end", token,
                                         "unexpected end of file, expected " + std::string(expected));
        if (!open_.empty())
            d.notes.push_back("'(' at line " + std::to_string(open_.back().line) + ", column " +
                              std::to_string(open_.back().column) + " is never closed");
        d.element = element_;
        throw DiagnosticError(std::move(d));
    }
    std::string found = token.kind == TokenKind::open || token.kind == TokenKind::close
                            ? std::string(describe(token.kind))
                            : "'" + std::string(token.text.substr(0, 60)) + "'";
    Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.syntax", token,
                                     "expected " + std::string(expected) + ", found " + found);
    d.element = element_;
    throw DiagnosticError(std::move(d));
}

Token Parser::expect(TokenKind kind, std::string_view what) {
    if (lexer_.peek().kind != kind) syntax_error(lexer_.peek(), what);
    return lexer_.next();
}

Token Parser::expect_open(std::string_view what) {
    Token token = expect(TokenKind::open, what);
    open_.push_back(token);
    DepthGuard guard(open_, lexer_);
    return token;
}

Token Parser::expect_close(std::string_view what) {
    Token token = expect(TokenKind::close, what);
    if (!open_.empty()) open_.pop_back();
    return token;
}

Token Parser::close_of(std::string_view keyword) {
    if (lexer_.peek().kind != TokenKind::close)  // the message is built only when it is needed
        syntax_error(lexer_.peek(), "')' closing '" + std::string(keyword) + "'");
    return expect_close("')'");
}

Token Parser::expect_keyword(std::string_view keyword) {
    const Token& token = lexer_.peek();
    if (token.kind != TokenKind::name || !is_keyword(token, keyword))
        syntax_error(token, "'" + std::string(keyword) + "'");
    return lexer_.next();
}

bool Parser::is_keyword(const Token& token, std::string_view lower_keyword) {
    if (token.text.size() != lower_keyword.size()) return false;
    for (std::size_t i = 0; i < lower_keyword.size(); ++i) {
        char c = token.text[i];
        if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
        if (c != lower_keyword[i]) return false;
    }
    return true;
}

std::string_view Parser::folded(std::string_view text) {
    if (std::none_of(text.begin(), text.end(), [](char c) { return c >= 'A' && c <= 'Z'; })) return text;
    scratch_ = to_lower(text);
    return scratch_;
}

void Parser::check_end(std::string_view what) {
    const Token& token = lexer_.peek();
    if (token.kind == TokenKind::end) return;
    if (token.kind == TokenKind::close) {
        Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.unbalanced-parentheses", token,
                                         "unmatched ')' after the end of the " + std::string(what));
        throw DiagnosticError(std::move(d));
    }
    Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.trailing-content", token,
                                     "unexpected text after the end of the " + std::string(what));
    d.notes.push_back("a file holds one domain or one problem");
    throw DiagnosticError(std::move(d));
}

void Parser::skip_to_close() {
    std::size_t depth = 1;
    while (depth > 0) {
        const Token token = lexer_.next();
        if (token.kind == TokenKind::end) syntax_error(token, "')'");
        if (token.kind == TokenKind::open) ++depth;
        if (token.kind == TokenKind::close) --depth;
    }
    if (!open_.empty()) open_.pop_back();
}

// ---------------------------------------------------------------- diagnostics

Diagnostic& Parser::error(std::string code, const Token& token, std::string message) {
    if (diagnostics_.error_count() >= MAX_ERRORS) {
        Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.too-many-errors", token,
                                         "too many errors (" + std::to_string(MAX_ERRORS) + "), stopping");
        throw DiagnosticError(std::move(d));
    }
    diagnostics_.add(lexer_.diagnostic(Severity::error, std::move(code), token, std::move(message)));
    diagnostics_.items().back().element = element_;
    return diagnostics_.items().back();
}

Diagnostic& Parser::warning(std::string code, const Token& token, std::string message) {
    diagnostics_.add(lexer_.diagnostic(Severity::warning, std::move(code), token, std::move(message)));
    diagnostics_.items().back().element = element_;
    return diagnostics_.items().back();
}

void Parser::suggest(Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates) {
    const std::string match = closest_match(name, candidates);
    if (!match.empty()) d.notes.push_back("did you mean '" + match + "'?");
}

void Parser::need(Requirement r, const Token& token, std::string_view what) {
    if (requirements_.allows(r)) return;
    const auto bit = static_cast<std::uint32_t>(r);
    if ((warned_ & bit) != 0) return;
    warned_ |= bit;
    Diagnostic& d =
        warning("pddl.requirement-not-declared", token,
                std::string(what) + " needs requirement " + requirement_name(r) + ", which is not declared");
    d.notes.push_back(std::string("add ") + requirement_name(r) + " to :requirements");
}

void Parser::unsupported(const Token& token, std::string_view construct) {
    Diagnostic d = lexer_.diagnostic(Severity::error, "pddl.unsupported-construct", token,
                                     std::string(construct) +
                                         " is not supported (Optio reads PDDL 2.1 and derived predicates, "
                                         "without durative actions, "
                                         "timed initial literals, preferences and constraints)");
    d.element = element_;
    throw DiagnosticError(std::move(d));
}

// ---------------------------------------------------------------- declarations

namespace {
// Requirement flags of PDDL 2.1+/3 that name constructs Optio does not read.
constexpr std::array<std::string_view, 8> UNSUPPORTED_REQUIREMENTS{
    ":durative-actions", ":duration-inequalities", ":continuous-effects", ":timed-initial-literals",
    ":preferences",      ":constraints",           ":object-fluents",     ":time"};
}  // namespace

std::vector<std::pair<Token, Requirement>> Parser::requirement_list() {
    std::vector<std::pair<Token, Requirement>> out;
    while (lexer_.peek().kind != TokenKind::close) {
        const Token token = expect(TokenKind::name, "a requirement such as ':strips'");
        const std::string name(folded(token.text));
        if (auto r = requirement_from_name(name)) {
            requirements_.add(*r);
            out.emplace_back(token, *r);
            continue;
        }
        if (name == ":domain-axioms") {  // the IPC-1998 name of derived predicates
            requirements_.add(Requirement::derived_predicates);
            out.emplace_back(token, Requirement::derived_predicates);
            continue;
        }
        for (auto unsupported_name : UNSUPPORTED_REQUIREMENTS)
            if (name == unsupported_name) unsupported(token, "requirement '" + name + "'");
        std::vector<std::string> known;
        for (Requirement r : all_requirements()) known.emplace_back(requirement_name(r));
        Diagnostic& d = error("pddl.unknown-requirement", token, "unknown requirement '" + name + "'");
        suggest(d, name, known);
    }
    return out;
}

void Parser::index_domain_tables() {
    type_index_.clear();
    predicate_index_.clear();
    function_index_.clear();
    for (std::size_t i = 0; i < domain_->types.size(); ++i)
        type_index_.emplace(domain_->types[i].name, static_cast<std::uint32_t>(i));
    for (std::size_t i = 0; i < domain_->predicates.size(); ++i)
        predicate_index_.emplace(domain_->predicates[i].name, static_cast<std::uint32_t>(i));
    for (std::size_t i = 0; i < domain_->functions.size(); ++i)
        function_index_.emplace(domain_->functions[i].name, static_cast<std::uint32_t>(i));
}

std::optional<TypeId> Parser::resolve_type(const Token& token, bool implicit_declare) {
    if (token.kind != TokenKind::name) syntax_error(token, "a type name");
    if (auto id = type_index_.find(token.text)) return TypeId(*id);
    const std::string_view name = folded(token.text);
    if (implicit_declare && building_ != nullptr) {
        // A supertype named only on the right of '-' in :types is declared implicitly under object.
        Type type;
        type.name = std::string(name);
        type.parents = {TypeId(0)};
        type.span = span(token);
        building_->types.push_back(std::move(type));
        const auto id = static_cast<std::uint32_t>(building_->types.size() - 1);
        type_index_.emplace(building_->types.back().name, id);
        return TypeId(id);
    }
    const std::string owned(name);
    Diagnostic& d = error("pddl.undeclared-type", token, "undeclared type '" + owned + "'");
    suggest(d, owned, names_of(domain_->types));
    return std::nullopt;
}

std::vector<TypeId> Parser::type_after_dash(bool implicit_declare) {
    std::vector<TypeId> types;
    if (lexer_.peek().kind == TokenKind::open) {
        expect_open("'(either ...)'");
        expect_keyword("either");
        while (lexer_.peek().kind != TokenKind::close) {
            const Token token = expect(TokenKind::name, "a type name");
            if (auto id = resolve_type(token, implicit_declare)) types.push_back(*id);
        }
        expect_close("')'");
        return types;
    }
    const Token token = expect(TokenKind::name, "a type name after '-'");
    if (auto id = resolve_type(token, implicit_declare)) types.push_back(*id);
    return types;
}

std::vector<TypedName> Parser::typed_list(TokenKind item_kind, std::string_view what) {
    std::vector<TypedName> items;
    std::size_t untyped_from = 0;
    while (lexer_.peek().kind != TokenKind::close) {
        const Token& next = lexer_.peek();
        if (next.kind == TokenKind::name && next.text == "-") {
            const Token dash = lexer_.next();
            need(Requirement::typing, dash, "a typed list");
            if (untyped_from == items.size()) syntax_error(dash, std::string(what) + " before '-'");
            std::vector<TypeId> types = type_after_dash(false);
            for (std::size_t i = untyped_from; i < items.size(); ++i) items[i].types = types;
            untyped_from = items.size();
            continue;
        }
        const Token token = expect(item_kind, what);
        items.push_back({token, std::string(folded(token.text)), {}});
    }
    for (std::size_t i = untyped_from; i < items.size(); ++i) items[i].types = {TypeId(0)};
    return items;
}

std::vector<Variable> Parser::variable_list(std::string_view what) {
    std::vector<Variable> variables;
    NameTable seen;
    for (auto& item : typed_list(TokenKind::variable, what)) {
        if (!seen.emplace(item.name, 0).second) {
            error("pddl.duplicate-variable", item.token, "variable '" + item.name + "' is declared twice");
            continue;
        }
        variables.push_back({std::move(item.name), std::move(item.types), span(item.token)});
    }
    return variables;
}

void Parser::add_types(std::vector<TypeId>& types, const std::vector<TypeId>& more) {
    for (TypeId t : more)
        if (std::find(types.begin(), types.end(), t) == types.end()) types.push_back(t);
}

Token Parser::open_define(std::string_view what) {
    Token open = expect_open(what);
    if (lexer_.peek().kind == TokenKind::name && is_keyword(lexer_.peek(), "in-package")) {
        const Token head = lexer_.next();
        warning("pddl.in-package", head,
                "'(in-package ...)' (a Common Lisp form of the IPC-1998 files) is ignored");
        skip_to_close();
        open = expect_open(what);
    }
    return open;
}

// ---------------------------------------------------------------- name resolution

std::optional<PredicateId> Parser::resolve_predicate(const Token& token) {
    if (auto id = predicate_index_.find(token.text)) return PredicateId(*id);
    const std::string owned(folded(token.text));
    Diagnostic& d = error("pddl.undeclared-predicate", token, "undeclared predicate '" + owned + "'");
    suggest(d, owned, names_of(domain_->predicates));
    return std::nullopt;
}

std::optional<FunctionId> Parser::resolve_function(const Token& token) {
    if (auto id = function_index_.find(token.text)) return FunctionId(*id);
    const std::string owned(folded(token.text));
    Diagnostic& d = error("pddl.undeclared-function", token, "undeclared function '" + owned + "'");
    suggest(d, owned, names_of(domain_->functions));
    return std::nullopt;
}

std::optional<ObjectId> Parser::resolve_object(const Token& token) {
    if (auto id = object_index_.find(token.text)) return ObjectId(*id);
    const std::string owned(folded(token.text));
    Diagnostic& d = objects_are_constants_
                        ? error("pddl.undeclared-constant", token, "undeclared constant '" + owned + "'")
                        : error("pddl.undeclared-object", token, "undeclared object '" + owned + "'");
    suggest(d, owned, names_of(*objects_));
    return std::nullopt;
}

void Parser::need_function(FunctionId function, const Token& token) {
    if (cost_context_ && requirements_.allows(Requirement::action_costs)) return;
    if (domain_->function(function).name == "total-cost" && requirements_.allows(Requirement::action_costs))
        return;
    if (requirements_.allows(Requirement::numeric_fluents)) return;
    if (domain_->function(function).name == "total-cost" || cost_context_)
        need(Requirement::action_costs, token,
             "the cost function '" + domain_->function(function).name + "'");
    else
        need(Requirement::numeric_fluents, token,
             "the numeric function '" + domain_->function(function).name + "'");
}

Term Parser::term(FormulaScope& scope, const Token& token) {
    if (token.kind == TokenKind::variable) {
        const std::string_view name = folded(token.text);
        for (auto it = scope.visible.rbegin(); it != scope.visible.rend(); ++it)
            if (it->first == name) return Term::variable(it->second);
        const std::string owned(name);
        Diagnostic& d = error("pddl.free-variable", token,
                              "variable '" + owned + "' is not a parameter nor bound by a quantifier");
        std::vector<std::string> visible;
        for (const auto& v : scope.visible) visible.push_back(v.first);
        suggest(d, owned, visible);
        return Term{Term::Kind::variable, StrongId<struct VariableTag>::INVALID};
    }
    if (token.kind != TokenKind::name) syntax_error(token, "an object, constant or variable");
    if (auto id = resolve_object(token)) return Term::object(*id);
    return Term{Term::Kind::object, StrongId<struct ObjectTag>::INVALID};
}

const std::vector<TypeId>& Parser::term_types(const FormulaScope& scope, const Term& t) const {
    static const std::vector<TypeId> NONE;
    if (t.index == StrongId<struct ObjectTag>::INVALID) return NONE;
    if (t.is_variable()) return (*scope.variables)[t.index].types;
    return (*objects_)[t.index].types;
}

bool Parser::fits(const std::vector<TypeId>& have, const std::vector<TypeId>& want, bool any) const {
    auto fits_one = [&](TypeId type) {
        return std::any_of(want.begin(), want.end(), [&](TypeId w) { return domain_->is_subtype(type, w); });
    };
    if (have.empty()) return true;
    return any ? std::any_of(have.begin(), have.end(), fits_one)
               : std::all_of(have.begin(), have.end(), fits_one);
}

std::string Parser::type_names(const std::vector<TypeId>& types) const {
    if (types.size() == 1) return domain_->type(types[0]).name;
    std::string out = "(either";
    for (TypeId t : types) out += " " + domain_->type(t).name;
    return out + ")";
}

void Parser::check_arguments(const FormulaScope& scope, const Token& head, std::string_view kind,
                             const std::string& name, const std::vector<Variable>& parameters,
                             const std::vector<Term>& args, const std::vector<Token>& tokens) {
    if (args.size() != parameters.size()) {
        error("pddl.wrong-arity", head,
              std::string(kind) + " '" + name + "' takes " + std::to_string(parameters.size()) + " argument" +
                  (parameters.size() == 1 ? "" : "s") + ", given " + std::to_string(args.size()));
        return;
    }
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::vector<TypeId>& have = term_types(scope, args[i]);
        if (fits(have, parameters[i].types, !args[i].is_variable())) continue;
        const std::string what(tokens[i].text);
        Diagnostic& d = error("pddl.type-mismatch", tokens[i],
                              "argument " + std::to_string(i + 1) + " of " + std::string(kind) + " '" + name +
                                  "' must be of type " + type_names(parameters[i].types) + ", but '" +
                                  to_lower(what) + "' is of type " + type_names(have));
        (void)d;
    }
}

// ---------------------------------------------------------------- conditions

ConditionId Parser::condition(FormulaScope& scope) {
    const Token open = expect_open("'(' starting a condition");
    ConditionNode node;
    node.span = span(open);
    if (lexer_.peek().kind == TokenKind::close) {  // "()" is the empty condition
        expect_close("')'");
        node.kind = ConditionKind::truth;
        return scope.formulas->add(std::move(node));
    }
    const Token head = expect(TokenKind::name, "a condition ('and', 'or', 'not', a predicate, ...)");
    const std::string keyword(folded(head.text));
    if (keyword == "and" || keyword == "or") {
        node.kind = keyword == "and" ? ConditionKind::conjunction : ConditionKind::disjunction;
        if (keyword == "or") need(Requirement::disjunctive_preconditions, head, "'or'");
        while (lexer_.peek().kind != TokenKind::close) node.children.push_back(condition(scope));
        if (keyword == "and" && node.children.empty()) node.kind = ConditionKind::truth;
    } else if (keyword == "not") {
        node.kind = ConditionKind::negation;
        node.children.push_back(condition(scope));
        // (not (= a b)) is covered by :equality, as every planner reads it.
        if (scope.formulas->at(node.children[0]).kind != ConditionKind::equality)
            need(Requirement::negative_preconditions, head, "a negative condition");
    } else if (keyword == "imply") {
        need(Requirement::disjunctive_preconditions, head, "'imply'");
        node.kind = ConditionKind::implication;
        node.children.push_back(condition(scope));
        node.children.push_back(condition(scope));
    } else if (keyword == "exists" || keyword == "forall") {
        const bool exists = keyword == "exists";
        need(exists ? Requirement::existential_preconditions : Requirement::universal_preconditions, head,
             "'" + keyword + "'");
        node.kind = exists ? ConditionKind::exists : ConditionKind::forall;
        expect_open("'(' starting the quantified variables");
        std::vector<Variable> bound = variable_list("a variable");
        expect_close("')'");
        const std::size_t visible_before = scope.visible.size();
        for (auto& v : bound) {
            const VariableId id(scope.variables->size());
            scope.visible.emplace_back(v.name, id);
            node.bound.push_back(id);
            scope.variables->push_back(std::move(v));
        }
        node.children.push_back(condition(scope));
        scope.visible.resize(visible_before);
    } else if (keyword == "preference") {
        unsupported(head, "preference");
    } else if (is_comparator(keyword)) {
        const Token first = lexer_.peek();
        bool terms = keyword == "=" && (first.kind == TokenKind::variable || first.kind == TokenKind::name);
        if (terms && first.kind == TokenKind::name && !object_index_.contains(first.text) &&
            function_index_.contains(first.text))
            terms = false;  // a bare 0-ary function: numeric comparison
        if (terms) {
            need(Requirement::equality, head, "'=' between terms");
            node.kind = ConditionKind::equality;
            node.args.push_back(term(scope, lexer_.next()));
            const Token second = lexer_.next();
            if (second.kind == TokenKind::open || second.kind == TokenKind::number)
                syntax_error(second, "an object, constant or variable (an '=' between terms)");
            node.args.push_back(term(scope, second));
        } else {
            need(Requirement::numeric_fluents, head, "a numeric comparison");
            node.kind = ConditionKind::compare;
            node.comparator = comparator_of(keyword);
            node.lhs = expression(scope, false);
            node.rhs = expression(scope, false);
        }
    } else {
        node.kind = ConditionKind::atom;
        const auto predicate = resolve_predicate(head);
        if (predicate) node.args.reserve(domain_->predicate(*predicate).parameters.size());
        std::vector<Token>& tokens = atom_tokens_;  // atoms do not nest: one buffer for all
        tokens.clear();
        while (lexer_.peek().kind != TokenKind::close) {
            tokens.push_back(lexer_.next());
            node.args.push_back(term(scope, tokens.back()));
        }
        if (predicate) {
            node.predicate = *predicate;
            const Predicate& p = domain_->predicate(*predicate);
            check_arguments(scope, head, "predicate", p.name, p.parameters, node.args, tokens);
        }
    }
    close_of(keyword);
    return scope.formulas->add(std::move(node));
}

// ---------------------------------------------------------------- expressions

ExpressionId Parser::expression(FormulaScope& scope, bool metric) {
    ExpressionNode node;
    const Token& first = lexer_.peek();
    node.span = span(first);
    if (first.kind == TokenKind::number) {
        node.kind = ExpressionKind::number;
        node.value = lexer_.next().number;
        return scope.formulas->add(std::move(node));
    }
    if (first.kind == TokenKind::name) {
        const Token token = lexer_.next();
        const std::string name(folded(token.text));
        if (metric && name == "total-time") {
            node.kind = ExpressionKind::total_time;
            return scope.formulas->add(std::move(node));
        }
        // Lenient: a bare 0-ary function name, as some generators write it.
        const auto id = function_index_.find(name);
        if (!id) syntax_error(token, "a number or a numeric expression");
        node.kind = ExpressionKind::fluent;
        node.function = FunctionId(*id);
        need_function(node.function, token);
        const Function& f = domain_->function(node.function);
        check_arguments(scope, token, "function", f.name, f.parameters, node.args, {});
        return scope.formulas->add(std::move(node));
    }
    if (first.kind != TokenKind::open) syntax_error(first, "a number or a numeric expression");
    expect_open("'('");
    const Token head = expect(TokenKind::name, "an operator or a function name");
    const std::string keyword(folded(head.text));
    if (keyword == "+" || keyword == "-" || keyword == "*" || keyword == "/") {
        while (lexer_.peek().kind != TokenKind::close) node.children.push_back(expression(scope, metric));
        if (node.children.empty()) syntax_error(lexer_.peek(), "an operand of '" + keyword + "'");
        if (keyword == "+") node.kind = ExpressionKind::add;
        if (keyword == "*") node.kind = ExpressionKind::multiply;
        if (keyword == "-")
            node.kind = node.children.size() == 1 ? ExpressionKind::negate : ExpressionKind::subtract;
        if (keyword == "/") node.kind = ExpressionKind::divide;
        const bool binary = keyword == "/" || (keyword == "-" && node.children.size() != 1);
        if ((binary && node.children.size() != 2) || (!binary && keyword != "-" && node.children.size() < 2))
            error("pddl.wrong-arity", head,
                  "operator '" + keyword + "' given " + std::to_string(node.children.size()) + " operand" +
                      (node.children.size() == 1 ? "" : "s"));
    } else if (metric && keyword == "total-time") {
        node.kind = ExpressionKind::total_time;
    } else {
        node.kind = ExpressionKind::fluent;
        const auto function = resolve_function(head);
        std::vector<Token> tokens;
        while (lexer_.peek().kind != TokenKind::close) {
            tokens.push_back(lexer_.next());
            node.args.push_back(term(scope, tokens.back()));
        }
        if (function) {
            node.function = *function;
            need_function(*function, head);
            const Function& f = domain_->function(*function);
            check_arguments(scope, head, "function", f.name, f.parameters, node.args, tokens);
        }
    }
    close_of(keyword);
    return scope.formulas->add(std::move(node));
}

// ---------------------------------------------------------------- effects

EffectId Parser::effect(FormulaScope& scope) {
    const Token open = expect_open("'(' starting an effect");
    EffectNode node;
    node.span = span(open);
    if (lexer_.peek().kind == TokenKind::close) {  // "()" is the empty effect
        expect_close("')'");
        node.kind = EffectKind::conjunction;
        return scope.formulas->add(std::move(node));
    }
    const Token head = expect(TokenKind::name, "an effect ('and', 'not', a predicate, 'increase', ...)");
    const std::string keyword(folded(head.text));
    auto atom = [&](const Token& name_token) {
        const auto predicate = resolve_predicate(name_token);
        std::vector<Token> tokens;
        while (lexer_.peek().kind != TokenKind::close) {
            tokens.push_back(lexer_.next());
            node.args.push_back(term(scope, tokens.back()));
        }
        if (predicate) {
            node.predicate = *predicate;
            const Predicate& p = domain_->predicate(*predicate);
            check_arguments(scope, name_token, "predicate", p.name, p.parameters, node.args, tokens);
        }
    };
    if (keyword == "and") {
        node.kind = EffectKind::conjunction;
        while (lexer_.peek().kind != TokenKind::close) node.children.push_back(effect(scope));
    } else if (keyword == "not") {
        node.kind = EffectKind::del;
        expect_open("'(' starting the deleted atom");
        const Token name_token = expect(TokenKind::name, "a predicate name");
        if (is_keyword(name_token, "and") || is_keyword(name_token, "not") ||
            is_keyword(name_token, "when") || is_keyword(name_token, "forall"))
            syntax_error(name_token, "an atom inside 'not' in an effect");
        atom(name_token);
        expect_close("')' closing the deleted atom");
    } else if (keyword == "forall") {
        need(Requirement::conditional_effects, head, "'forall' in an effect");
        node.kind = EffectKind::forall;
        expect_open("'(' starting the quantified variables");
        std::vector<Variable> bound = variable_list("a variable");
        expect_close("')'");
        const std::size_t visible_before = scope.visible.size();
        for (auto& v : bound) {
            const VariableId id(scope.variables->size());
            scope.visible.emplace_back(v.name, id);
            node.bound.push_back(id);
            scope.variables->push_back(std::move(v));
        }
        node.children.push_back(effect(scope));
        scope.visible.resize(visible_before);
    } else if (keyword == "when") {
        need(Requirement::conditional_effects, head, "'when'");
        node.kind = EffectKind::when;
        node.condition = condition(scope);
        node.children.push_back(effect(scope));
    } else if (keyword == "assign" || keyword == "increase" || keyword == "decrease" ||
               keyword == "scale-up" || keyword == "scale-down") {
        if (keyword == "assign") node.kind = EffectKind::assign;
        if (keyword == "increase") node.kind = EffectKind::increase;
        if (keyword == "decrease") node.kind = EffectKind::decrease;
        if (keyword == "scale-up") node.kind = EffectKind::scale_up;
        if (keyword == "scale-down") node.kind = EffectKind::scale_down;
        Token fluent_head;
        const bool parenthesised = lexer_.peek().kind != TokenKind::name;  // else a bare 0-ary function
        if (parenthesised) {
            expect_open("'(' starting the function to change");
            fluent_head = expect(TokenKind::name, "a function name");
        } else {
            fluent_head = lexer_.next();
        }
        const auto function = resolve_function(fluent_head);
        std::vector<Token> tokens;
        if (parenthesised) {
            while (lexer_.peek().kind != TokenKind::close) {
                tokens.push_back(lexer_.next());
                node.args.push_back(term(scope, tokens.back()));
            }
            expect_close("')'");
        }
        const bool cost = function && domain_->function(*function).name == "total-cost" &&
                          node.kind == EffectKind::increase;
        if (function) {
            node.function = *function;
            need_function(*function, fluent_head);
            const Function& f = domain_->function(*function);
            check_arguments(scope, fluent_head, "function", f.name, f.parameters, node.args, tokens);
        }
        const bool saved = cost_context_;
        cost_context_ = cost;
        node.value = expression(scope, false);
        cost_context_ = saved;
    } else if (keyword == "at" && lexer_.peek().kind == TokenKind::name &&
               (is_keyword(lexer_.peek(), "start") || is_keyword(lexer_.peek(), "end"))) {
        unsupported(head, "a timed effect '(at start/end ...)'");
    } else {
        node.kind = EffectKind::add;
        atom(head);
    }
    close_of(keyword);
    return scope.formulas->add(std::move(node));
}

}  // namespace optio::pddl::reading
