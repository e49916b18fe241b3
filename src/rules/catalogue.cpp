#include "rules/catalogue.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "core/text.h"

namespace optio::rules {

const char* to_string(ParameterKind kind) {
    switch (kind) {
        case ParameterKind::text: return "text";
        case ParameterKind::speech: return "speech";
        case ParameterKind::animation: return "animation";
    }
    return "text";
}

const char* to_string(Reporting reporting) {
    return reporting == Reporting::event ? "event" : "level";
}

std::optional<Reporting> parse_reporting(std::string_view text) {
    if (text == "level") return Reporting::level;
    if (text == "event") return Reporting::event;
    return std::nullopt;
}

namespace {

std::string_view trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return text;
}

// Digits with an optional sign, and within the range of a 64-bit integer
// ("99999999999999999999999" is refused, not stored).
bool is_integer(std::string_view text) {
    if (!text.empty() && text[0] == '+') text.remove_prefix(1);
    if (text.empty() || text[0] == '+') return false;
    std::int64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::optional<ValueType> parse_value_type(std::string_view text) {
    text = trim(text);
    std::string lower = to_lower(text);
    ValueType type;
    if (lower == "bool" || lower == "boolean") {
        type.kind = ValueType::Kind::boolean;
    } else if (lower == "int" || lower == "integer") {
        type.kind = ValueType::Kind::integer;
    } else if (lower == "float" || lower == "real" || lower == "double" || lower == "number") {
        type.kind = ValueType::Kind::real;
    } else if (lower == "string" || lower == "text") {
        type.kind = ValueType::Kind::string;
    } else if (lower.rfind("enum", 0) == 0) {
        std::string_view rest = trim(text.substr(4));
        if (rest.size() < 2 || rest.front() != '(' || rest.back() != ')') return std::nullopt;
        rest = rest.substr(1, rest.size() - 2);
        type.kind = ValueType::Kind::enumeration;
        for (;;) {
            std::size_t bar = rest.find('|');
            std::string_view item = trim(rest.substr(0, bar));
            if (item.empty()) return std::nullopt;
            for (char c : item)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
                    return std::nullopt;
            if (std::find(type.enumerators.begin(), type.enumerators.end(), item) != type.enumerators.end())
                return std::nullopt;
            type.enumerators.emplace_back(item);
            if (bar == std::string_view::npos) break;
            rest = rest.substr(bar + 1);
        }
    } else {
        return std::nullopt;
    }
    return type;
}

std::string to_string(const ValueType& type) {
    switch (type.kind) {
        case ValueType::Kind::boolean: return "bool";
        case ValueType::Kind::integer: return "int";
        case ValueType::Kind::real: return "float";
        case ValueType::Kind::string: return "string";
        case ValueType::Kind::enumeration: {
            std::string out = "enum(";
            for (std::size_t i = 0; i < type.enumerators.size(); ++i)
                out += (i ? "|" : "") + type.enumerators[i];
            return out + ")";
        }
    }
    return "string";
}

std::optional<double> parse_number(std::string_view value) {
    value = trim(value);
    if (!value.empty() && value[0] == '+') value.remove_prefix(1);
    if (value.empty()) return std::nullopt;
    double number = 0;
    auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), number);
    if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(number))
        return std::nullopt;
    return number;
}

bool value_fits(const ValueType& type, std::string_view value) {
    switch (type.kind) {
        case ValueType::Kind::boolean: {
            std::string lower = to_lower(trim(value));
            return lower == "true" || lower == "false";
        }
        case ValueType::Kind::integer: return is_integer(trim(value));
        case ValueType::Kind::real: return parse_number(value).has_value();
        case ValueType::Kind::string: return true;
        case ValueType::Kind::enumeration:
            return std::find(type.enumerators.begin(), type.enumerators.end(), trim(value)) !=
                   type.enumerators.end();
    }
    return false;
}

const LowActionSpec* Catalogue::find_low_action(std::string_view name) const {
    auto it =
        std::find_if(low_actions.begin(), low_actions.end(), [&](const auto& a) { return a.name == name; });
    return it == low_actions.end() ? nullptr : &*it;
}
const VariableSpec* Catalogue::find_variable(std::string_view name) const {
    auto it = std::find_if(variables.begin(), variables.end(), [&](const auto& v) { return v.name == name; });
    return it == variables.end() ? nullptr : &*it;
}
const AnimationEntry* Catalogue::find_animation(std::string_view name) const {
    auto it =
        std::find_if(animations.begin(), animations.end(), [&](const auto& a) { return a.name == name; });
    return it == animations.end() ? nullptr : &*it;
}
const SpeechEntry* Catalogue::find_speech_id(std::string_view id) const {
    auto it = std::find_if(speech.begin(), speech.end(), [&](const auto& s) { return s.id == id; });
    return it == speech.end() ? nullptr : &*it;
}
bool Catalogue::has_speech_type(std::string_view type) const {
    return std::any_of(speech.begin(), speech.end(), [&](const auto& s) { return s.type == type; });
}
std::vector<std::string> Catalogue::speech_types() const {
    std::vector<std::string> types;
    for (const auto& entry : speech)
        if (std::find(types.begin(), types.end(), entry.type) == types.end()) types.push_back(entry.type);
    return types;
}

}  // namespace optio::rules
