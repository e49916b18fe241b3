#include "usecase/robot_profile.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>

#include <yaml-cpp/yaml.h>

#include "core/broker_url.h"
#include "core/file.h"
#include "core/text.h"
#include "rules/checker.h"
#include "usecase/csv.h"

namespace optio::usecase {

namespace {

std::string trim(std::string_view text) {
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
    return std::string(text);
}

bool is_name(std::string_view text) {
    if (text.empty() || !(std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_')) return false;
    return std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

// ------------------------------------------------------------------ robot.yaml

class YamlReader {
public:
    YamlReader(std::string_view text, std::string file, DiagnosticList& out)
        : text_(text), file_(std::move(file)), out_(out) {}

    void read(RobotProfile& profile) {
        YAML::Node root;
        try {
            root = YAML::Load(std::string(text_));
        } catch (const YAML::ParserException& e) {
            error("profile.yaml-syntax", e.mark, "invalid YAML: " + e.msg);
            return;
        }
        if (!root.IsMap()) {
            error("profile.expected-mapping", root.Mark(),
                  "robot.yaml must be a mapping with at least 'name:'");
            return;
        }
        check_duplicates(root);
        bool have_name = false;
        for (const auto& item : root) {
            if (!plain_key(item.first)) continue;
            std::string key = item.first.Scalar();
            const YAML::Node& value = item.second;
            if (key == "name") {
                if (auto text = scalar(item.first, value)) {
                    if (!is_name(*text))
                        error("profile.bad-name", value.Mark(),
                              "robot name '" + *text + "' must be a name (letters, digits, '_' or '-')");
                    profile.name = *text;
                    have_name = true;
                }
            } else if (key == "description") {
                if (auto text = scalar(item.first, value)) profile.description = *text;
            } else if (key == "link") {
                link(value, profile.link);
            } else {
                unknown_key(item.first, key, {"name", "description", "link"});
            }
        }
        if (!have_name && !out_.has_errors())
            error("profile.missing-key", root.Mark(), "robot.yaml has no 'name:'");
    }

    // Checked once the catalogue is known.
    void check_timeouts(const RobotProfile& profile) {
        std::vector<std::string> names;
        for (const auto& action : profile.catalogue.low_actions) names.push_back(action.name);
        for (const auto& [command, mark, what] : command_marks_) {
            if (profile.catalogue.find_low_action(command)) continue;
            Diagnostic& d = error(
                what == "timeout" ? "profile.unknown-command-timeout" : "profile.unknown-command-retries",
                mark, what + " for '" + command + "', which is not in LowActions.csv");
            if (auto near = closest_match(command, names); !near.empty())
                d.notes.push_back("did you mean '" + near + "'?");
        }
    }

private:
    Diagnostic& error(std::string code, const YAML::Mark& mark, std::string message) {
        SourceSpan span{file_, static_cast<std::uint32_t>(std::max(mark.line, 0) + 1),
                        static_cast<std::uint32_t>(std::max(mark.column, 0) + 1), 0, 0};
        Diagnostic& d = out_.error(std::move(code), span, std::move(message));
        d.source_line = line_of(text_, span.line);
        return d;
    }

    // yaml-cpp keeps the first of two equal keys and says nothing: walk every mapping.
    void check_duplicates(const YAML::Node& node) {
        if (node.IsMap()) {
            std::map<std::string, YAML::Mark> seen;
            for (const auto& item : node) {
                std::string key = item.first.IsScalar() ? item.first.Scalar() : "";
                auto [it, inserted] = seen.emplace(key, item.first.Mark());
                if (!inserted) {
                    Diagnostic& d =
                        error("profile.duplicate-key", item.first.Mark(), "duplicate key '" + key + "'");
                    d.notes.push_back("first defined at line " + std::to_string(it->second.line + 1));
                }
                check_duplicates(item.second);
            }
        } else if (node.IsSequence()) {
            for (const auto& child : node) check_duplicates(child);
        }
    }

    std::optional<std::string> scalar(const YAML::Node& key, const YAML::Node& value) {
        if (value.IsNull()) {  // `name:` with nothing after it; the value has no position of its own
            error("profile.expected-scalar", key.Mark(), "'" + key.Scalar() + "' has no value");
            return std::nullopt;
        }
        if (!value.IsScalar()) {
            error("profile.expected-scalar", value.Mark(), "'" + key.Scalar() + "' must be a single value");
            return std::nullopt;
        }
        return value.Scalar();
    }

    // Keys are plain names; `? [a, b] : c` is valid YAML but means nothing here.
    bool plain_key(const YAML::Node& key) {
        if (key.IsScalar()) return true;
        error("profile.expected-scalar", key.Mark(), "keys of robot.yaml must be plain names");
        return false;
    }

    void unknown_key(const YAML::Node& key_node, const std::string& key,
                     const std::vector<std::string>& known) {
        Diagnostic& d = error("profile.unknown-key", key_node.Mark(), "unknown key '" + key + "'");
        if (auto near = closest_match(key, known); !near.empty())
            d.notes.push_back("did you mean '" + near + "'?");
    }

    std::optional<std::chrono::milliseconds> duration(const YAML::Node& key_node, const YAML::Node& value) {
        std::string key = key_node.Scalar();
        auto text = scalar(key_node, value);
        if (!text) return std::nullopt;
        auto parsed = parse_duration(*text);
        if (!parsed) {
            Diagnostic& d = error("profile.bad-duration", value.Mark(),
                                  "'" + *text + "' is not a duration for '" + key + "'");
            d.notes.push_back("write seconds (30, 2.5) or a number with a unit: 250ms, 30s, 2m");
        }
        return parsed;
    }

    // A retry count: a whole number from 0 to MAX_RETRIES.
    std::optional<int> retries(const YAML::Node& key_node, const YAML::Node& value) {
        auto text = scalar(key_node, value);
        if (!text) return std::nullopt;
        int n = -1;
        const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), n);
        if (ec != std::errc() || end != text->data() + text->size() || n < 0 || n > MAX_RETRIES) {
            error("profile.bad-retries", value.Mark(),
                  "'" + *text + "' is not a retry count for '" + key_node.Scalar() +
                      "': write a whole number from 0 to " + std::to_string(MAX_RETRIES));
            return std::nullopt;
        }
        return n;
    }

    // The MQTT link reads link.mqtt_url when it connects; checked here so a bad one is found by `optio
    // check`.
    void check_mqtt_url(const YAML::Node& value) {
        std::string problem;
        if (split_broker_url(value.Scalar(), problem)) return;
        Diagnostic& d = error("profile.bad-mqtt-url", value.Mark(),
                              "bad MQTT URL '" + value.Scalar() + "' for 'mqtt_url': " + problem);
        d.notes.push_back("expected mqtt://[user[:password]@]host[:port][/robot] or mqtts://...");
    }

    // A mapping low-level action -> setting; `read` stores one and says whether it could.
    // Each action named is checked against LowActions.csv once the catalogue is known.
    template <typename Read>
    void per_command(const YAML::Node& value, const std::string& not_a_mapping, const std::string& what,
                     Read read) {
        if (value.IsNull()) return;
        if (!value.IsMap()) {
            error("profile.expected-mapping", value.Mark(), not_a_mapping);
            return;
        }
        for (const auto& entry : value) {
            if (!plain_key(entry.first)) continue;
            if (read(entry.first, entry.second))
                command_marks_.emplace_back(entry.first.Scalar(), entry.first.Mark(), what);
        }
    }

    void link(const YAML::Node& node, LinkSettings& link) {
        if (node.IsNull()) return;
        if (!node.IsMap()) {
            error("profile.expected-mapping", node.Mark(), "'link' must be a mapping");
            return;
        }
        for (const auto& item : node) {
            if (!plain_key(item.first)) continue;
            std::string key = item.first.Scalar();
            const YAML::Node& value = item.second;
            if (key == "default_timeout") {
                if (auto d = duration(item.first, value)) link.default_timeout = *d;
            } else if (key == "default_retries") {
                if (auto n = retries(item.first, value)) link.default_retries = *n;
            } else if (key == "retry_backoff") {
                if (auto d = duration(item.first, value)) link.retry_backoff = *d;
            } else if (key == "retries") {
                per_command(value, "'retries' must map low-level actions to how often they are retried",
                            "retries", [&](const YAML::Node& command, const YAML::Node& entry) {
                                if (auto n = retries(command, entry))
                                    link.command_retries[command.Scalar()] = *n;
                                return link.command_retries.count(command.Scalar()) != 0;
                            });
            } else if (key == "timeouts") {
                per_command(value, "'timeouts' must map low-level actions to durations", "timeout",
                            [&](const YAML::Node& command, const YAML::Node& entry) {
                                if (auto d = duration(command, entry))
                                    link.command_timeouts[command.Scalar()] = *d;
                                return link.command_timeouts.count(command.Scalar()) != 0;
                            });
            } else if (value.IsScalar()) {
                if (key == "mqtt_url") check_mqtt_url(value);
                link.options[key] = value.Scalar();
            } else {
                error("profile.expected-scalar", value.Mark(),
                      "link option '" + key +
                          "' must be a single value (only 'timeouts' and 'retries' are mappings)");
            }
        }
    }

    std::string_view text_;
    std::string file_;
    DiagnosticList& out_;
    std::vector<std::tuple<std::string, YAML::Mark, std::string>>
        command_marks_;  // command, where, "timeout"/"retries"
};

// ------------------------------------------------------------------ catalogues

class CatalogueReader {
public:
    explicit CatalogueReader(DiagnosticList& out) : out_(out) {}

    std::optional<CsvTable> table(const std::string& text, const std::string& file,
                                  const std::vector<std::string>& required) {
        auto result = read_csv(text, file);
        out_.append(result.diagnostics());
        if (!result) return std::nullopt;
        CsvTable table = std::move(result).value();
        bool ok = true;
        for (const auto& column : required) {
            if (table.column(column)) continue;
            Diagnostic& d = out_.error("profile.missing-column", {file, 1, 1, 0, 0},
                                       "missing column '" + column + "' in the header of " + file);
            std::vector<std::string> present;
            for (const auto& cell : table.header.cells) present.push_back(trim(cell));
            if (auto near = closest_match(column, present); !near.empty())
                d.notes.push_back("did you mean '" + near + "'?");
            std::string expected;
            for (const auto& c : required) expected += (expected.empty() ? "" : ",") + c;
            d.notes.push_back("expected header: " + expected);
            ok = false;
        }
        if (!ok) return std::nullopt;
        return table;
    }

    static std::string cell(const CsvTable& table, std::size_t row, const std::string& column) {
        auto index = table.column(column);
        return index ? trim(table.rows[row].cells[*index]) : std::string();
    }
    static SourceSpan span(const CsvTable& table, std::size_t row, const std::string& column) {
        auto index = table.column(column);
        return index ? table.span(row, *index) : table.row_span(row);
    }

    // A required name cell: non-empty, a name, unique in `seen`.
    bool name(const CsvTable& table, std::size_t row, const std::string& column, const std::string& what,
              std::map<std::string, SourceSpan>& seen) {
        std::string value = cell(table, row, column);
        SourceSpan where = span(table, row, column);
        if (value.empty()) {
            out_.error("profile.empty-name", where, "empty " + what + " in column '" + column + "'");
            return false;
        }
        if (!is_name(value)) {
            out_.error("profile.bad-name", where,
                       what + " '" + value +
                           "' must be a name (letters, digits, '_' or '-', not starting with a digit)");
            return false;
        }
        auto [it, inserted] = seen.emplace(value, where);
        if (!inserted) {
            Diagnostic& d =
                out_.error("profile.duplicate-entry", where, "duplicate " + what + " '" + value + "'");
            d.notes.push_back("first defined at " + it->second.to_string());
            return false;
        }
        return true;
    }

    void low_actions(const CsvTable& table, rules::Catalogue& catalogue) {
        std::map<std::string, SourceSpan> seen;
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            if (!name(table, r, "name", "low-level action", seen)) continue;
            rules::LowActionSpec spec;
            spec.name = cell(table, r, "name");
            spec.description = cell(table, r, "description");
            spec.span = table.row_span(r);
            if (!parameters(table, r, spec)) continue;
            catalogue.low_actions.push_back(std::move(spec));
        }
    }

    // "point", "text, speech", "name:animation" (separators: ',', ';' or spaces).
    bool parameters(const CsvTable& table, std::size_t r, rules::LowActionSpec& spec) {
        std::string list = cell(table, r, "parameters");
        SourceSpan where = span(table, r, "parameters");
        std::string current;
        std::vector<std::string> items;
        for (char c : list + ",") {
            if (c == ',' || c == ';' || std::isspace(static_cast<unsigned char>(c))) {
                if (!current.empty()) items.push_back(current);
                current.clear();
            } else {
                current += c;
            }
        }
        for (const auto& item : items) {
            rules::LowActionParameter parameter;
            std::size_t colon = item.find(':');
            parameter.name = item.substr(0, colon);
            std::string kind = colon == std::string::npos ? parameter.name : item.substr(colon + 1);
            if (!is_name(parameter.name)) {
                out_.error("profile.bad-parameter", where,
                           "parameter '" + parameter.name + "' of '" + spec.name + "' must be a name");
                return false;
            }
            if (kind == "speech")
                parameter.kind = rules::ParameterKind::speech;
            else if (kind == "animation")
                parameter.kind = rules::ParameterKind::animation;
            else if (colon != std::string::npos && kind != "text") {
                Diagnostic& d = out_.error("profile.bad-parameter", where,
                                           "unknown parameter kind '" + kind + "' in '" + item + "'");
                d.notes.push_back("kinds are text, speech and animation");
                if (auto near = closest_match(kind, {"text", "speech", "animation"}); !near.empty())
                    d.notes.push_back("did you mean '" + near + "'?");
                return false;
            }
            for (const auto& other : spec.parameters)
                if (other.name == parameter.name) {
                    out_.error("profile.bad-parameter", where,
                               "parameter '" + parameter.name + "' appears twice in '" + spec.name + "'");
                    return false;
                }
            spec.parameters.push_back(std::move(parameter));
        }
        return true;
    }

    void variables(const CsvTable& table, rules::Catalogue& catalogue) {
        std::map<std::string, SourceSpan> seen;
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            if (!name(table, r, "name", "variable", seen)) continue;
            rules::VariableSpec spec;
            spec.name = cell(table, r, "name");
            spec.description = cell(table, r, "description");
            spec.span = table.row_span(r);
            std::string type = cell(table, r, "type");
            auto parsed = rules::parse_value_type(type);
            if (!parsed) {
                Diagnostic& d = out_.error("profile.unknown-type", span(table, r, "type"),
                                           "unknown type '" + type + "' for variable '" + spec.name + "'");
                d.notes.push_back("types are bool, int, float, string and enum(a|b|c)");
                if (auto near = closest_match(to_lower(type),
                                              {"bool", "int", "float", "string", "boolean", "integer"});
                    !near.empty())
                    d.notes.push_back("did you mean '" + near + "'?");
                continue;
            }
            spec.type = *parsed;
            // Optional column: old catalogues without it read as levels.
            if (std::string report = cell(table, r, "report"); !report.empty()) {
                auto reporting = rules::parse_reporting(to_lower(report));
                if (!reporting) {
                    Diagnostic& d =
                        out_.error("profile.bad-report", span(table, r, "report"),
                                   "unknown report '" + report + "' for variable '" + spec.name + "'");
                    d.notes.push_back(
                        "report is 'level' (evaluated on change, the default) or 'event' "
                        "(every report evaluated)");
                    if (auto near = closest_match(to_lower(report), {"level", "event"}); !near.empty())
                        d.notes.push_back("did you mean '" + near + "'?");
                    continue;
                }
                spec.reporting = *reporting;
            }
            catalogue.variables.push_back(std::move(spec));
        }
    }

