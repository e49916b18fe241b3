#include "service/schedule.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include <nlohmann/json.hpp>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include "core/file.h"
#include "core/text.h"
#include "service/arbiter.h"
#include "service/mission_json.h"
#include "usecase/robot_profile.h"

namespace optio::service {

namespace {

using json = nlohmann::json;

constexpr int MAX_YAML_DEPTH = 8;
constexpr std::int64_t DAY_MS = 24LL * 60 * 60 * 1000;

Diagnostic entry_error(const std::string& code, const std::string& field, const std::string& message) {
    Diagnostic diagnostic;
    diagnostic.code = code;
    diagnostic.span.file = "$." + field;
    diagnostic.element = field;
    diagnostic.message = "$." + field + ": " + message;
    return diagnostic;
}

[[noreturn]] void fail(const std::string& code, const std::string& field, const std::string& message) {
    throw DiagnosticError(entry_error(code, field, message));
}

const std::string& text_of(const json& value, const std::string& field, const std::string& code) {
    if (!value.is_string()) fail(code, field, "expected a string");
    const auto& text = value.get_ref<const std::string&>();
    if (text.size() > MAX_REQUEST_TEXT)
        fail(code, field, "longer than " + std::to_string(MAX_REQUEST_TEXT) + " characters");
    return text;
}

const json& list_of(const json& value, const std::string& field, const std::string& code, std::size_t limit) {
    if (!value.is_array()) fail(code, field, "expected a list");
    if (value.size() > limit) fail(code, field, "more than " + std::to_string(limit) + " items");
    return value;
}

// "12:45" -> 765; "9:00" too.
std::optional<int> minute_of_day(const std::string& text) {
    const auto colon = text.find(':');
    if (colon == std::string::npos || colon == 0 || colon > 2 || text.size() != colon + 3)
        return std::nullopt;
    int hour = -1;
    int minute = -1;
    const auto parse = [&](std::size_t from, std::size_t to, int& out) {
        const auto [end, error] = std::from_chars(text.data() + from, text.data() + to, out);
        return error == std::errc() && end == text.data() + to;
    };
    if (!parse(0, colon, hour) || !parse(colon + 1, text.size(), minute)) return std::nullopt;
    if (hour < 0 || hour > 23 || minute < 0 || minute > 59) return std::nullopt;
    return hour * 60 + minute;
}

std::string minute_text(int minute) {
    char buffer[16];
    std::snprintf(buffer, sizeof buffer, "%02d:%02d", minute / 60, minute % 60);
    return buffer;
}

// "10m", "90s", "2h", "250ms"; nullopt unless positive.
std::optional<std::int64_t> duration_ms(const std::string& text) {
    if (text.size() > 1 && text.back() == 'h') {
        const auto minutes = usecase::parse_duration(text.substr(0, text.size() - 1) + "m");
        if (!minutes || minutes->count() <= 0) return std::nullopt;
        return minutes->count() * 60;
    }
    const auto duration = usecase::parse_duration(text);
    if (!duration || duration->count() <= 0) return std::nullopt;
    return duration->count();
}

std::string duration_text(std::int64_t ms) {
    if (ms % 3'600'000 == 0) return std::to_string(ms / 3'600'000) + "h";
    if (ms % 60'000 == 0) return std::to_string(ms / 60'000) + "m";
    if (ms % 1000 == 0) return std::to_string(ms / 1000) + "s";
    return std::to_string(ms) + "ms";
}

// Plain scalars are typed as YAML's core schema types them (integers, true/false, null); quoted ones are
// text.
json yaml_to_json(const YAML::Node& node, int depth) {
    if (depth > MAX_YAML_DEPTH)
        throw DiagnosticError(yaml_error("schedule.shape", "", node.Mark(), "nested too deeply"));
    if (node.IsMap()) {
        json out = json::object();
        for (const auto& item : node) {
            if (!item.first.IsScalar())
                throw DiagnosticError(
                    yaml_error("schedule.shape", "", item.first.Mark(), "keys must be words"));
            out[item.first.Scalar()] = yaml_to_json(item.second, depth + 1);
        }
        return out;
    }
    if (node.IsSequence()) {
        json out = json::array();
        for (const auto& item : node) out.push_back(yaml_to_json(item, depth + 1));
        return out;
    }
    if (!node.IsScalar()) return nullptr;
    const auto& text = node.Scalar();
    // The writer could not give it back byte for byte (yaml-cpp escapes what is not UTF-8).
    if (!is_utf8(text))
        throw DiagnosticError(yaml_error("schedule.bad-text", "", node.Mark(), "not UTF-8 text"));
    if (node.Tag() == "!") return text;  // quoted
    if (text == "true") return true;
    if (text == "false") return false;
    if (text.empty() || text == "~" || text == "null") return nullptr;
    std::int64_t number = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error == std::errc() && end == text.data() + text.size()) return number;
    return text;
}

// The YAML node a "$.field[index].key..." path names inside an entry's node; the deepest one found.
YAML::Node node_at(const YAML::Node& entry, const std::string& path) {
    if (path.rfind("$.", 0) != 0) return entry;
    YAML::Node node = entry;
    std::size_t at = 2;
    for (int depth = 0; at < path.size() && depth < MAX_YAML_DEPTH; ++depth) {
        if (path[at] == '[') {
            std::size_t index = 0;
            const auto [end, error] = std::from_chars(path.data() + at + 1, path.data() + path.size(), index);
            if (error != std::errc() || !node.IsSequence() || index >= node.size()) return node;
            node.reset(node[index]);
            at = path.find(']', at);
            at = at == std::string::npos ? path.size() : at + 1;
            if (at < path.size() && path[at] == '.') ++at;
            continue;
        }
        const auto end = path.find_first_of(".[", at);
        const auto key = path.substr(at, end == std::string::npos ? std::string::npos : end - at);
        if (!node.IsMap()) return node;
        bool found = false;
        for (const auto& item : node) {
            if (item.first.IsScalar() && item.first.Scalar() == key) {
                node.reset(item.second);
                found = true;
                break;
            }
        }
        if (!found) return node;
        at = end == std::string::npos ? path.size() : (path[end] == '.' ? end + 1 : end);
    }
    return node;
}

// A "$.field" diagnostic of an entry, located in the file at the field's node; its position inside
// the field's text (":1:C") moves the column on.
void locate(Diagnostic& diagnostic, const YAML::Node& entry, const std::string& file) {
    const std::string path = diagnostic.span.file;
    const auto inner = diagnostic.span.line == 1 ? diagnostic.span.column : 0U;
    const auto node = node_at(entry, path);
    const auto mark = node.Mark();
    diagnostic.span = span_at(file, mark.line, mark.column);
    if (inner > 1 && node.IsScalar()) diagnostic.span.column += inner - 1 + (node.Tag() == "!" ? 1 : 0);
    if (path.rfind("$.", 0) == 0) diagnostic.element = path.substr(2);
}

AfterDowntime read_policy(const json& value, std::int64_t& late_ms) {
    const std::string field = "after_downtime";
    const char* expected = "expected skip or {late: DURATION} (late: 30m)";
    if (value.is_string()) {
        if (value.get<std::string>() != "skip") fail("schedule.bad-policy", field, expected);
        return AfterDowntime::skip;
    }
    if (!value.is_object() || value.size() != 1 || !value.contains("late"))
        fail("schedule.bad-policy", field, expected);
    const auto& text = text_of(value["late"], field + ".late", "schedule.bad-duration");
    const auto ms = duration_ms(text);
    if (!ms)
        fail("schedule.bad-duration", field + ".late", "expected a duration such as 30m, got '" + text + "'");
    late_ms = *ms;
    return AfterDowntime::late;
}

void read_schedule_field(const std::string& key, const json& value, ScheduleEntry& entry) {
    if (key == "id") {
        const auto& id = text_of(value, key, "schedule.bad-id");
        if (!is_project_name(id))
            fail("schedule.bad-id", key, "letters, digits, '_' and '-' only, got '" + id + "'");
        entry.id = id;
    } else if (key == "at") {
        const auto& text = text_of(value, key, "schedule.bad-time");
        const auto minute = minute_of_day(text);
        if (!minute)
            fail("schedule.bad-time", key, "expected a local time HH:MM such as 12:45, got '" + text + "'");
        entry.at_minute = minute;
    } else if (key == "once") {
        const auto& text = text_of(value, key, "schedule.bad-time");
        const auto at = parse_iso_time(text);
        if (!at)
            fail("schedule.bad-time", key,
                 "expected a time with its zone such as 2026-12-24T16:00:00+01:00, got '" + text + "'");
        entry.once = at;
        entry.once_text = text;
    } else if (key == "days") {
        const auto& days = list_of(value, key, "schedule.bad-day", 7);
        for (std::size_t i = 0; i < days.size(); ++i) {
            const auto field = key + "[" + std::to_string(i) + "]";
            const auto& name = text_of(days[i], field, "schedule.bad-day");
            const auto day = calendar::weekday_from(name);
            if (!day)
                fail("schedule.bad-day", field,
                     "expected mon, tue, wed, thu, fri, sat or sun, got '" + name + "'");
            entry.days.push_back(*day);
        }
        std::sort(entry.days.begin(), entry.days.end());
        entry.days.erase(std::unique(entry.days.begin(), entry.days.end()), entry.days.end());
        if (entry.days.empty())
            fail("schedule.bad-day", key, "give at least one day, or leave days out (daily)");
    } else if (key == "timezone") {
        const auto& name = text_of(value, key, "schedule.bad-zone");
        auto zone = calendar::TimeZone::find(name);
        if (!zone.ok()) {
            auto diagnostic = zone.diagnostics().items().front();
            diagnostic.span.file = "$." + key;
            diagnostic.element = key;
            diagnostic.message = "$." + key + ": " + diagnostic.message;
            throw DiagnosticError(diagnostic);
        }
        entry.timezone = name;
    } else if (key == "except") {
        const auto& dates = list_of(value, key, "schedule.bad-date", MAX_EXCEPT_DATES);
        for (std::size_t i = 0; i < dates.size(); ++i) {
            const auto field = key + "[" + std::to_string(i) + "]";
            const auto& text = text_of(dates[i], field, "schedule.bad-date");
            const auto date = calendar::parse_date(text);
            if (!date)
                fail("schedule.bad-date", field, "expected a date such as 2026-12-25, got '" + text + "'");
            entry.except.push_back(*date);
        }
        std::sort(entry.except.begin(), entry.except.end());
    } else if (key == "deadline") {
        const auto& text = text_of(value, key, "schedule.bad-duration");
        const auto ms = duration_ms(text);
        if (!ms)
            fail("schedule.bad-duration", key,
                 "expected a duration after the occurrence such as 10m, got '" + text + "'");
        entry.deadline_ms = ms;
    } else if (key == "after_downtime") {
        entry.after_downtime = read_policy(value, entry.late_ms);
    } else if (key == "earliest_start") {
        fail("schedule.bad-field", key, "an entry starts at its 'at' or 'once' time");
    }
}

bool is_schedule_field(const std::string& key) {
    static const char* const keys[] = {"id",     "at",       "once",           "days",          "timezone",
                                       "except", "deadline", "after_downtime", "earliest_start"};
    return std::any_of(std::begin(keys), std::end(keys), [&](const char* name) { return key == name; });
}

// Throws DiagnosticError; caught in parse_schedule.
class ScheduleReader {
public:
    ScheduleReader(std::string file, const EntryCheck& check) : file_(std::move(file)), check_(check) {}

