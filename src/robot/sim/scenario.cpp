#include "robot/sim/scenario.h"

#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "core/text.h"

namespace optio::robot::sim {

namespace {

std::string trim(std::string_view text) {
    std::size_t begin = 0;
    std::size_t end = text.size();
    while (begin < end && std::isspace(static_cast<unsigned char>(text[begin])) != 0) ++begin;
    while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1])) != 0) --end;
    return std::string(text.substr(begin, end - begin));
}

// Parses the inside of "(...)": comma-separated, optionally double-quoted arguments.
std::optional<std::vector<std::string>> parse_args(std::string_view text) {
    std::vector<std::string> args;
    if (trim(text).empty()) return args;
    std::size_t i = 0;
    while (i <= text.size()) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
        std::string arg;
        if (i < text.size() && text[i] == '"') {
            const auto close = text.find('"', i + 1);
            if (close == std::string_view::npos) return std::nullopt;
            arg = std::string(text.substr(i + 1, close - i - 1));
            i = close + 1;
            while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
        } else {
            const auto comma = text.find(',', i);
            const auto stop = comma == std::string_view::npos ? text.size() : comma;
            arg = trim(text.substr(i, stop - i));
            if (arg.empty()) return std::nullopt;
            i = stop;
        }
        args.push_back(arg);
        if (i >= text.size()) break;
        if (text[i] != ',') return std::nullopt;
        ++i;
    }
    return args;
}

class Reader {
public:
    Reader(std::string file, std::string_view text, bool empty_is_error)
        : file_(std::move(file)), text_(text), empty_is_error_(empty_is_error) {}

    Result<Scenario> read() {
        Scenario scenario;
        YAML::Node root;
        try {
            root = YAML::Load(std::string(text_));
        } catch (const YAML::ParserException& error) {
            SourceSpan span{file_, static_cast<std::uint32_t>(error.mark.line + 1),
                            static_cast<std::uint32_t>(error.mark.column + 1)};
            diagnostics_.error("scenario.yaml-syntax", span, "malformed YAML: " + error.msg).source_line =
                line_of(text_, span.line);
            return diagnostics_;
        }
        if (root.IsNull()) {
            if (!empty_is_error_) return scenario;  // no scenario text: nothing happens
            // An empty file is most likely a mistake (a wrong path, a save that failed).
            diagnostics_.error(
                "scenario.empty", SourceSpan{file_, 1, 1},
                "the scenario file is empty; give at least a 'name' (see docs/scenario-format.md)");
            return diagnostics_;
        }
        if (!root.IsMap()) {
            error("scenario.not-a-map", root, "a scenario is a map with keys such as 'events' and 'faults'");
            return diagnostics_;
        }
        check_keys(root, {"name", "description", "durations", "variables", "world", "events", "faults"},
                   "scenario");
        if (root["name"]) scenario.name = scalar(root["name"]);
        if (root["description"]) scenario.description = scalar(root["description"]);
        if (const auto durations = root["durations"]) {
            if (!durations.IsMap()) {
                error("scenario.durations", durations, "'durations' maps command names to durations");
            } else {
                for (const auto& entry : durations) {
                    const auto name = scalar(entry.first);
                    const auto value = duration(entry.second);
                    if (name == "default") {
                        scenario.default_duration = value;
                    } else {
                        scenario.durations[name] = value;
                    }
                }
            }
        }
        if (const auto variables = root["variables"]) {
            if (!variables.IsMap()) {
                error("scenario.variables", variables, "'variables' maps variable names to initial values");
            } else {
                for (const auto& entry : variables)
                    scenario.variables.emplace_back(scalar(entry.first), scalar(entry.second));
            }
        }
        if (const auto world = root["world"]) read_world(world, scenario);
        if (const auto events = root["events"]) {
            if (!events.IsSequence()) {
                error("scenario.events", events, "'events' is a list; each item has 'when' and what happens");
            } else {
                for (const auto& item : events) read_event(item, scenario);
            }
        }
        if (const auto faults = root["faults"]) {
            if (!faults.IsSequence()) {
                error("scenario.faults", faults, "'faults' is a list; each item names a 'command'");
            } else {
                for (const auto& item : faults) read_fault(item, scenario);
            }
        }
        if (diagnostics_.has_errors()) return diagnostics_;
        return {std::move(scenario), diagnostics_};
    }

private:
    // world: {point: [charging_base, hall01], patient: [patient01]}
    void read_world(const YAML::Node& world, Scenario& scenario) {
        if (!world.IsMap()) {
            error("scenario.world", world,
                  "'world' maps low-level action parameter names to the values this world knows");
            return;
        }
        for (const auto& entry : world) {
            const auto parameter = scalar(entry.first);
            if (!entry.second.IsSequence()) {
                error("scenario.world", entry.second,
                      "'" + parameter +
                          "' needs a list of the values this world knows, such as [hall01, hall02]");
                continue;
            }
            auto& known = scenario.world[parameter];
            for (const auto& value : entry.second) known.insert(scalar(value));
        }
    }