    void speech(const CsvTable& table, rules::Catalogue& catalogue) {
        std::map<std::string, SourceSpan> seen, types;
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            if (!name(table, r, "id", "speech id", seen)) continue;
            std::string type = cell(table, r, "type");
            if (type.empty() || !is_name(type)) {
                out_.error(type.empty() ? "profile.empty-name" : "profile.bad-name", span(table, r, "type"),
                           type.empty() ? "empty speech type" : "speech type '" + type + "' must be a name");
                continue;
            }
            std::string text = cell(table, r, "text");
            if (text.empty()) {
                out_.error("profile.empty-name", span(table, r, "text"),
                           "empty text for speech '" + cell(table, r, "id") + "'");
                continue;
            }
            catalogue.speech.push_back({cell(table, r, "id"), type, text, table.row_span(r)});
        }
    }

    void animations(const CsvTable& table, rules::Catalogue& catalogue) {
        std::map<std::string, SourceSpan> seen;
        for (std::size_t r = 0; r < table.rows.size(); ++r) {
            if (!name(table, r, "name", "animation", seen)) continue;
            catalogue.animations.push_back(
                {cell(table, r, "name"), cell(table, r, "description"), table.row_span(r)});
        }
    }

private:
    DiagnosticList& out_;
};

Result<RobotProfile> read_profile(const ProfileTexts& texts, ProfileFiles files) {
    DiagnosticList out;
    RobotProfile profile;
    profile.folder = texts.folder;
    YamlReader yaml(texts.robot_yaml, files.robot_yaml, out);
    yaml.read(profile);
    CatalogueReader reader(out);
    std::size_t errors_before = out.error_count();
    if (auto table = reader.table(texts.low_actions, files.low_actions, {"name", "parameters"}))
        reader.low_actions(*table, profile.catalogue);
    // A timeout can only be checked against a LowActions catalogue that read cleanly.
    bool low_actions_ok = out.error_count() == errors_before;
    if (auto table = reader.table(texts.variables, files.variables, {"name", "type"}))
        reader.variables(*table, profile.catalogue);
    if (texts.speech)
        if (auto table = reader.table(*texts.speech, files.speech, {"id", "type", "text"}))
            reader.speech(*table, profile.catalogue);
    if (texts.animations)
        if (auto table = reader.table(*texts.animations, files.animations, {"name"}))
            reader.animations(*table, profile.catalogue);
    if (low_actions_ok) yaml.check_timeouts(profile);
    profile.files = std::move(files);
    if (out.has_errors()) return Result<RobotProfile>(std::move(out));
    return Result<RobotProfile>(std::move(profile), std::move(out));
}

}  // namespace

