// Diagnostics shared by every stage: a stable code, a severity, a source span,
// the element it concerns (a PDDL name or a use-case box/edge id) and notes.
// Parsers throw DiagnosticError internally; module boundaries return Result<T>.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace optio {

enum class Severity { info, warning, error };

[[nodiscard]] const char* to_string(Severity severity);

// 1-based line and column; 0 means "unknown". end_* are inclusive and optional.
struct SourceSpan {
    std::string file;
    std::uint32_t line = 0;
    std::uint32_t column = 0;
    std::uint32_t end_line = 0;
    std::uint32_t end_column = 0;

    [[nodiscard]] bool known() const { return line != 0; }
    // "file:line:col", or just "file" when the position is unknown.
    [[nodiscard]] std::string to_string() const;
    bool operator==(const SourceSpan&) const = default;
};

struct Diagnostic {
    std::string code;  // stable, e.g. "pddl.undeclared-predicate"
    Severity severity = Severity::error;
    SourceSpan span;
    std::string message;             // one line, no trailing period needed
    std::string element;             // id of the element concerned, may be empty
    std::vector<std::string> notes;  // e.g. "did you mean 'robot-at'?"
    std::string source_line;         // the offending source line, for the caret display
};

class DiagnosticList {
public:
    void add(Diagnostic diagnostic) { items_.push_back(std::move(diagnostic)); }
    Diagnostic& error(std::string code, SourceSpan span, std::string message);
    Diagnostic& warning(std::string code, SourceSpan span, std::string message);
    Diagnostic& info(std::string code, SourceSpan span, std::string message);
    void append(const DiagnosticList& other);

    [[nodiscard]] bool has_errors() const;
    [[nodiscard]] bool has_warnings() const;
    [[nodiscard]] std::size_t error_count() const;
    [[nodiscard]] bool empty() const { return items_.empty(); }
    [[nodiscard]] std::size_t size() const { return items_.size(); }
    [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
    [[nodiscard]] std::vector<Diagnostic>& items() { return items_; }
    [[nodiscard]] auto begin() const { return items_.begin(); }
    [[nodiscard]] auto end() const { return items_.end(); }

private:
    std::vector<Diagnostic> items_;
};

// Thrown inside parsers; caught at the module boundary and turned into a Result.
class DiagnosticError : public std::runtime_error {
public:
    explicit DiagnosticError(Diagnostic diagnostic);
    [[nodiscard]] const Diagnostic& diagnostic() const { return diagnostic_; }

private:
    Diagnostic diagnostic_;
};

// Human-readable rendering:
//   file:3:7: error: undeclared predicate 'at' [pddl.undeclared-predicate]
//       (at ?x)
//        ^
//     note: did you mean 'robot-at'?
[[nodiscard]] std::string format_diagnostic(const Diagnostic& diagnostic);
[[nodiscard]] std::string format_diagnostics(const DiagnosticList& diagnostics);

// A span from a parser's 0-based position (yaml-cpp's Mark); only the file when `line` < 0.
[[nodiscard]] SourceSpan span_at(std::string file, int line, int column);

// An error located at a yaml-cpp YAML::Mark (a node's Mark(), a YAML::Exception's mark): any
// 0-based `line` and `column` will do, so core needs no yaml-cpp.
template <class Mark>
requires requires(const Mark& mark) {
    mark.line;
    mark.column;
}
[[nodiscard]] Diagnostic yaml_error(std::string code, std::string file, const Mark& mark,
                                    std::string message) {
    Diagnostic diagnostic;
    diagnostic.code = std::move(code);
    diagnostic.span = span_at(std::move(file), mark.line, mark.column);
    diagnostic.message = std::move(message);
    return diagnostic;
}

// Returns the 1-based line `line` of `text` (without newline), or "" if out of range.
[[nodiscard]] std::string line_of(std::string_view text, std::uint32_t line);

}  // namespace optio
