#include "server/json_yaml.h"

#include <charconv>
#include <cstdlib>

#include <yaml-cpp/yaml.h>

namespace optio::server {

namespace {

using nlohmann::json;

bool is_null_word(const std::string& s) {
    return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}
bool is_true_word(const std::string& s) {
    return s == "true" || s == "True" || s == "TRUE";
}
bool is_false_word(const std::string& s) {
    return s == "false" || s == "False" || s == "FALSE";
}

bool parse_integer(const std::string& s, std::int64_t& out) {
    const char* begin = s.data();
    if (!s.empty() && s[0] == '+') ++begin;
    auto [ptr, ec] = std::from_chars(begin, s.data() + s.size(), out);
    return ec == std::errc() && ptr == s.data() + s.size() && begin != s.data() + s.size();
}

bool parse_real(const std::string& s, double& out) {
    if (s.empty()) return false;
    const bool looks_numeric = (s[0] >= '0' && s[0] <= '9') || s[0] == '-' || s[0] == '+' || s[0] == '.';
    if (!looks_numeric) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size();
}

json convert(const YAML::Node& node, int depth) {
    if (depth > MAX_NESTING) {
        throw YamlSyntaxError{"nested deeper than " + std::to_string(MAX_NESTING) + " levels",
                              node.Mark().line + 1, node.Mark().column + 1};
    }
    switch (node.Type()) {
        case YAML::NodeType::Null:
        case YAML::NodeType::Undefined: return nullptr;
        case YAML::NodeType::Sequence: {
            json array = json::array();
            for (const auto& item : node) array.push_back(convert(item, depth + 1));
            return array;
        }
        case YAML::NodeType::Map: {
            json object = json::object();
            for (const auto& item : node)
                object[item.first.as<std::string>()] = convert(item.second, depth + 1);
            return object;
        }
        case YAML::NodeType::Scalar: {
            const std::string& text = node.Scalar();
            if (node.Tag() == "!") return text;  // quoted: always a string
            if (is_null_word(text)) return nullptr;
            if (is_true_word(text)) return true;
            if (is_false_word(text)) return false;
            std::int64_t integer = 0;
            if (parse_integer(text, integer)) return integer;
            double real = 0;
            if (parse_real(text, real)) return real;
            return text;
        }
    }
    return nullptr;
}

bool needs_quotes(const std::string& s) {
    if (is_null_word(s) || is_true_word(s) || is_false_word(s)) return true;
    std::int64_t integer = 0;
    double real = 0;
    if (parse_integer(s, integer) || parse_real(s, real)) return true;
    static const std::string words[] = {"yes", "no",  "on", "off", "Yes", "No", "On",
                                        "Off", "YES", "NO", "ON",  "OFF", "y",  "n"};
    for (const auto& w : words) {
        if (s == w) return true;
    }
    return s.front() == ' ' || s.back() == ' ';
}

// RFC 6901: '~' and '/' inside a key are escaped.
std::string pointer_segment(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

// Recursion bounded by MAX_NESTING: it stops one level past the limit.
void check_nesting(const json& value, int depth, std::string& pointer) {
    if (depth > MAX_NESTING) throw NestingTooDeep{pointer};
    const auto length = pointer.size();
    if (value.is_object()) {
        for (const auto& [key, item] : value.items()) {
            pointer += "/" + pointer_segment(key);
            check_nesting(item, depth + 1, pointer);
            pointer.resize(length);
        }
    } else if (value.is_array()) {
        for (std::size_t i = 0; i < value.size(); ++i) {
            pointer += "/" + std::to_string(i);
            check_nesting(value[i], depth + 1, pointer);
            pointer.resize(length);
        }
    }
}

void emit(YAML::Emitter& out, const json& value) {
    switch (value.type()) {
        case json::value_t::object:
            if (value.empty()) {
                out << YAML::Flow << YAML::BeginMap << YAML::EndMap;
                break;
            }
            out << YAML::BeginMap;
            for (const auto& [key, item] : value.items()) {
                out << YAML::Key;
                if (needs_quotes(key)) out << YAML::DoubleQuoted;
                out << key << YAML::Value;
                emit(out, item);
            }
            out << YAML::EndMap;
            break;
        case json::value_t::array: {
            bool all_scalars = true;
            for (const auto& item : value) all_scalars = all_scalars && !item.is_structured();
            if (value.empty() || (all_scalars && value.size() <= 8)) out << YAML::Flow;
            out << YAML::BeginSeq;
            for (const auto& item : value) emit(out, item);
            out << YAML::EndSeq;
            break;
        }
        case json::value_t::string: {
            const auto& s = value.get_ref<const std::string&>();
            if (needs_quotes(s)) out << YAML::DoubleQuoted;
            out << s;
            break;
        }
        case json::value_t::boolean: out << (value.get<bool>() ? "true" : "false"); break;
        case json::value_t::number_integer: out << value.get<std::int64_t>(); break;
        case json::value_t::number_unsigned: out << value.get<std::uint64_t>(); break;
        case json::value_t::number_float: out << value.get<double>(); break;
        case json::value_t::null:
        case json::value_t::discarded:
        case json::value_t::binary: out << YAML::Null; break;
    }
}

}  // namespace

json yaml_to_json(const std::string& text) {
    try {
        return convert(YAML::Load(text), 0);
    } catch (const YAML::Exception& error) {
        throw YamlSyntaxError{error.msg, error.mark.line + 1, error.mark.column + 1};
    }
}

std::string json_to_yaml(const json& value) {
    std::string pointer;
    check_nesting(value, 0, pointer);
    YAML::Emitter out;
    out.SetIndent(2);
    emit(out, value);
    std::string text = out.c_str();
    if (text.empty() || text.back() != '\n') text += '\n';
    return text;
}

std::pair<int, int> line_column_of(const std::string& text, std::size_t offset) {
    int line = 1;
    int column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return {line, column};
}

}  // namespace optio::server