std::chrono::milliseconds LinkSettings::timeout_for(std::string_view command) const {
    auto it = command_timeouts.find(std::string(command));
    return it == command_timeouts.end() ? default_timeout : it->second;
}

int LinkSettings::retries_for(std::string_view command) const {
    auto it = command_retries.find(std::string(command));
    return it == command_retries.end() ? default_retries : it->second;
}

std::optional<std::chrono::milliseconds> parse_duration(std::string_view text) {
    std::string t = trim(text);
    double scale = 1000.0;  // seconds by default
    auto strip = [&](std::string_view suffix, double factor) {
        if (t.size() > suffix.size() && t.compare(t.size() - suffix.size(), suffix.size(), suffix) == 0) {
            t = trim(t.substr(0, t.size() - suffix.size()));
            scale = factor;
            return true;
        }
        return false;
    };
    strip("ms", 1.0) || strip("s", 1000.0) || strip("m", 60'000.0) || strip("min", 60'000.0);
    auto number = rules::parse_number(t);
    if (!number || *number < 0 || t.empty() ||
        !(std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '.'))
        return std::nullopt;
    double ms = *number * scale;
    if (ms > 1e12) return std::nullopt;  // beyond any sensible timeout
    return std::chrono::milliseconds(static_cast<std::int64_t>(std::llround(ms)));
}

