// Shared machinery of the domain and problem parsers: token expectations,
// case folding, typed lists, formulas (conditions, expressions, effects) with
// name resolution, arity and type checks, and requirement tracking.
// Recursive descent with an explicit nesting limit, so no input can overflow
// the stack (and every model the reader accepts is shallow enough for the
// recursive writer and validator).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/diagnostic.h"
#include "pddl/ast.h"
#include "pddl/reading/lexer.h"
#include "pddl/reading/name_table.h"

namespace optio::pddl::reading {

// Deepest accepted nesting of parentheses. Real PDDL stays far below 100.
inline constexpr std::size_t MAX_DEPTH = 512;
// Reading stops after this many errors (a 100 MB file must not produce 10^6 diagnostics).
inline constexpr std::size_t MAX_ERRORS = 100;

struct TypedName {
    Token token;
    std::string name;
    std::vector<TypeId> types;
};

// Where the variables of the formula being read live and which are in scope.
struct FormulaScope {
    Formulas* formulas = nullptr;
    std::vector<Variable>* variables = nullptr;
    std::vector<std::pair<std::string, VariableId>> visible;  // innermost last
};

class Parser {
public:
    [[nodiscard]] DiagnosticList& diagnostics() { return diagnostics_; }

protected:
    Parser(std::string_view text, std::string file);

    // --- tokens ---
    Token expect(TokenKind kind, std::string_view what);
    Token expect_open(std::string_view what);
    Token expect_close(std::string_view what);
    Token close_of(std::string_view keyword);        // the ')' closing '(keyword ...'
    Token expect_keyword(std::string_view keyword);  // a name, compared case-insensitively
    [[noreturn]] void syntax_error(const Token& token, std::string_view expected);
    [[nodiscard]] static bool is_keyword(const Token& token, std::string_view lower_keyword);
    [[nodiscard]] std::string_view folded(std::string_view text);  // valid until the next call
    void check_end(std::string_view what);
    void skip_to_close();  // skips the rest of the current list including its ')'

    // --- diagnostics ---
    Diagnostic& error(std::string code, const Token& token, std::string message);
    Diagnostic& warning(std::string code, const Token& token, std::string message);
    void suggest(Diagnostic& d, std::string_view name, const std::vector<std::string>& candidates);
    // Warns once per requirement if `r` is used but not declared.
    void need(Requirement r, const Token& token, std::string_view what);
    [[noreturn]] void unsupported(const Token& token, std::string_view construct);

    // --- declarations ---
    // The flags of a :requirements section (adds them to requirements_); unknown flags are errors.
    std::vector<std::pair<Token, Requirement>> requirement_list();
    std::vector<TypedName> typed_list(TokenKind item_kind, std::string_view what);
    std::vector<TypeId> type_after_dash(bool implicit_declare);
    std::optional<TypeId> resolve_type(const Token& token, bool implicit_declare);
    std::vector<Variable> variable_list(std::string_view what);
    // Adds to `types` those of `more` it does not hold yet (an object declared again has every type).
    static void add_types(std::vector<TypeId>& types, const std::vector<TypeId>& more);
    // '(' of '(define ...', after an optional '(in-package NAME)' of the IPC-1998 files (ignored, warned).
    Token open_define(std::string_view what);

    // --- formulas ---
    ConditionId condition(FormulaScope& scope);
    ExpressionId expression(FormulaScope& scope, bool metric);
    EffectId effect(FormulaScope& scope);
    Term term(FormulaScope& scope, const Token& token);
    [[nodiscard]] const std::vector<TypeId>& term_types(const FormulaScope& scope, const Term& term) const;
    void check_arguments(const FormulaScope& scope, const Token& head, std::string_view kind,
                         const std::string& name, const std::vector<Variable>& parameters,
                         const std::vector<Term>& args, const std::vector<Token>& tokens);
    std::optional<PredicateId> resolve_predicate(const Token& token);
    std::optional<FunctionId> resolve_function(const Token& token);
    std::optional<ObjectId> resolve_object(const Token& token);
    void need_function(FunctionId function, const Token& token);

    [[nodiscard]] bool fits(const std::vector<TypeId>& have, const std::vector<TypeId>& want, bool any) const;
    [[nodiscard]] std::string type_names(const std::vector<TypeId>& types) const;
    [[nodiscard]] SourceSpan span(const Token& token) const { return lexer_.span(token); }

    void index_domain_tables();

    std::string file_;
    Lexer lexer_;
    DiagnosticList diagnostics_;
    Requirements requirements_;  // declared (domain, plus the problem's own)
    std::uint32_t warned_ = 0;
    std::string scratch_;
    std::vector<Token> open_;         // unclosed '(' tokens, for "never closed" messages
    std::vector<Token> atom_tokens_;  // argument tokens of the atom being read
    std::string element_;             // declaration being read, for Diagnostic::element
    bool cost_context_ = false;       // inside (increase (total-cost) ...) or :metric or :init values

    // The tables names resolve against; set by the concrete parser.
    Domain* building_ = nullptr;      // the domain being built (domain parser only)
    const Domain* domain_ = nullptr;  // the domain (being built or given)
    const std::vector<Object>* objects_ = nullptr;
    bool objects_are_constants_ = true;
    NameTable type_index_;
    NameTable predicate_index_;
    NameTable function_index_;
    NameTable object_index_;
};

}  // namespace optio::pddl::reading
