#include "pddl/reading/lexer.h"

#include <charconv>

namespace optio::pddl::reading {

namespace {
bool is_space(unsigned char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool ends_token(unsigned char c) {
    return is_space(c) || c == '(' || c == ')' || c == ';';
}
bool is_bad_byte(unsigned char c) {
    return (c < 0x20 && !is_space(c)) || c >= 0x7f;
}
std::string show_byte(unsigned char c) {
    static constexpr char HEX[] = "0123456789abcdef";
    std::string out = "0x";
    out += HEX[c >> 4];
    out += HEX[c & 0xf];
    return out;
}
}  // namespace

const char* describe(TokenKind kind) {
    switch (kind) {
        case TokenKind::open: return "'('";
        case TokenKind::close: return "')'";
        case TokenKind::name: return "a name";
        case TokenKind::variable: return "a variable";
        case TokenKind::number: return "a number";
        case TokenKind::end: return "end of file";
    }
    return "a token";
}

SourceSpan Lexer::span(const Token& token) const {
    SourceSpan s;
    s.file = file_;
    s.line = token.line;
    s.column = token.column;
    s.end_line = token.line;
    s.end_column = token.column + static_cast<std::uint32_t>(token.text.empty() ? 0 : token.text.size() - 1);
    return s;
}

std::string Lexer::source_line(std::size_t offset) const {
    if (offset > text_.size()) offset = text_.size();
    std::size_t begin = offset;
    while (begin > 0 && text_[begin - 1] != '\n') --begin;
    std::size_t end = text_.find('\n', offset);
    if (end == std::string_view::npos) end = text_.size();
    std::string_view line = text_.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.size() > 200) line = line.substr(0, 200);
    std::string out(line);
    for (char& c : out)  // never echo raw binary into a terminal
        if (is_bad_byte(static_cast<unsigned char>(c)) && c != '\t') c = '?';
    return out;
}

Diagnostic Lexer::diagnostic(Severity severity, std::string code, const Token& token,
                             std::string message) const {
    Diagnostic d;
    d.code = std::move(code);
    d.severity = severity;
    d.span = span(token);
    d.message = std::move(message);
    d.source_line = source_line(token.offset);
    return d;
}

void Lexer::fail(std::string code, std::size_t offset, std::uint32_t column, std::string message) const {
    Diagnostic d;
    d.code = std::move(code);
    d.span.file = file_;
    d.span.line = line_;
    d.span.column = column;
    d.message = std::move(message);
    d.source_line = source_line(offset);
    throw DiagnosticError(std::move(d));
}

void Lexer::advance() {
    const std::size_t size = text_.size();
    for (;;) {
        while (pos_ < size && is_space(static_cast<unsigned char>(text_[pos_]))) {
            if (text_[pos_] == '\n') {
                ++line_;
                line_start_ = pos_ + 1;
            }
            ++pos_;
        }
        if (pos_ < size && text_[pos_] == ';') {
            // Comments may hold any bytes (UTF-8 prose); skip to the end of the line.
            const std::size_t newline = text_.find('\n', pos_);
            pos_ = newline == std::string_view::npos ? size : newline;
            continue;
        }
        break;
    }
    current_ = Token{};
    current_.line = line_;
    current_.column = static_cast<std::uint32_t>(pos_ - line_start_ + 1);
    current_.offset = pos_;
    if (pos_ >= size) {
        current_.kind = TokenKind::end;
        return;
    }
    const unsigned char c = static_cast<unsigned char>(text_[pos_]);
    if (c == '(' || c == ')') {
        current_.kind = c == '(' ? TokenKind::open : TokenKind::close;
        current_.text = text_.substr(pos_, 1);
        ++pos_;
        return;
    }
    const std::size_t start = pos_;
    while (pos_ < size && !ends_token(static_cast<unsigned char>(text_[pos_]))) {
        const unsigned char b = static_cast<unsigned char>(text_[pos_]);
        if (is_bad_byte(b))
            fail("pddl.invalid-character", pos_, static_cast<std::uint32_t>(pos_ - line_start_ + 1),
                 "invalid byte " + show_byte(b) + " in PDDL text (binary or non-ASCII input?)");
        ++pos_;
    }
    current_.text = text_.substr(start, pos_ - start);
    const char first = current_.text.front();
    const bool numeric = (first >= '0' && first <= '9') || first == '.' ||
                         (first == '-' && current_.text.size() > 1 &&
                          ((current_.text[1] >= '0' && current_.text[1] <= '9') || current_.text[1] == '.'));
    if (first == '?') {
        if (current_.text.size() == 1)
            fail("pddl.invalid-name", start, current_.column, "'?' must be followed by a variable name");
        current_.kind = TokenKind::variable;
    } else if (numeric) {
        current_.kind = TokenKind::number;
        const char* begin = current_.text.data();
        const char* end = begin + current_.text.size();
        auto [ptr, ec] = std::from_chars(begin, end, current_.number);
        if (ec == std::errc::result_out_of_range && ptr == end)
            fail("pddl.invalid-number", start, current_.column,
                 "'" + std::string(current_.text) +
                     "' is out of range (a number must be finite, at most about 1.8e308 in magnitude)");
        if (ec != std::errc() || ptr != end)
            fail("pddl.invalid-number", start, current_.column,
                 "'" + std::string(current_.text) + "' is not a number");
    } else {
        current_.kind = TokenKind::name;
    }
}

}  // namespace optio::pddl::reading
