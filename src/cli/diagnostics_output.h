// How every command reports diagnostics: the `--json` shape and the exit-code band.
#pragma once

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/diagnostic.h"

namespace optio::cli {

// {"code", "severity", "file", "line", "column", "end_line", "end_column",
//  "message", "element", "notes", "source_line"}; documented in docs/cli.md.
[[nodiscard]] nlohmann::json diagnostic_to_json(const Diagnostic& diagnostic);
[[nodiscard]] nlohmann::json diagnostics_to_json(const DiagnosticList& diagnostics);

// ok when clean, warnings when only warnings, input_error when any error.
[[nodiscard]] ExitCode exit_code_for(const DiagnosticList& diagnostics);

}  // namespace optio::cli