    void read_event(const YAML::Node& item, Scenario& scenario) {
        if (!item.IsMap()) {
            error("scenario.event", item, "an event is a map with 'when' and 'set', 'stuck' or 'malformed'");
            return;
        }
        check_keys(item, {"when", "set", "stuck", "malformed"}, "event");
        ScenarioEvent event;
        event.span = span(item);
        const auto when = item["when"];
        if (!when) {
            error("scenario.missing-when", item, "event without 'when' (after, during, at, fact or start)");
            return;
        }
        if (when.IsScalar() && scalar(when) == "start") {
            event.when.kind = TriggerKind::start;
        } else if (!when.IsMap()) {
            error("scenario.when", when, "'when' is 'start' or a map with one of after, during, at, fact");
            return;
        } else {
            check_keys(when, {"after", "during", "at", "fact", "nth", "delay"}, "when");
            int kinds = 0;
            if (when["after"]) {
                ++kinds;
                event.when.kind = TriggerKind::after_command;
                event.when.command = pattern(when["after"]);
            }
            if (when["during"]) {
                ++kinds;
                event.when.kind = TriggerKind::during_command;
                event.when.command = pattern(when["during"]);
            }
            if (when["at"]) {
                ++kinds;
                event.when.kind = TriggerKind::at_time;
                event.when.at = duration(when["at"]);
            }
            if (when["fact"]) {
                ++kinds;
                event.when.kind = TriggerKind::fact_true;
                event.when.fact = normalise_fact(scalar(when["fact"]));
            }
            if (kinds != 1) {
                error("scenario.when", when, "'when' needs exactly one of after, during, at, fact");
                return;
            }
            if (when["nth"]) {
                const auto text = scalar(when["nth"]);
                int value = 0;
                const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
                if (ec != std::errc() || ptr != text.data() + text.size() || value < 1) {
                    error("scenario.nth", when["nth"], "'nth' is a whole number from 1 (got '" + text + "')");
                } else {
                    event.when.occurrence = value;
                }
            }
            if (when["delay"]) event.when.delay = duration(when["delay"]);
        }
        if (const auto set = item["set"]) {
            if (!set.IsMap()) {
                error("scenario.set", set, "'set' maps variable names to values");
            } else {
                for (const auto& entry : set)
                    event.set.emplace_back(scalar(entry.first), scalar(entry.second));
            }
        }
        if (const auto stuck = item["stuck"]) {
            const auto text = to_lower(scalar(stuck));
            if (text == "true" || text == "false") {
                event.stuck = text == "true";
            } else {
                error("scenario.stuck", stuck, "'stuck' is true or false (got '" + text + "')");
            }
        }
        if (const auto malformed = item["malformed"]) {
            if (malformed.IsSequence()) {
                for (const auto& raw : malformed) event.malformed.push_back(scalar(raw));
            } else {
                event.malformed.push_back(scalar(malformed));
            }
        }
        if (event.set.empty() && !event.stuck && event.malformed.empty()) {
            error("scenario.event-empty", item, "event does nothing: give 'set', 'stuck' or 'malformed'");
            return;
        }
        scenario.events.push_back(std::move(event));
    }

