// Located diagnostics for the service's YAML files (service.yaml,
// schedule.yaml): "FILE:LINE:COL" from a yaml-cpp mark (0-based there,
// 1-based in the span).
#pragma once

#include <string>

#include <yaml-cpp/mark.h>

#include "core/diagnostic.h"

namespace optio::service {

[[nodiscard]] inline Diagnostic yaml_error(std::string code, const std::string& file, const YAML::Mark& mark,
                                           std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.span = span_at(file, mark.line, mark.column);
    diagnostic.message = std::move(message);
    return diagnostic;
}

}  // namespace optio::service
