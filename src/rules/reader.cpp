#include "rules/reader.h"

#include <algorithm>
#include <cctype>

#include "core/file.h"
#include "core/text.h"

namespace optio::rules {

namespace {

enum class Tok {
    end,
    keyword_high,  // High:
    keyword_lows,  // Lows: (or Low:)
    keyword_if,    // If:
    word,          // identifiers and numbers: move, point1, charging_base, 20, -3.5
    string,        // "MOVE TO "
    dollar,        // $point2
    question,      // ?speech
    lparen,
    rparen,
    comma,
    plus,
    less,
    less_equal,
    greater,
    greater_equal,
    equal,
    not_equal,
};

struct Token {
    Tok kind = Tok::end;
    std::string text;  // word, string contents, parameter name
    SourceSpan span;
};

bool is_word_start(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}
bool is_word_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
}
bool is_name(std::string_view text) {
    if (text.empty()) return false;
    if (!(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_')) return false;
    return std::all_of(text.begin(), text.end(), is_word_char);
}

class Lexer {
public:
    Lexer(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
        // A UTF-8 byte order mark is not part of the rules.
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3, col_ = 1;
    }

    // Tokens are produced on demand: a token list would cost far more memory than the text.
    Token next_token() {
        skip_space();
        return next();
    }

    [[noreturn]] void fail(std::string code, std::uint32_t line, std::uint32_t col, std::string message,
                           std::uint32_t end_col = 0) const {
        Diagnostic d;
        d.code = std::move(code);
        d.span = {file_, line, col, end_col ? line : 0, end_col};
        d.message = std::move(message);
        d.source_line = line_of(text_, line);
        throw DiagnosticError(std::move(d));
    }

private:
    [[nodiscard]] char peek(std::size_t ahead = 0) const {
        return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
    }
    [[nodiscard]] bool at_end() const { return pos_ >= text_.size(); }
    void advance() {
        if (text_[pos_] == '\n') {
            ++line_;
            col_ = 1;
        } else {
            ++col_;
        }
        ++pos_;
    }
    void skip_space() {
        while (!at_end()) {
            char c = peek();
            if (c == '#') {
                while (!at_end() && peek() != '\n') advance();
            } else if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v') {
                advance();
            } else {
                return;
            }
        }
    }
    SourceSpan span_from(std::uint32_t line, std::uint32_t col) const {
        // Tokens never span lines (strings are single-line), so the end is on `line`.
        return {file_, line, col, line, col_ > col ? col_ - 1 : col};
    }

    Token next() {
        std::uint32_t line = line_, col = col_;
        Token token;
        if (at_end()) {
            token.kind = Tok::end;
            token.span = {file_, line, col, 0, 0};
            return token;
        }
        char c = peek();
        auto single = [&](Tok kind, std::size_t length) {
            for (std::size_t i = 0; i < length; ++i) advance();
            token.kind = kind;
            token.text = std::string(text_.substr(pos_ - length, length));
            token.span = span_from(line, col);
            return token;
        };
        switch (c) {
            case '(': return single(Tok::lparen, 1);
            case ')': return single(Tok::rparen, 1);
            case ',': return single(Tok::comma, 1);
            case '+': return single(Tok::plus, 1);
            case '<': return peek(1) == '=' ? single(Tok::less_equal, 2) : single(Tok::less, 1);
            case '>': return peek(1) == '=' ? single(Tok::greater_equal, 2) : single(Tok::greater, 1);
            case '=':
                if (peek(1) == '=') return single(Tok::equal, 2);
                return single(Tok::equal, 1);  // `=` is accepted as `==`
            case '!':
                if (peek(1) == '=') return single(Tok::not_equal, 2);
                break;
            case '"': return string_token(line, col);
            case '$':
            case '?': {
                advance();
                std::size_t start = pos_;
                if (!is_word_start(peek()) || std::isdigit(static_cast<unsigned char>(peek())))
                    fail("rules.syntax", line, col,
                         std::string("expected a parameter name after '") + c + "'");
                while (!at_end() && is_word_char(peek())) advance();
                token.kind = c == '$' ? Tok::dollar : Tok::question;
                token.text = std::string(text_.substr(start, pos_ - start));
                token.span = span_from(line, col);
                return token;
            }
            default: break;
        }
        if (is_word_start(c) || (c == '-' && std::isdigit(static_cast<unsigned char>(peek(1))))) {
            std::size_t start = pos_;
            advance();
            while (!at_end() && is_word_char(peek())) advance();
            token.kind = Tok::word;
            token.text = std::string(text_.substr(start, pos_ - start));
            token.span = span_from(line, col);
            // `High:`, `Lows:`, `If:` (spaces allowed before the colon).
            std::size_t look = pos_;
            while (look < text_.size() && (text_[look] == ' ' || text_[look] == '\t')) ++look;
            if (look < text_.size() && text_[look] == ':') {
                std::string lower = to_lower(token.text);
                Tok keyword = Tok::end;
                if (lower == "high") keyword = Tok::keyword_high;
                if (lower == "lows" || lower == "low") keyword = Tok::keyword_lows;
                if (lower == "if") keyword = Tok::keyword_if;
                if (keyword != Tok::end) {
                    while (pos_ <= look) advance();
                    token.kind = keyword;
                    token.span = span_from(line, col);
                    return token;
                }
                fail("rules.syntax", line, col,
                     "unknown section '" + token.text + ":', expected 'High:', 'Lows:' or 'If:'");
            }
            return token;
        }
        std::string shown = (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
                                ? "byte 0x" + hex(static_cast<unsigned char>(c))
                                : std::string("'") + c + "'";
        fail("rules.syntax", line, col, "unexpected character " + shown);
    }

    static std::string hex(unsigned value) {
        const char* digits = "0123456789abcdef";
        return {digits[(value >> 4) & 0xf], digits[value & 0xf]};
    }

    Token string_token(std::uint32_t line, std::uint32_t col) {
        advance();  // opening quote
        std::string value;
        for (;;) {
            if (at_end() || peek() == '\n' || peek() == '\r')
                fail("rules.unterminated-string", line, col, "unterminated string: missing closing '\"'");
            char c = peek();
            if (c == '"') {
                advance();
                break;
            }
            if (c == '\\') {
                std::uint32_t escape_col = col_;
                advance();
                char e = at_end() ? '\0' : peek();
                switch (e) {
                    case '"': value += '"'; break;
                    case '\\': value += '\\'; break;
                    case 'n': value += '\n'; break;
                    case 't': value += '\t'; break;
                    default:
                        fail("rules.bad-escape", line_, escape_col,
                             "unknown escape in string; use \\\", \\\\, \\n or \\t");
                }
                advance();
                continue;
            }
            value += c;
            advance();
        }
        Token token;
        token.kind = Tok::string;
        token.text = std::move(value);
        token.span = span_from(line, col);
        return token;
    }

    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0;
    std::uint32_t line_ = 1;
    std::uint32_t col_ = 1;
};

std::string describe(const Token& token) {
    switch (token.kind) {
        case Tok::end: return "end of file";
        case Tok::keyword_high: return "'High:'";
        case Tok::keyword_lows: return "'Lows:'";
        case Tok::keyword_if: return "'If:'";
        case Tok::word: return "'" + token.text + "'";
        case Tok::string: return "string \"" + token.text + "\"";
        case Tok::dollar: return "'$" + token.text + "'";
        case Tok::question: return "'?" + token.text + "'";
        default: return "'" + token.text + "'";
    }
}

class Parser {
public:
    Parser(Lexer& lexer, std::string_view text, std::string file)
        : lexer_(lexer), current_(lexer.next_token()), text_(text), file_(std::move(file)) {}

    RuleSet parse() {
        RuleSet rules;
        rules.file = file_;
        while (peek().kind != Tok::end) {
            if (peek().kind == Tok::keyword_high) {
                rules.high_to_low.push_back(high_rule());
            } else if (peek().kind == Tok::keyword_if) {
                rules.low_to_high.push_back(low_rule());
            } else {
                fail(peek(), "rules.syntax",
                     "expected 'High:' or 'If:' to start a rule, found " + describe(peek()));
            }
        }
        return rules;
    }

private:
    // The current token; a reference to it is valid until the next take().
    [[nodiscard]] const Token& peek() const { return current_; }
    Token take() {
        Token token = std::move(current_);
        current_ = token.kind == Tok::end ? token : lexer_.next_token();
        return token;
    }
    [[noreturn]] void fail(const Token& at, std::string code, std::string message,
                           std::vector<std::string> notes = {}) const {
        Diagnostic d;
        d.code = std::move(code);
        d.span = at.span;
        d.message = std::move(message);
        d.notes = std::move(notes);
        d.source_line = line_of(text_, at.span.line);
        throw DiagnosticError(std::move(d));
    }
    Token expect(Tok kind, const char* what) {
        if (peek().kind != kind)
            fail(peek(), "rules.syntax", std::string("expected ") + what + ", found " + describe(peek()));
        return take();
    }
    std::string name(const char* what) {
        const Token& token = peek();
        if (token.kind != Tok::word || !is_name(token.text))
            fail(token, "rules.syntax", std::string("expected ") + what + ", found " + describe(token));
        return take().text;
    }
    static bool is_word(const Token& token, std::string_view lower) {
        return token.kind == Tok::word && to_lower(token.text) == lower;
    }
    static bool is_value(const Token& token) { return token.kind == Tok::word || token.kind == Tok::string; }
    static bool is_ref(const Token& token) {
        return token.kind == Tok::dollar || token.kind == Tok::question;
    }

    ParameterRef ref() {
        Token token = take();
        return {token.text, token.kind == Tok::dollar ? '$' : '?', token.span};
    }
    Literal literal(const char* what) {
        if (!is_value(peek()))
            fail(peek(), "rules.missing-value",
                 std::string("expected ") + what + ", found " + describe(peek()));
        // A bare `not` reads as negation after `is`; as a value anywhere it is
        // refused, so that a value never means two things (the writer quotes it).
        if (is_word(peek(), "not"))
            fail(peek(), "rules.keyword-value",
                 std::string("expected ") + what + ", found the keyword 'not' (write \"not\" for the word)");
        Token token = take();
        return {std::move(token.text), token.kind == Tok::string, std::move(token.span)};
    }

    // --------------------------------------------------------- high to low
    HighToLowRule high_rule() {
        HighToLowRule rule;
        rule.span = take().span;  // High:
        rule.action = name("an action name after 'High:'");
        expect(Tok::lparen, "'(' after the action name");
        if (peek().kind != Tok::rparen) {
            for (;;) {
                Token at = peek();
                if (is_ref(at)) take();  // `?speech` in a head is the same as `speech`
                std::string parameter = name("a parameter name");
                if (std::find(rule.parameters.begin(), rule.parameters.end(), parameter) !=
                    rule.parameters.end())
                    fail(at, "rules.duplicate-parameter",
                         "parameter '" + parameter + "' appears twice in '" + rule.action + "'");
                rule.parameters.push_back(parameter);
                if (peek().kind != Tok::comma) break;
                take();
            }
        }
        expect(Tok::rparen, "',' or ')' in the parameter list");
        while (peek().kind == Tok::comma || is_word(peek(), "and")) {
            take();
            rule.conditions.push_back(parameter_condition(rule));
        }
        if (peek().kind != Tok::keyword_lows)
            fail(peek(), "rules.syntax",
                 "expected ', $parameter is value' or 'Lows:' after the head of '" + rule.action +
                     "', found " + describe(peek()));
        take();
        while (peek().kind == Tok::word) rule.lows.push_back(low_call(rule));
        if (peek().kind != Tok::end && peek().kind != Tok::keyword_high && peek().kind != Tok::keyword_if)
            fail(peek(), "rules.syntax",
                 "expected a low-level command, 'High:' or 'If:', found " + describe(peek()));
        return rule;
    }

    void check_parameter(const HighToLowRule& rule, const ParameterRef& parameter) {
        if (std::find(rule.parameters.begin(), rule.parameters.end(), parameter.name) !=
            rule.parameters.end())
            return;
        Token at;
        at.span = parameter.span;
        std::vector<std::string> notes;
        std::string near = closest_match(parameter.name, rule.parameters);
        if (!near.empty()) notes.push_back("did you mean '" + std::string(1, parameter.sigil) + near + "'?");
        std::string known;
        for (const auto& p : rule.parameters) known += (known.empty() ? "" : ", ") + p;
        notes.push_back("the parameters of '" + rule.action + "' are: " + (known.empty() ? "(none)" : known));
        fail(at, "rules.unknown-parameter",
             "'" + std::string(1, parameter.sigil) + parameter.name + "' is not a parameter of '" +
                 rule.action + "'",
             std::move(notes));
    }

    ParameterCondition parameter_condition(const HighToLowRule& rule) {
        ParameterCondition condition;
        if (!is_ref(peek()))
            fail(peek(), "rules.syntax",
                 "expected a condition such as '$point2 is charging_base', found " + describe(peek()));
        condition.span = peek().span;
        condition.parameter = ref();
        check_parameter(rule, condition.parameter);
        if (!is_word(peek(), "is"))
            fail(peek(), "rules.bad-comparison",
                 "expected 'is' or 'is not' after '" + std::string(1, condition.parameter.sigil) +
                     condition.parameter.name + "' (a parameter is compared with an object), found " +
                     describe(peek()));
        take();
        if (is_word(peek(), "not")) {
            take();
            condition.negated = true;
        }
        condition.value = literal("a value after 'is'");
        return condition;
    }

    LowCall low_call(const HighToLowRule& rule) {
        LowCall call;
        call.span = peek().span;
        call.name = name("a low-level command name");
        expect(Tok::lparen, "'(' after the command name");
        if (peek().kind != Tok::rparen) {
            for (;;) {
                call.args.push_back(expression(rule));
                if (peek().kind != Tok::comma) break;
                take();
            }
        }
        expect(Tok::rparen, "',', '+' or ')' in the command arguments");
        return call;
    }

    Expression expression(const HighToLowRule& rule) {
        Expression expression;
        expression.span = peek().span;
        for (;;) {
            Term term;
            if (is_ref(peek())) {
                term.kind = Term::Kind::parameter;
                term.parameter = ref();
                check_parameter(rule, term.parameter);
            } else if (is_value(peek())) {
                term.kind = Term::Kind::literal;
                term.literal = literal("a value");
            } else {
                fail(peek(), "rules.syntax",
                     "expected a string, a word or a $parameter as argument, found " + describe(peek()));
            }
            expression.terms.push_back(std::move(term));
            if (peek().kind != Tok::plus) break;
            take();
        }
        const auto& last = expression.terms.back();
        const SourceSpan& end = last.kind == Term::Kind::literal ? last.literal.span : last.parameter.span;
        expression.span.end_line = end.end_line;
        expression.span.end_column = end.end_column;
        return expression;
    }

    // --------------------------------------------------------- low to high
    LowToHighRule low_rule() {
        LowToHighRule rule;
        rule.span = take().span;  // If:
        rule.conditions.push_back(variable_condition());
        while (is_word(peek(), "and")) {
            take();
            rule.conditions.push_back(variable_condition());
        }
        if (peek().kind != Tok::word)
            fail(
                peek(), "rules.syntax",
                "expected 'and' or an effect (add, del, set, increase, decrease), found " + describe(peek()));
        while (peek().kind == Tok::word) rule.effects.push_back(effect());
        if (peek().kind != Tok::end && peek().kind != Tok::keyword_high && peek().kind != Tok::keyword_if)
            fail(peek(), "rules.syntax", "expected an effect, 'High:' or 'If:', found " + describe(peek()));
        return rule;
    }

    VariableCondition variable_condition() {
        VariableCondition condition;
        if (!is_ref(peek()))
            fail(peek(), "rules.syntax",
                 "expected a condition on a variable such as '$call_cancelled is true', found " +
                     describe(peek()));
        condition.span = peek().span;
        condition.variable = ref();
        const Token& op = peek();
        switch (op.kind) {
            case Tok::less: condition.comparison = Comparison::less; break;
            case Tok::less_equal: condition.comparison = Comparison::less_equal; break;
            case Tok::greater: condition.comparison = Comparison::greater; break;
            case Tok::greater_equal: condition.comparison = Comparison::greater_equal; break;
            case Tok::equal: condition.comparison = Comparison::equal; break;
            case Tok::not_equal: condition.comparison = Comparison::not_equal; break;
            default:
                if (!is_word(op, "is"))
                    fail(op, "rules.bad-comparison",
                         "expected 'is', 'is not', '<', '<=', '>', '>=', '==' or '!=' after '$" +
                             condition.variable.name + "', found " + describe(op));
                condition.comparison = Comparison::is;
        }
        take();
        if (condition.comparison == Comparison::is && is_word(peek(), "not")) {
            take();
            condition.comparison = Comparison::is_not;
        }
        condition.value = literal("a value to compare with");
        return condition;
    }

    Argument argument() {
        Argument argument;
        argument.span = peek().span;
        if (is_ref(peek())) {
            argument.kind = Argument::Kind::parameter;
            argument.parameter = ref();
        } else if (peek().kind == Tok::word) {
            argument.kind = Argument::Kind::constant;
            argument.constant = take().text;
        } else {
            fail(peek(), "rules.syntax",
                 "expected an object name or a $parameter, found " + describe(peek()));
        }
        return argument;
    }

    Effect effect() {
        Effect effect;
        const Token& head = peek();
        effect.span = head.span;
        std::string lower = to_lower(head.text);
        if (lower == "add")
            effect.kind = EffectKind::add;
        else if (lower == "del" || lower == "delete")
            effect.kind = EffectKind::del;
        else if (lower == "set" || lower == "assign")
            effect.kind = EffectKind::set;
        else if (lower == "increase")
            effect.kind = EffectKind::increase;
        else if (lower == "decrease")
            effect.kind = EffectKind::decrease;
        else {
            std::vector<std::string> notes;
            std::string near = closest_match(lower, {"add", "del", "set", "increase", "decrease"});
            if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
            fail(head, "rules.unknown-effect",
                 "unknown effect '" + head.text + "', expected add, del, set, increase or decrease", notes);
        }
        take();
        expect(Tok::lparen, "'(' after the effect");
        effect.name = name(effect.numeric() ? "a function name" : "a predicate name");
        while (peek().kind == Tok::word || is_ref(peek())) effect.args.push_back(argument());
        if (effect.numeric()) {
            if (peek().kind != Tok::comma)
                fail(peek(), "rules.missing-value",
                     std::string("expected ', value' after the function of '") + to_string(effect.kind) +
                         "', found " + describe(peek()));
            take();
            if (!(peek().kind == Tok::word || is_ref(peek())))
                fail(peek(), "rules.missing-value",
                     "expected a number or a $variable, found " + describe(peek()));
            effect.value = argument();
        }
        if (peek().kind == Tok::comma) {
            take();
            const Token& target = peek();
            std::string t = target.kind == Tok::word ? to_lower(target.text) : "";
            if (t == "state_pddl") {
                effect.target = Target::state;
            } else if (t == "goal_pddl") {
                effect.target = Target::goal;
            } else {
                std::vector<std::string> notes;
                if (!effect.numeric())
                    notes.push_back("the arguments of a fact are separated by spaces: add(at robot1 hall01)");
                fail(target, "rules.bad-target",
                     "expected 'state_pddl' or 'goal_pddl', found " + describe(target), std::move(notes));
            }
            take();
        }
        if (peek().kind != Tok::rparen)
            fail(peek(), "rules.syntax",
                 "expected ')' to close '" + std::string(to_string(effect.kind)) + "', found " +
                     describe(peek()));
        take();
        return effect;
    }

    Lexer& lexer_;
    Token current_;
    std::string_view text_;
    std::string file_;
};

}  // namespace

Result<RuleSet> read_rules(std::string_view text, std::string file) {
    try {
        Lexer lexer(text, file);
        Parser parser(lexer, text, file);
        return parser.parse();
    } catch (const DiagnosticError& error) {
        return Result<RuleSet>(error.diagnostic());
    }
}

Result<RuleSet> read_rules_file(const std::string& path) {
    auto text = read_text_file(path, "rules.missing-file", "rules file");  // refuses directories too
    if (!text) return Result<RuleSet>(std::move(text.diagnostics()));
    return read_rules(*text, path);
}

}  // namespace optio::rules