    Schedule read(const YAML::Node& root) {
        Schedule schedule;
        if (!root || root.IsNull()) return schedule;
        if (!root.IsMap())
            fail_at("schedule.shape", root, "schedule.yaml must be a mapping (timezone, entries)");
        for (const auto& item : root) {
            const auto key = item.first.as<std::string>();
            if (key == "timezone") {
                if (!item.second.IsScalar())
                    fail_at("schedule.bad-zone", item.second, "'timezone' must be a name");
                auto zone = calendar::TimeZone::find(item.second.Scalar());
                if (!zone.ok()) {
                    auto diagnostic = zone.diagnostics().items().front();
                    const auto mark = item.second.Mark();
                    diagnostic.span = span_at(file_, mark.line, mark.column);
                    throw DiagnosticError(diagnostic);
                }
                schedule.timezone = item.second.Scalar();
            } else if (key == "entries") {
                if (!item.second.IsSequence() && !item.second.IsNull())
                    fail_at("schedule.shape", item.second, "'entries' must be a list of entries");
                if (item.second.size() > MAX_SCHEDULE_ENTRIES)
                    fail_at("schedule.shape", item.second,
                            "more than " + std::to_string(MAX_SCHEDULE_ENTRIES) + " entries");
                for (const auto& node : item.second) schedule.entries.push_back(read_entry(node, schedule));
            } else {
                fail_at("schedule.unknown-key", item.first, "unknown key '" + key + "' (timezone, entries)");
            }
        }
        return schedule;
    }

private:
    [[noreturn]] void fail_at(const std::string& code, const YAML::Node& node,
                              const std::string& message) const {
        throw DiagnosticError(yaml_error(code, file_, node.Mark(), message));
    }

