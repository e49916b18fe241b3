#include "rules/writer.h"

#include <algorithm>
#include <cctype>

#include "core/text.h"

namespace optio::rules {

namespace {

constexpr const char* INDENT = "        ";  // 8 spaces, as in Figures 7 and 11

// A bare word the reader gives back unchanged as a word token.
bool is_bare_word(std::string_view text) {
    if (text.empty()) return false;
    char first = text[0];
    bool start = std::isalnum(static_cast<unsigned char>(first)) || first == '_' ||
                 (first == '-' && text.size() > 1 && std::isdigit(static_cast<unsigned char>(text[1])));
    if (!start) return false;
    for (char c : text.substr(1))
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
    return true;
}

std::string ref(const ParameterRef& parameter) {
    return std::string(1, parameter.sigil) + parameter.name;
}

std::string argument(const Argument& argument) {
    return argument.kind == Argument::Kind::parameter ? ref(argument.parameter) : argument.constant;
}

}  // namespace

std::string write_literal(const Literal& literal) {
    // `not` right after `is` reads as negation; quote it to keep it a value.
    if (!literal.quoted && is_bare_word(literal.text) && to_lower(literal.text) != "not") return literal.text;
    std::string out = "\"";
    for (char c : literal.text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\t': out += "\\t"; break;
            default: out += c;
        }
    }
    return out + "\"";
}

std::string write_expression(const Expression& expression) {
    std::string out;
    for (std::size_t i = 0; i < expression.terms.size(); ++i) {
        if (i > 0) out += " + ";
        const Term& term = expression.terms[i];
        out += term.kind == Term::Kind::parameter ? ref(term.parameter) : write_literal(term.literal);
    }
    return out;
}

std::string write_call(const LowCall& call) {
    std::string out = call.name + "(";
    for (std::size_t i = 0; i < call.args.size(); ++i) {
        if (i > 0) out += ", ";
        out += write_expression(call.args[i]);
    }
    return out + ")";
}

std::string write_head(const HighToLowRule& rule) {
    std::string out = rule.action + "(";
    for (std::size_t i = 0; i < rule.parameters.size(); ++i) {
        if (i > 0) out += ", ";
        out += rule.parameters[i];
    }
    out += ")";
    for (const auto& condition : rule.conditions) {
        out += ", " + ref(condition.parameter) + (condition.negated ? " is not " : " is ");
        out += write_literal(condition.value);
    }
    return out;
}

std::string write_condition(const VariableCondition& condition) {
    return ref(condition.variable) + " " + to_string(condition.comparison) + " " +
           write_literal(condition.value);
}

std::string write_effect(const Effect& effect) {
    std::string out = to_string(effect.kind);
    out += "(";
    out += effect.name;
    for (const auto& arg : effect.args) {
        out += ' ';
        out += argument(arg);
    }
    if (effect.value) {
        out += ", ";
        out += argument(*effect.value);
    }
    if (effect.target) {
        out += ", ";
        out += to_string(*effect.target);
    }
    return out + ")";
}

std::string write_rule(const HighToLowRule& rule) {
    std::string out = "High: " + write_head(rule) + "\n";
    out += "Lows:";
    for (std::size_t i = 0; i < rule.lows.size(); ++i)
        out += (i == 0 ? " " : INDENT) + write_call(rule.lows[i]) + "\n";
    if (rule.lows.empty()) out += "\n";
    return out;
}

std::string write_rule(const LowToHighRule& rule) {
    std::string out = "If: ";
    for (std::size_t i = 0; i < rule.conditions.size(); ++i) {
        if (i > 0) out += " and ";
        out += write_condition(rule.conditions[i]);
    }
    out += "\n";
    for (const auto& effect : rule.effects) out += INDENT + write_effect(effect) + "\n";
    return out;
}

std::string write_rules(const RuleSet& rules) {
    std::string out;
    for (const auto& rule : rules.high_to_low) out += write_rule(rule);
    if (!rules.high_to_low.empty() && !rules.low_to_high.empty()) out += "\n";
    for (const auto& rule : rules.low_to_high) out += write_rule(rule);
    return out;
}

}  // namespace optio::rules
