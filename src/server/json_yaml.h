// The editor edits a use case as JSON; the project stores it as YAML. These
// two conversions are structure-preserving (maps, lists, scalars), so the
// server needs no knowledge of the use case's fields to load and save it.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace optio::server {

// Parses YAML text into JSON. Plain scalars become numbers, booleans or null
// when they read as such; quoted scalars stay strings. Throws
// YamlSyntaxError with a 1-based line and column on malformed text, and on
// text nested deeper than MAX_NESTING.
struct YamlSyntaxError {
    std::string message;
    int line = 0;
    int column = 0;
};
[[nodiscard]] nlohmann::json yaml_to_json(const std::string& text);

// Both conversions recurse once per level, so both refuse values nested
// deeper than this: a use case needs about six levels, and a hostile body of
// 20,000 levels would otherwise overflow the stack.
inline constexpr int MAX_NESTING = 64;

// Thrown by json_to_yaml for a value nested deeper than MAX_NESTING; pointer
// is the JSON pointer (RFC 6901) of the first value past the limit.
struct NestingTooDeep {
    std::string pointer;
};

// Writes JSON as block-style YAML; strings that would read back as something
// else (numbers, booleans, null, empty) are quoted. Throws NestingTooDeep.
[[nodiscard]] std::string json_to_yaml(const nlohmann::json& value);

// "line 3, column 7" for a byte offset into text (1-based).
[[nodiscard]] std::pair<int, int> line_column_of(const std::string& text, std::size_t offset);

}  // namespace optio::server