    ScheduleEntry read_entry(const YAML::Node& node, const Schedule& schedule) const {
        if (!node.IsMap())
            fail_at("schedule.shape", node, "an entry must be a mapping (id, usecase, at or once, ...)");
        json value;
        try {
            value = yaml_to_json(node, 0);
        } catch (const DiagnosticError& error) {
            auto diagnostic = error.diagnostic();
            diagnostic.span.file = file_;
            throw DiagnosticError(diagnostic);
        }
        if (!value.contains("id")) fail_at("schedule.bad-id", node, "an entry needs an 'id'");
        auto entry = entry_from_json(value);
        if (!entry.ok()) throw_located(entry.diagnostics(), node);
        if (schedule.find(entry->id))
            fail_at("schedule.duplicate-id", node["id"], "a second entry '" + entry->id + "'");
        if (check_) {
            auto refused = check_(*entry);
            if (refused.has_errors()) throw_located(refused, node);
        }
        return std::move(entry).value();
    }

    [[noreturn]] void throw_located(const DiagnosticList& diagnostics, const YAML::Node& node) const {
        for (const auto& item : diagnostics) {
            if (item.severity != Severity::error) continue;
            auto diagnostic = item;
            locate(diagnostic, node, file_);
            throw DiagnosticError(diagnostic);
        }
        throw DiagnosticError(yaml_error("schedule.shape", file_, node.Mark(), "refused"));
    }

