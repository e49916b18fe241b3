#include "cli/diagnostics_output.h"

namespace optio::cli {

nlohmann::json diagnostic_to_json(const Diagnostic& d) {
    return nlohmann::json{{"code", d.code},
                          {"severity", to_string(d.severity)},
                          {"file", d.span.file},
                          {"line", d.span.line},
                          {"column", d.span.column},
                          {"end_line", d.span.end_line},
                          {"end_column", d.span.end_column},
                          {"message", d.message},
                          {"element", d.element},
                          {"notes", d.notes},
                          {"source_line", d.source_line}};
}

nlohmann::json diagnostics_to_json(const DiagnosticList& diagnostics) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& d : diagnostics) out.push_back(diagnostic_to_json(d));
    return out;
}

ExitCode exit_code_for(const DiagnosticList& diagnostics) {
    if (diagnostics.has_errors()) return ExitCode::input_error;
    if (diagnostics.has_warnings()) return ExitCode::warnings;
    return ExitCode::ok;
}

}  // namespace optio::cli