Result<RobotProfile> read_robot_profile(const ProfileTexts& texts) {
    ProfileFiles files;
    files.robot_yaml = texts.folder + "/robot.yaml";
    files.low_actions = texts.folder + "/LowActions.csv";
    files.variables = texts.folder + "/Variables.csv";
    if (texts.speech) files.speech = texts.folder + "/Speech.csv";
    if (texts.animations) files.animations = texts.folder + "/Animations.csv";
    return read_profile(texts, std::move(files));
}

Result<RobotProfile> read_robot_profile(const std::string& folder) {
    namespace fs = std::filesystem;
    DiagnosticList out;
    if (!fs::is_directory(folder)) {
        out.error("profile.missing-file", {folder, 0, 0, 0, 0},
                  "robot profile folder '" + folder + "' not found");
        return Result<RobotProfile>(std::move(out));
    }
    ProfileTexts texts;
    texts.folder = folder;
    ProfileFiles files;
    auto required = [&](const char* name, std::string& text, std::string& path) {
        path = (fs::path(folder) / name).string();
        auto content = read_text_file(path, "profile.missing-file");  // refuses directories too
        if (content) {
            text = std::move(*content);
        } else if (content.diagnostics().items()[0].element == to_string(FileFailure::missing)) {
            out.error("profile.missing-file", {path, 0, 0, 0, 0},
                      std::string("robot profile '") + folder + "' has no " + name);
        } else {
            out.append(content.diagnostics());
        }
    };
    auto optional = [&](const char* name, std::optional<std::string>& text, std::string& path) {
        std::string candidate = (fs::path(folder) / name).string();
        if (!fs::exists(candidate)) return;
        path = candidate;
        auto content = read_text_file(candidate, "profile.missing-file");
        if (content)
            text = std::move(*content);
        else
            out.append(content.diagnostics());
    };
    required("robot.yaml", texts.robot_yaml, files.robot_yaml);
    required("LowActions.csv", texts.low_actions, files.low_actions);
    required("Variables.csv", texts.variables, files.variables);
    optional("Speech.csv", texts.speech, files.speech);
    optional("Animations.csv", texts.animations, files.animations);
    if (out.has_errors()) return Result<RobotProfile>(std::move(out));
    return read_profile(texts, std::move(files));
}

DiagnosticList check_rules(const rules::RuleSet& rules, const RobotProfile& profile) {
    return rules::check_rules(rules, profile.catalogue);
}

}  // namespace optio::usecase