    std::string file_;
    const EntryCheck& check_;
};

void emit_json(YAML::Emitter& out, const json& value) {
    if (value.is_object()) {
        out << YAML::BeginMap;
        for (const auto& [key, item] : value.items()) {
            out << YAML::Key << key << YAML::Value;
            emit_json(out, item);
        }
        out << YAML::EndMap;
    } else if (value.is_array()) {
        out << YAML::Flow << YAML::BeginSeq;
        for (const auto& item : value) emit_json(out, item);
        out << YAML::EndSeq;
    } else if (value.is_string()) {
        out << YAML::DoubleQuoted << value.get<std::string>();
    } else if (value.is_boolean()) {
        out << (value.get<bool>() ? "true" : "false");
    } else if (value.is_number_integer()) {
        out << value.get<std::int64_t>();
    } else {
        out << YAML::Null;
    }
}

}  // namespace

const ScheduleEntry* Schedule::find(const std::string& id) const {
    const auto it =
        std::find_if(entries.begin(), entries.end(), [&](const auto& entry) { return entry.id == id; });
    return it == entries.end() ? nullptr : &*it;
}

Result<ScheduleEntry> entry_from_json(const json& value) {
    if (!value.is_object()) return entry_error("schedule.shape", "", "an entry must be a JSON object");
    ScheduleEntry entry;
    json request = json::object();
    try {
        for (const auto& [key, item] : value.items()) {
            if (!is_schedule_field(key)) {
                request[key] = item;
            } else if (!item.is_null()) {
                read_schedule_field(key, item, entry);
            }
        }
    } catch (const DiagnosticError& error) {
        return error.diagnostic();
    }
    if (entry.at_minute && entry.once)
        return entry_error("schedule.bad-when", "once", "an entry has 'at' (recurring) or 'once', not both");
    if (!entry.at_minute && !entry.once)
        return entry_error("schedule.bad-when", "at",
                           "missing: 'at' (a local time, recurring) or 'once' (a time with its zone)");
    if (entry.once && !entry.days.empty())
        return entry_error("schedule.bad-when", "days", "a one-off entry ('once') has no days");
    auto parsed = request_from_json(request);
    if (!parsed.ok()) return parsed.diagnostics();
    entry.request = std::move(parsed).value();
    return entry;
}

