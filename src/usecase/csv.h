// RFC 4180 CSV: a header row, then records; fields separated by commas;
// a field in double quotes may hold commas, line breaks and doubled quotes
// (""). Records end with CRLF or LF; the last may end without one. A UTF-8
// byte order mark is skipped; completely empty lines are skipped. Every record
// must have as many fields as the header.
//
// Codes: csv.empty (no header row), csv.unterminated-quote,
// csv.quote-in-field (a quote inside an unquoted field),
// csv.text-after-quote (text between a closing quote and the separator),
// csv.column-count, csv.empty-column-name, csv.duplicate-column,
// csv.missing-file. Spans are file:line:col of the offending character.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.h"

namespace optio::usecase {

struct CsvRow {
    std::vector<std::string> cells;
    std::vector<std::uint32_t> lines;    // 1-based line of each cell's first character
    std::vector<std::uint32_t> columns;  // 1-based column of each cell's first character
    [[nodiscard]] std::uint32_t line() const { return lines.empty() ? 0 : lines.front(); }
};

struct CsvTable {
    std::string file;
    CsvRow header;
    std::vector<CsvRow> rows;

    // Index of the header column `name` (exact, after trimming spaces), if any.
    [[nodiscard]] std::optional<std::size_t> column(std::string_view name) const;
    // Span of a cell (row index into rows, column index).
    [[nodiscard]] SourceSpan span(std::size_t row, std::size_t column) const;
    [[nodiscard]] SourceSpan row_span(std::size_t row) const;
};

[[nodiscard]] Result<CsvTable> read_csv(std::string_view text, std::string file = "<csv>");
[[nodiscard]] Result<CsvTable> read_csv_file(const std::string& path);

// Writes header and rows with CRLF line ends (RFC 4180; or `line_end`, "\n"
// to keep a file's LF ends), quoting the fields that need it.
// read_csv(write_csv(t)) gives the same cells.
[[nodiscard]] std::string write_csv(const CsvTable& table, std::string_view line_end = "\r\n");

}  // namespace optio::usecase