    void read_fault(const YAML::Node& item, Scenario& scenario) {
        if (!item.IsMap()) {
            error("scenario.fault", item, "a fault is a map with 'command' and 'fail' or 'never_answer'");
            return;
        }
        check_keys(item, {"command", "fail", "never_answer", "reason", "nth"}, "fault");
        CommandFault fault;
        fault.span = span(item);
        if (!item["command"]) {
            error("scenario.fault", item, "fault without 'command'");
            return;
        }
        fault.command = pattern(item["command"]);
        if (const auto fail = item["fail"]) {
            const auto text = scalar(fail);
            int value = 0;
            const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (ec != std::errc() || ptr != text.data() + text.size() || value < 0) {
                error("scenario.fail", fail,
                      "'fail' is how many times the command fails (got '" + text + "')");
            }
            fault.fail_times = value;
        }
        if (const auto never = item["never_answer"]) fault.never_answer = to_lower(scalar(never)) == "true";
        if (const auto nth = item["nth"]) {
            const auto text = scalar(nth);
            int value = 0;
            const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
            if (ec != std::errc() || ptr != text.data() + text.size() || value < 1) {
                error("scenario.nth", nth, "'nth' is a whole number from 1 (got '" + text + "')");
            } else {
                fault.nth = value;
            }
        }
        if (const auto reason = item["reason"]) fault.reason = scalar(reason);
        if (fault.fail_times == 0 && !fault.never_answer) {
            error("scenario.fault-empty", item, "fault does nothing: give 'fail: N' or 'never_answer: true'");
            return;
        }
        scenario.faults.push_back(std::move(fault));
    }

    CommandPattern pattern(const YAML::Node& node) {
        const auto text = scalar(node);
        auto parsed = CommandPattern::parse(text);
        if (!parsed) {
            error("scenario.command-pattern", node,
                  "expected a command such as 'move' or 'move(hall_call)' (got '" + text + "')");
            return {};
        }
        return *parsed;
    }

    Millis duration(const YAML::Node& node) {
        const auto text = scalar(node);
        const auto parsed = parse_duration(text);
        if (!parsed) {
            auto& diagnostic =
                error("scenario.duration", node,
                      "expected a duration such as 250ms, 2s or 1.5s, at most 7 days (got '" + text + "')");
            diagnostic.notes.push_back("the longest duration is " + std::to_string(MAX_DURATION.count()) +
                                       " ms (7 days)");
            return Millis{0};
        }
        return *parsed;
    }

    std::string scalar(const YAML::Node& node) {
        if (!node.IsScalar()) {
            error("scenario.expected-scalar", node, "expected a single value here");
            return {};
        }
        return node.Scalar();
    }

    void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) {
        for (const auto& entry : map) {
            const auto key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
            if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
            auto& diagnostic =
                error("scenario.unknown-key", entry.first, "unknown key '" + key + "' in " + what);
            const auto suggestion = closest_match(key, allowed);
            if (!suggestion.empty()) diagnostic.notes.push_back("did you mean '" + suggestion + "'?");
        }
    }

    SourceSpan span(const YAML::Node& node) const {
        const auto mark = node.Mark();
        if (mark.line < 0) return SourceSpan{file_, 0, 0};
        return SourceSpan{file_, static_cast<std::uint32_t>(mark.line + 1),
                          static_cast<std::uint32_t>(mark.column + 1)};
    }

    Diagnostic& error(const std::string& code, const YAML::Node& node, const std::string& message) {
        auto where = span(node);
        auto& diagnostic = diagnostics_.error(code, where, message);
        diagnostic.source_line = line_of(text_, where.line);
        return diagnostic;
    }

    std::string file_;
    std::string_view text_;
    bool empty_is_error_ = false;
    DiagnosticList diagnostics_;
};

}  // namespace

