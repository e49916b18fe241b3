#include "service_yaml_properties.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "service/config.h"
#include "service/schedule.h"

namespace optio::service::fuzzing {
namespace {

constexpr const char* FILE_NAME = "fuzz.yaml";
constexpr Time START = 1'798'156'800'000;  // 2026-12-25T00:00:00Z
constexpr Time WEEK = 7LL * 24 * 60 * 60 * 1000;

template <class T>
std::string refusal_problem(const Result<T>& read, const char* code_prefix) {
    if (!read.diagnostics().has_errors()) return "refused without an error";
    for (const auto& diagnostic : read.diagnostics()) {
        if (diagnostic.severity != Severity::error) continue;
        if (diagnostic.code.empty() || diagnostic.code.rfind(code_prefix, 0) != 0 ||
            diagnostic.message.empty())
            return std::string("an error without a ") + code_prefix +
                   "* code or a message: " + format_diagnostic(diagnostic);
        if (diagnostic.span.file != FILE_NAME || !diagnostic.span.known())
            return std::string("an error not located in ") + FILE_NAME + ": " + format_diagnostic(diagnostic);
    }
    return {};
}

std::string printable(const nlohmann::json& value) {
    return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string same_entries(const Schedule& first, const Schedule& second) {
    if (first.timezone != second.timezone) return "the time zone changed: " + second.timezone;
    if (first.entries.size() != second.entries.size()) return "the number of entries changed";
    for (std::size_t i = 0; i < first.entries.size(); ++i) {
        // Compared as JSON values: a field's text need not be UTF-8, which dump() refuses.
        const auto before = to_json(first.entries[i]);
        const auto after = to_json(second.entries[i]);
        if (before != after)
            return "entry " + std::to_string(i) + " changed: " + printable(before) + " -> " +
                   printable(after);
    }
    return {};
}

std::string calendar_problem(const Schedule& schedule) {
    const auto found = occurrences(schedule, START, START + WEEK);
    for (std::size_t i = 0; i < found.size(); ++i) {
        if (found[i].at < START || found[i].at >= START + WEEK) return "an occurrence outside its window";
        if (i > 0 && found[i].at < found[i - 1].at) return "occurrences out of order";
        if (schedule.find(found[i].entry) == nullptr) return "an occurrence of no entry";
    }
    if (const auto next = next_occurrence(schedule, START); next && *next <= START)
        return "the next occurrence is not after the start";
    for (const auto& entry : schedule.entries)
        if (describe(schedule, entry).empty()) return "an entry without a description";
    return {};
}

std::string condition_problem(const NumericCondition& condition) {
    const auto again = parse_condition(condition.text, "again");
    if (!again.ok()) return "the condition '" + condition.text + "' does not read again";
    if (again->variable != condition.variable || again->op != condition.op ||
        again->number != condition.number)
        return "the condition '" + condition.text + "' reads again to another";
    return {};
}

}  // namespace

std::string schedule_problem(std::string_view input) {
    const auto read = parse_schedule(std::string(input), FILE_NAME);
    // Request fields are refused with the mission request's codes (service.*, usecase.*).
    if (!read.ok()) return refusal_problem(read, "");
    const std::string written = schedule_yaml(*read);
    const auto again = parse_schedule(written, "written.yaml");
    if (!again.ok())
        return "the written schedule does not read:\n" + written + format_diagnostics(again.diagnostics());
    if (auto changed = same_entries(*read, *again); !changed.empty()) return changed + "\n" + written;
    if (schedule_yaml(*again) != written) return "written twice, the texts differ:\n" + written;
    return calendar_problem(*read);
}

std::string service_config_problem(std::string_view input) {
    const auto read = parse_service_config(std::string(input), FILE_NAME);
    if (!read.ok()) return refusal_problem(read, "service.");
    for (const auto& [id, policy] : read->use_cases) {
        if (policy.estimate_ms <= 0) return "use case '" + id + "' has no positive estimate";
        if (read->policy_of(id).label.empty()) return "use case '" + id + "' has no label";
    }
    if (read->idle) {
        if (read->idle->use_case.empty()) return "an idle use case without a name";
        if (read->idle->when) return condition_problem(*read->idle->when);
    }
    return {};
}

int trap_on_problem(const char* target, const std::string& problem) {
    if (problem.empty()) return 0;
    std::fprintf(stderr, "%s property violated: %s\n", target, problem.c_str());
    __builtin_trap();
}

}  // namespace optio::service::fuzzing
