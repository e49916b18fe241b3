#include "usecase/csv.h"

#include <algorithm>

#include "core/file.h"

namespace optio::usecase {

namespace {

std::string trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    return std::string(text);
}

class CsvParser {
public:
    CsvParser(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {
        if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
    }

    CsvTable run() {
        CsvTable table;
        table.file = file_;
        bool have_header = false;
        while (pos_ < text_.size()) {
            if (at_line_end()) {  // a completely empty line
                skip_line_end();
                continue;
            }
            CsvRow row = record();
            if (!have_header) {
                check_header(row);
                table.header = std::move(row);
                have_header = true;
                continue;
            }
            if (row.cells.size() != table.header.cells.size()) {
                std::uint32_t line = row.line();
                std::uint32_t col = 1;
                if (row.cells.size() > table.header.cells.size()) {
                    line = row.lines[table.header.cells.size()];
                    col = row.columns[table.header.cells.size()];
                }
                fail("csv.column-count", line, col,
                     "row has " + std::to_string(row.cells.size()) + " field(s), the header has " +
                         std::to_string(table.header.cells.size()),
                     {"quote a field that contains a comma: \"a, b\""});
            }
            table.rows.push_back(std::move(row));
        }
        if (!have_header) fail("csv.empty", 1, 1, "empty CSV file: a header row is required");
        return table;
    }

private:
    [[noreturn]] void fail(std::string code, std::uint32_t line, std::uint32_t col, std::string message,
                           std::vector<std::string> notes = {}) const {
        Diagnostic d;
        d.code = std::move(code);
        d.span = {file_, line, col, 0, 0};
        d.message = std::move(message);
        d.notes = std::move(notes);
        d.source_line = line_of(text_, line);
        throw DiagnosticError(std::move(d));
    }

    [[nodiscard]] bool at_line_end() const {
        return pos_ >= text_.size() || text_[pos_] == '\n' ||
               (text_[pos_] == '\r' && (pos_ + 1 >= text_.size() || text_[pos_ + 1] == '\n'));
    }
    void skip_line_end() {
        if (pos_ < text_.size() && text_[pos_] == '\r') ++pos_;
        if (pos_ < text_.size() && text_[pos_] == '\n') ++pos_;
        ++line_;
        line_start_ = pos_;
    }
    [[nodiscard]] std::uint32_t col() const { return static_cast<std::uint32_t>(pos_ - line_start_ + 1); }

    CsvRow record() {
        CsvRow row;
        for (;;) {
            row.lines.push_back(line_);
            row.columns.push_back(col());
            row.cells.push_back(field());
            if (pos_ < text_.size() && text_[pos_] == ',') {
                ++pos_;
                continue;
            }
            skip_line_end();
            return row;
        }
    }

    std::string field() {
        std::string value;
        if (pos_ < text_.size() && text_[pos_] == '"') {
            std::uint32_t open_line = line_, open_col = col();
            ++pos_;
            for (;;) {
                if (pos_ >= text_.size())
                    fail("csv.unterminated-quote", open_line, open_col,
                         "unterminated quoted field: missing closing '\"'");
                char c = text_[pos_];
                if (c == '"') {
                    if (pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
                        value += '"';
                        pos_ += 2;
                        continue;
                    }
                    ++pos_;
                    break;
                }
                if (c == '\n') {
                    value += c;
                    ++pos_;
                    ++line_;
                    line_start_ = pos_;
                    continue;
                }
                value += c;
                ++pos_;
            }
            if (!(pos_ >= text_.size() || text_[pos_] == ',' || at_line_end()))
                fail("csv.text-after-quote", line_, col(),
                     "unexpected text after a closing quote; expected ',' or the end of the line",
                     {"a quote inside a quoted field is written twice: \"say \"\"hello\"\"\""});
            return value;
        }
        while (pos_ < text_.size() && text_[pos_] != ',' && !at_line_end()) {
            if (text_[pos_] == '"')
                fail("csv.quote-in-field", line_, col(), "quote inside an unquoted field",
                     {"quote the whole field and double the inner quote: \"say \"\"hello\"\"\""});
            value += text_[pos_++];
        }
        // A lone CR not followed by LF stays inside the field (at_line_end handled CRLF).
        return value;
    }

    void check_header(const CsvRow& header) const {
        for (std::size_t i = 0; i < header.cells.size(); ++i) {
            std::string name = trimmed(header.cells[i]);
            if (name.empty())
                fail("csv.empty-column-name", header.lines[i], header.columns[i],
                     "empty column name in the header");
            for (std::size_t j = 0; j < i; ++j)
                if (trimmed(header.cells[j]) == name)
                    fail("csv.duplicate-column", header.lines[i], header.columns[i],
                         "duplicate column '" + name + "' in the header");
        }
    }

    std::string_view text_;
    std::string file_;
    std::size_t pos_ = 0;
    std::size_t line_start_ = 0;
    std::uint32_t line_ = 1;
};

bool needs_quotes(const std::string& cell, bool only_cell) {
    if (cell.find_first_of(",\"\r\n") != std::string::npos) return true;
    if (cell.rfind("\xEF\xBB\xBF", 0) == 0) return true;  // would read back as a byte order mark
    return only_cell && cell.empty();                     // an empty line is skipped on reading
}

std::string quote(const std::string& cell, bool only_cell) {
    if (!needs_quotes(cell, only_cell)) return cell;
    std::string out = "\"";
    for (char c : cell) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

void write_row(std::string& out, const std::vector<std::string>& cells, std::string_view line_end) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
        if (i) out += ',';
        out += quote(cells[i], cells.size() == 1);
    }
    out += line_end;
}

}  // namespace

std::optional<std::size_t> CsvTable::column(std::string_view name) const {
    for (std::size_t i = 0; i < header.cells.size(); ++i)
        if (trimmed(header.cells[i]) == name) return i;
    return std::nullopt;
}

SourceSpan CsvTable::span(std::size_t row, std::size_t column) const {
    const CsvRow& r = rows.at(row);
    if (column >= r.cells.size()) return row_span(row);
    return {file, r.lines[column], r.columns[column], 0, 0};
}

SourceSpan CsvTable::row_span(std::size_t row) const {
    return {file, rows.at(row).line(), 1, 0, 0};
}

Result<CsvTable> read_csv(std::string_view text, std::string file) {
    try {
        return CsvParser(text, std::move(file)).run();
    } catch (const DiagnosticError& error) {
        return Result<CsvTable>(error.diagnostic());
    }
}

Result<CsvTable> read_csv_file(const std::string& path) {
    auto text = read_text_file(path, "csv.missing-file", "CSV file");  // refuses directories too
    if (!text) return Result<CsvTable>(std::move(text.diagnostics()));
    return read_csv(*text, path);
}

std::string write_csv(const CsvTable& table, std::string_view line_end) {
    std::string out;
    write_row(out, table.header.cells, line_end);
    for (const auto& row : table.rows) write_row(out, row.cells, line_end);
    return out;
}

}  // namespace optio::usecase