json to_json(const ScheduleEntry& entry) {
    json out = json::object();
    out["id"] = entry.id;
    const auto request = to_json(entry.request);
    for (const auto& [key, item] : request.items()) {
        if (key == "earliest_start" || key == "deadline") continue;
        if (item.is_null() || (item.is_string() && item.get<std::string>().empty()) ||
            (item.is_array() && item.empty()) || (item.is_object() && item.empty()))
            continue;
        out[key] = item;
    }
    if (entry.at_minute) out["at"] = minute_text(*entry.at_minute);
    if (entry.once) out["once"] = entry.once_text.empty() ? iso_text(*entry.once) : entry.once_text;
    if (!entry.days.empty()) {
        json days = json::array();
        for (const auto day : entry.days) days.push_back(calendar::weekday_name(day));
        out["days"] = days;
    }
    if (!entry.timezone.empty()) out["timezone"] = entry.timezone;
    json except = json::array();
    for (const auto& date : entry.except) except.push_back(calendar::date_text(date));
    out["except"] = except;
    if (entry.deadline_ms) out["deadline"] = duration_text(*entry.deadline_ms);
    out["after_downtime"] = entry.after_downtime == AfterDowntime::skip
                                ? json("skip")
                                : json{{"late", duration_text(entry.late_ms)}};
    return out;
}

Result<Schedule> parse_schedule(const std::string& text, const std::string& file, const EntryCheck& check) {
    try {
        return ScheduleReader(file, check).read(YAML::Load(text));
    } catch (const DiagnosticError& error) {
        return error.diagnostic();
    } catch (const YAML::Exception& error) {
        return yaml_error("schedule.syntax", file, error.mark, "invalid YAML: " + error.msg);
    }
}

Result<Schedule> read_schedule(const std::string& path, const EntryCheck& check) {
    if (!std::filesystem::exists(path)) return Schedule{};
    auto text = read_text_file(path, "schedule.missing", "schedule");
    if (!text.ok()) return text.diagnostics();
    return parse_schedule(*text, path, check);
}

std::string schedule_yaml(const Schedule& schedule) {
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "timezone" << YAML::Value << schedule.timezone;
    out << YAML::Key << "entries" << YAML::Value << YAML::BeginSeq;
    for (const auto& entry : schedule.entries) {
        // The id and the use case first, so the file reads as a list of what is scheduled.
        auto fields = to_json(entry);
        out << YAML::BeginMap;
        for (const auto* key : {"id", "usecase"}) {
            out << YAML::Key << key << YAML::Value;
            emit_json(out, fields[key]);
            fields.erase(key);
        }
        for (const auto& [key, item] : fields.items()) {
            out << YAML::Key << key << YAML::Value;
            emit_json(out, item);
        }
        out << YAML::EndMap;
    }
    out << YAML::EndSeq << YAML::EndMap;
    return std::string("# Written by optio serve (the schedule API): comments are not kept.\n") +
           out.c_str() + "\n";
}