bool CommandPattern::matches(const LowCommand& command) const {
    if (command.name != name) return false;
    return !args || *args == command.args;
}

std::string CommandPattern::to_string() const {
    if (!args) return name;
    std::string out = name + "(";
    for (std::size_t i = 0; i < args->size(); ++i) out += (i == 0 ? "" : ", ") + (*args)[i];
    return out + ")";
}

std::optional<CommandPattern> CommandPattern::parse(std::string_view text) {
    const auto cleaned = trim(text);
    const auto open = cleaned.find('(');
    CommandPattern pattern;
    pattern.name = trim(std::string_view(cleaned).substr(0, open));
    if (pattern.name.empty()) return std::nullopt;
    for (const char c : pattern.name) {
        if (std::isalnum(static_cast<unsigned char>(c)) == 0 && c != '_' && c != '-') return std::nullopt;
    }
    if (open == std::string::npos) return pattern;
    if (cleaned.back() != ')') return std::nullopt;
    auto args = parse_args(std::string_view(cleaned).substr(open + 1, cleaned.size() - open - 2));
    if (!args) return std::nullopt;
    pattern.args = std::move(*args);
    return pattern;
}

std::string normalise_fact(std::string_view text) {
    std::string out;
    bool space = false;
    for (const char c : to_lower(text)) {
        if (std::isspace(static_cast<unsigned char>(c)) != 0) {
            space = true;
            continue;
        }
        if (space && !out.empty() && out.back() != '(' && c != ')') out += ' ';
        space = false;
        out += c;
    }
    if (!out.empty() && out.front() != '(') out = "(" + out + ")";
    return out;
}

Millis Scenario::duration_of(const std::string& command) const {
    const auto it = durations.find(command);
    return it == durations.end() ? default_duration : it->second;
}

std::optional<Millis> parse_duration(std::string_view text) {
    const auto cleaned = trim(text);
    if (cleaned.empty()) return std::nullopt;
    std::size_t unit_start = 0;
    while (
        unit_start < cleaned.size() &&
        (std::isdigit(static_cast<unsigned char>(cleaned[unit_start])) != 0 || cleaned[unit_start] == '.')) {
        ++unit_start;
    }
    if (unit_start == 0) return std::nullopt;
    double value = 0.0;
    const auto number = cleaned.substr(0, unit_start);
    std::istringstream stream(number);
    stream >> value;
    if (!stream || !stream.eof()) return std::nullopt;
    const auto unit = trim(std::string_view(cleaned).substr(unit_start));
    double factor = 0.0;
    if (unit.empty() || unit == "ms") {
        factor = 1.0;
    } else if (unit == "s") {
        factor = 1000.0;
    } else if (unit == "m" || unit == "min") {
        factor = 60000.0;
    } else {
        return std::nullopt;
    }
    // Bounded before the conversion: a double beyond the range of Millis::rep has no defined cast.
    const double ms = value * factor;
    if (!(ms <= static_cast<double>(MAX_DURATION.count()))) return std::nullopt;
    return Millis{static_cast<Millis::rep>(ms + 0.5)};
}

Result<Scenario> read_scenario(std::string_view text, const std::string& file) {
    return Reader(file, text, false).read();
}

Result<Scenario> read_scenario_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        DiagnosticList diagnostics;
        diagnostics.error("scenario.unreadable", SourceSpan{path, 0, 0},
                          "cannot read scenario file '" + path + "'");
        return diagnostics;
    }
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    return Reader(path, text, true).read();
}

}  // namespace optio::robot::sim
