// Small text utilities used across parsers: case folding and near-miss suggestions.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace optio {

[[nodiscard]] std::string to_lower(std::string_view text);
[[nodiscard]] std::string to_upper(std::string_view text);
// Equal ignoring ASCII case (PDDL names), without allocating.
[[nodiscard]] bool same_name(std::string_view a, std::string_view b);

// Levenshtein distance, capped: returns cap+1 as soon as the distance exceeds cap.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b, std::size_t cap = 64);

// The closest candidate within a distance proportional to the name's length,
// or "" if none is close enough. Used for "did you mean ...?" notes.
[[nodiscard]] std::string closest_match(std::string_view name, const std::vector<std::string>& candidates);

// A name usable as a use case id, robot name or file stem in a project:
// 1 to 64 letters, digits, '_' or '-' (so it never reaches outside a folder).
inline constexpr std::size_t MAX_PROJECT_NAME_LENGTH = 64;
[[nodiscard]] bool is_project_name(std::string_view name);

// Strict UTF-8: no overlong forms, no surrogates, nothing above U+10FFFF. Text
// that is not cannot be written back as it was read (YAML and JSON writers
// escape or replace it), so readers refuse it.
[[nodiscard]] bool is_utf8(std::string_view text);

}  // namespace optio