Result<bool> write_schedule(const std::string& path, const Schedule& schedule) {
    const auto fail = [&](const std::string& why) {
        Diagnostic diagnostic;
        diagnostic.code = "schedule.write-failed";
        diagnostic.span.file = path;
        diagnostic.message = "cannot write the schedule '" + path + "': " + why;
        return Result<bool>(diagnostic);
    };
    const auto temp = path + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << schedule_yaml(schedule);
        out.flush();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temp, ignored);
            return fail("cannot write its temporary file");
        }
    }
    std::error_code error;
    std::filesystem::rename(temp, path, error);
    if (error) {
        std::filesystem::remove(temp, error);
        return fail(error.message());
    }
    return true;
}

std::vector<Occurrence> occurrences_of(const ScheduleEntry& entry, const calendar::TimeZone& zone, Time from,
                                       Time to) {
    std::vector<Occurrence> out;
    if (to <= from) return out;
    to = std::min(to, from + MAX_WINDOW_DAYS * DAY_MS);
    const auto excepted = [&](Time at) {
        return std::binary_search(entry.except.begin(), entry.except.end(), zone.date_of(at));
    };
    if (entry.once) {
        if (*entry.once >= from && *entry.once < to)
            out.push_back({entry.id, *entry.once, excepted(*entry.once)});
        return out;
    }
    if (!entry.at_minute) return out;
    // A day either side: the local date of `from` may start before or after it in UTC.
    const auto first = calendar::add_days(zone.date_of(from), -1);
    const auto last = calendar::add_days(zone.date_of(to), 1);
    for (auto day = first; day <= last; day = calendar::add_days(day, 1)) {
        if (!entry.days.empty() &&
            !std::binary_search(entry.days.begin(), entry.days.end(), calendar::weekday(day)))
            continue;
        const Time at = zone.to_utc(day, *entry.at_minute);
        if (at < from || at >= to) continue;
        out.push_back({entry.id, at, std::binary_search(entry.except.begin(), entry.except.end(), day)});
    }
    return out;
}

std::vector<Occurrence> occurrences(const Schedule& schedule, Time from, Time to) {
    std::vector<Occurrence> out;
    std::map<std::string, calendar::TimeZone> zones;
    for (const auto& entry : schedule.entries) {
        const auto& name = schedule.zone_of(entry);
        auto it = zones.find(name);
        if (it == zones.end()) {
            auto zone = calendar::TimeZone::find(name);
            if (!zone.ok()) continue;  // checked when the entry was read
            it = zones.emplace(name, std::move(zone).value()).first;
        }
        auto found = occurrences_of(entry, it->second, from, to);
        out.insert(out.end(), found.begin(), found.end());
    }
    std::sort(out.begin(), out.end(), [](const Occurrence& a, const Occurrence& b) {
        return a.at != b.at ? a.at < b.at : a.entry < b.entry;
    });
    return out;
}

std::optional<Time> next_occurrence(const Schedule& schedule, Time after) {
    // Week by week, so a few days excepted in a row do not hide the next one.
    for (int week = 0; week * 7 < MAX_WINDOW_DAYS; ++week) {
        const Time from = after + 1 + week * 7 * DAY_MS;
        for (const auto& occurrence : occurrences(schedule, from, from + 7 * DAY_MS))
            if (!occurrence.excepted) return occurrence.at;
    }
    return std::nullopt;
}

std::string describe(const Schedule& schedule, const ScheduleEntry& entry) {
    if (entry.once) return "once at " + (entry.once_text.empty() ? iso_text(*entry.once) : entry.once_text);
    std::string days = "daily";
    if (!entry.days.empty()) {
        days.clear();
        for (const auto day : entry.days)
            days += (days.empty() ? "" : ", ") + std::string(calendar::weekday_name(day));
    }
    return days + " at " + minute_text(entry.at_minute.value_or(0)) + " " + schedule.zone_of(entry);
}

}  // namespace optio::service
