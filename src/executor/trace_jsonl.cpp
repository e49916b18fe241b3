#include "executor/trace_jsonl.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace optio::executor {

namespace {

void put(nlohmann::ordered_json& json, const char* key, const std::string& value) {
    if (!value.empty()) json[key] = value;
}

void put(nlohmann::ordered_json& json, const char* key, const std::vector<std::string>& values) {
    if (!values.empty()) json[key] = values;
}

std::string stamp(std::int64_t ms) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "[%4lld.%03llds]", static_cast<long long>(ms / 1000),
                  static_cast<long long>(ms % 1000));
    return buffer;
}

}  // namespace

std::string event_to_json(const RunEvent& event) {
    nlohmann::ordered_json json;
    json["seq"] = event.sequence;
    json["t_ms"] = event.at_ms;
    json["event"] = to_string(event.kind);
    put(json, "message", event.message);
    put(json, "action", event.action);
    if (event.step >= 0) json["step"] = event.step;
    put(json, "command_id", event.command_id);
    put(json, "command", event.command);
    put(json, "plan", event.plan);
    put(json, "added", event.added);
    put(json, "deleted", event.deleted);
    put(json, "values", event.values);
    put(json, "overruled", event.overruled);
    put(json, "variable", event.variable);
    put(json, "value", event.value);
    put(json, "reason", event.reason);
    put(json, "source", event.source);
    // Robot messages may hold any bytes; never let them break the trace.
    return json.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

Result<std::unique_ptr<TraceWriter>> TraceWriter::open(const std::string& path) {
    std::ofstream out(path, std::ios::trunc);
    if (!out) {
        DiagnosticList diagnostics;
        diagnostics.error("executor.trace-unwritable", SourceSpan{path, 0, 0},
                          "cannot write the trace file '" + path + "'");
        return diagnostics;
    }
    return std::unique_ptr<TraceWriter>(new TraceWriter(std::move(out)));
}

void TraceWriter::write(const RunEvent& event) {
    out_ << event_to_json(event) << '\n';
    out_.flush();
}

void ProgressPrinter::print(const RunEvent& event) {
    const auto at = stamp(event.at_ms);
    switch (event.kind) {
        case EventKind::run_started:
        case EventKind::no_plan:
        case EventKind::fallback:
        case EventKind::divergence:
        case EventKind::checkpoint_recovery:
        case EventKind::malformed_message:
        case EventKind::warning:
        case EventKind::alert:
        case EventKind::robot_status:
        case EventKind::stop_requested:
        case EventKind::goal_reached:
        case EventKind::run_finished:
        case EventKind::action_failed:
        case EventKind::command_failed:
        case EventKind::command_cancelled:
        case EventKind::command_timeout: out_ << at << " " << event.message << "\n"; break;
        case EventKind::plan:
        case EventKind::replan:
            out_ << at << " " << event.message << "\n";
            for (std::size_t i = 0; i < event.plan.size(); ++i)
                out_ << "           " << i << ": " << event.plan[i] << "\n";
            break;
        case EventKind::action_started: out_ << at << " " << event.message << "\n"; break;
        case EventKind::command_sent: out_ << at << "     -> " << event.command << "\n"; break;
        case EventKind::facts_changed:
            // Effects are shown with -v, or when the sensed world overruled the prediction.
            if (verbose_ || event.source == "observation" || !event.overruled.empty())
                out_ << at << "     " << event.message << "\n";
            break;
        case EventKind::variable_update:
            if (verbose_) out_ << at << "     " << event.message << "\n";
            break;
        case EventKind::action_done:
        case EventKind::command_accepted:
        case EventKind::command_done:
            if (verbose_) out_ << at << "     " << event.message << "\n";
            break;
    }
    out_.flush();
}

}  // namespace optio::executor
