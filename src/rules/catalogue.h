// What a robot can do and perceive, as the rules need to know it: low-level
// actions with their parameters, variables with their value types, speech
// texts grouped by type, animation names. The robot profile
// (usecase/robot_profile.h) reads these from the CSV catalogues; the rule
// checker and the rule runtime only need this view, so rules do not depend on
// files or YAML. Every entry keeps the span of the CSV row it came from.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/diagnostic.h"

namespace optio::rules {

// What a low-action parameter accepts. `speech` arguments are speech types
// (or speech ids) resolved to a text by the runtime; `animation` arguments
// name an entry of the Animations catalogue; `text` is anything.
enum class ParameterKind { text, speech, animation };

[[nodiscard]] const char* to_string(ParameterKind kind);

struct LowActionParameter {
    std::string name;
    ParameterKind kind = ParameterKind::text;
    bool operator==(const LowActionParameter&) const = default;
};

struct LowActionSpec {
    std::string name;
    std::vector<LowActionParameter> parameters;
    std::string description;
    SourceSpan span;
};

// bool | int | float | string | enum(a|b|c)
struct ValueType {
    enum class Kind { boolean, integer, real, string, enumeration };
    Kind kind = Kind::string;
    std::vector<std::string> enumerators;  // for enumeration, in declaration order
    bool operator==(const ValueType&) const = default;
    [[nodiscard]] bool numeric() const { return kind == Kind::integer || kind == Kind::real; }
};

// "bool", "int", "float", "string", "enum(idle|busy)"; nullopt if malformed.
// Accepted aliases: boolean, integer, number, real, double, text.
[[nodiscard]] std::optional<ValueType> parse_value_type(std::string_view text);
[[nodiscard]] std::string to_string(const ValueType& type);
// Whether `value` (as text, the way robots send it) is a value of `type`.
// bool: true/false (case-insensitive); int: optional sign and digits;
// float: a decimal number; enum: one of the enumerators (case-sensitive).
[[nodiscard]] bool value_fits(const ValueType& type, std::string_view value);
// Number of a numeric value; nullopt when not a number.
[[nodiscard]] std::optional<double> parse_number(std::string_view value);

// How the robot's reports of a variable are read (the Variables catalogue's
// optional `report` column). A level is a state the robot repeats: the rules
// react when its value changes, a repeated value is dropped. An event is an
// occurrence or an answer (a detection, a "no"): every report is evaluated,
// also a value equal to the last one. The default is level.
enum class Reporting { level, event };

[[nodiscard]] const char* to_string(Reporting reporting);
// "level" or "event"; nullopt otherwise.
[[nodiscard]] std::optional<Reporting> parse_reporting(std::string_view text);

struct VariableSpec {
    std::string name;
    ValueType type;
    std::string description;
    SourceSpan span;
    Reporting reporting = Reporting::level;
};

struct SpeechEntry {
    std::string id;
    std::string type;
    std::string text;
    SourceSpan span;
};

struct AnimationEntry {
    std::string name;
    std::string description;
    SourceSpan span;
};

struct Catalogue {
    std::vector<LowActionSpec> low_actions;
    std::vector<VariableSpec> variables;
    std::vector<SpeechEntry> speech;  // file order: the order speech rotation follows
    std::vector<AnimationEntry> animations;

    // Lookups by exact name; nullptr when absent.
    [[nodiscard]] const LowActionSpec* find_low_action(std::string_view name) const;
    [[nodiscard]] const VariableSpec* find_variable(std::string_view name) const;
    [[nodiscard]] const AnimationEntry* find_animation(std::string_view name) const;
    [[nodiscard]] const SpeechEntry* find_speech_id(std::string_view id) const;
    [[nodiscard]] bool has_speech_type(std::string_view type) const;
    // Distinct speech types in order of first appearance.
    [[nodiscard]] std::vector<std::string> speech_types() const;
};

}  // namespace optio::rules
