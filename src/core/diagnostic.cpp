#include "core/diagnostic.h"

#include <algorithm>

namespace optio {

const char* to_string(Severity severity) {
    switch (severity) {
        case Severity::info: return "info";
        case Severity::warning: return "warning";
        case Severity::error: return "error";
    }
    return "error";
}

std::string SourceSpan::to_string() const {
    if (!known()) return file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {
Diagnostic& push(std::vector<Diagnostic>& items, Severity severity, std::string code, SourceSpan span,
                 std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.severity = severity;
    diagnostic.span = std::move(span);
    diagnostic.message = std::move(message);
    items.push_back(std::move(diagnostic));
    return items.back();
}
}  // namespace

Diagnostic& DiagnosticList::error(std::string code, SourceSpan span, std::string message) {
    return push(items_, Severity::error, std::move(code), std::move(span), std::move(message));
}
Diagnostic& DiagnosticList::warning(std::string code, SourceSpan span, std::string message) {
    return push(items_, Severity::warning, std::move(code), std::move(span), std::move(message));
}
Diagnostic& DiagnosticList::info(std::string code, SourceSpan span, std::string message) {
    return push(items_, Severity::info, std::move(code), std::move(span), std::move(message));
}

void DiagnosticList::append(const DiagnosticList& other) {
    items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

bool DiagnosticList::has_errors() const {
    return std::any_of(items_.begin(), items_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}
bool DiagnosticList::has_warnings() const {
    return std::any_of(items_.begin(), items_.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::warning; });
}
std::size_t DiagnosticList::error_count() const {
    return static_cast<std::size_t>(std::count_if(
        items_.begin(), items_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

DiagnosticError::DiagnosticError(Diagnostic diagnostic)
    : std::runtime_error(diagnostic.message), diagnostic_(std::move(diagnostic)) {}

std::string format_diagnostic(const Diagnostic& d) {
    std::string out;
    std::string where = d.span.to_string();
    if (where.empty() && !d.element.empty()) where = d.element;
    if (!where.empty()) out += where + ": ";
    out += to_string(d.severity);
    out += ": " + d.message + " [" + d.code + "]";
    if (!d.element.empty() && d.span.known()) out += " (in " + d.element + ")";
    out += "\n";
    if (!d.source_line.empty()) {
        out += "    " + d.source_line + "\n";
        if (d.span.column > 0) {
            // The source line is cut at 200 characters (line_of); keep the caret within it.
            const std::size_t column = std::min<std::size_t>(d.span.column, d.source_line.size() + 1);
            std::string caret(column - 1, ' ');
            // Keep tabs aligned with the source line.
            for (std::size_t i = 0; i < caret.size() && i < d.source_line.size(); ++i)
                if (d.source_line[i] == '\t') caret[i] = '\t';
            std::size_t width = 1;
            if (d.span.end_line == d.span.line && d.span.end_column >= d.span.column)
                width = std::min<std::size_t>(d.span.end_column - d.span.column + 1, 200);
            out += "    " + caret + std::string(width, '^') + "\n";
        }
    }
    for (const auto& note : d.notes) out += "  note: " + note + "\n";
    return out;
}

std::string format_diagnostics(const DiagnosticList& diagnostics) {
    std::string out;
    for (const auto& d : diagnostics) out += format_diagnostic(d);
    return out;
}

std::string line_of(std::string_view text, std::uint32_t line) {
    if (line == 0) return {};
    std::size_t pos = 0;
    for (std::uint32_t current = 1; current < line; ++current) {
        pos = text.find('\n', pos);
        if (pos == std::string_view::npos) return {};
        ++pos;
    }
    std::size_t end = text.find('\n', pos);
    std::string_view result = text.substr(pos, end == std::string_view::npos ? text.size() - pos : end - pos);
    if (!result.empty() && result.back() == '\r') result.remove_suffix(1);
    if (result.size() > 200) result = result.substr(0, 200);  // keep carets readable on minified input
    return std::string(result);
}

SourceSpan span_at(std::string file, int line, int column) {
    SourceSpan span;
    span.file = std::move(file);
    if (line >= 0) {
        span.line = static_cast<std::uint32_t>(line + 1);
        span.column = static_cast<std::uint32_t>(column < 0 ? 1 : column + 1);
    }
    return span;
}

}  // namespace optio
