// Tokeniser for PDDL text: parentheses, names, ?variables and numbers, with
// ';' comments skipped. Tokens are views into the source (no allocation per
// token); positions are 1-based line/column. Bad bytes (binary garbage) and
// malformed numbers throw DiagnosticError with their position.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/diagnostic.h"

namespace optio::pddl::reading {

enum class TokenKind : std::uint8_t { open, close, name, variable, number, end };

struct Token {
    TokenKind kind = TokenKind::end;
    std::string_view text;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::size_t offset = 0;
    double number = 0.0;  // TokenKind::number only
};

[[nodiscard]] const char* describe(TokenKind kind);

class Lexer {
public:
    Lexer(std::string_view text, const std::string& file) : text_(text), file_(file) { advance(); }

    [[nodiscard]] const Token& peek() const { return current_; }
    Token next() {
        Token token = current_;
        advance();
        return token;
    }
    [[nodiscard]] std::string_view text() const { return text_; }
    [[nodiscard]] const std::string& file() const { return file_; }

    // Span of a token (end column inclusive, same line).
    [[nodiscard]] SourceSpan span(const Token& token) const;
    // The source line containing `offset`, for the caret display (capped at 200 chars).
    [[nodiscard]] std::string source_line(std::size_t offset) const;
    // A ready diagnostic at `token`, with its source line filled in.
    [[nodiscard]] Diagnostic diagnostic(Severity severity, std::string code, const Token& token,
                                        std::string message) const;

private:
    void advance();
    [[noreturn]] void fail(std::string code, std::size_t offset, std::uint32_t column,
                           std::string message) const;

    std::string_view text_;
    const std::string& file_;
    std::size_t pos_ = 0;
    std::uint32_t line_ = 1;
    std::size_t line_start_ = 0;
    Token current_;
};

}  // namespace optio::pddl::reading
