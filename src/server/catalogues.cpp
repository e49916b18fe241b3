#include "server/catalogues.h"

#include <algorithm>

#include "server/api_support.h"
#include "usecase/csv.h"
#include "usecase/robot_profile.h"

namespace optio::server {

using nlohmann::json;

namespace {

[[noreturn]] void bad_table(const std::string& field, const std::string& message) {
    throw ApiError{400, "studio.bad-field", "request body: " + message, {{"field", field}}};
}

std::vector<std::string> cells_of(const json& value, const std::string& field, std::size_t max) {
    if (!value.is_array()) bad_table(field, "field '" + field + "' must be an array of strings");
    if (value.size() > max) {
        throw ApiError{413,
                       "studio.too-large",
                       "request body: '" + field + "' has " + std::to_string(value.size()) +
                           " entries, at most " + std::to_string(max) + " are accepted",
                       {{"field", field}}};
    }
    std::vector<std::string> cells;
    cells.reserve(value.size());
    for (std::size_t i = 0; i < value.size(); ++i) {
        const std::string at = field + "[" + std::to_string(i) + "]";
        if (!value[i].is_string()) bad_table(at, "'" + at + "' must be a string, got " + type_name(value[i]));
        const auto& text = value[i].get_ref<const std::string&>();
        if (text.size() > MAX_CATALOGUE_CELL) {
            throw ApiError{413,
                           "studio.too-large",
                           "request body: '" + at + "' is longer than " +
                               std::to_string(MAX_CATALOGUE_CELL / 1024) + " KiB",
                           {{"field", at}}};
        }
        if (text.find('\0') != std::string::npos) bad_table(at, "'" + at + "' holds a NUL character");
        cells.push_back(text);
    }
    return cells;
}

std::optional<std::string> find_text(const std::vector<StoredFile>& files, const std::string& name) {
    for (const auto& file : files)
        if (file.name == name) return file.content;
    return std::nullopt;
}

bool same_error(const Diagnostic& a, const Diagnostic& b) {
    return a.code == b.code && a.span.file == b.span.file && a.message == b.message;
}

}  // namespace

const std::vector<CatalogueKind>& catalogue_kinds() {
    static const std::vector<CatalogueKind> kinds = {
        {"LowActions", "LowActions.csv", {"name", "parameters"}, {"description"}},
        {"Variables", "Variables.csv", {"name", "type"}, {"description", "report"}},
        {"Speech", "Speech.csv", {"id", "type", "text"}, {}},
        {"Animations", "Animations.csv", {"name"}, {"description"}},
    };
    return kinds;
}

const CatalogueKind* find_catalogue(const std::string& name) {
    for (const auto& kind : catalogue_kinds())
        if (kind.name == name) return &kind;
    return nullptr;
}

const CatalogueKind* catalogue_of_file(const std::string& file) {
    for (const auto& kind : catalogue_kinds())
        if (kind.file == file) return &kind;
    return nullptr;
}

CatalogueTable catalogue_table_from_json(const json& body) {
    if (!body.contains("columns")) bad_table("columns", "field 'columns' is required");
    if (!body.contains("rows")) bad_table("rows", "field 'rows' is required");
    CatalogueTable table;
    table.columns = cells_of(body["columns"], "columns", MAX_CATALOGUE_COLUMNS);
    if (table.columns.empty()) bad_table("columns", "field 'columns' must name at least one column");
    const json& rows = body["rows"];
    if (!rows.is_array()) bad_table("rows", "field 'rows' must be an array of rows");
    if (rows.size() > MAX_CATALOGUE_ROWS) {
        throw ApiError{413,
                       "studio.too-large",
                       "request body: " + std::to_string(rows.size()) + " rows, at most " +
                           std::to_string(MAX_CATALOGUE_ROWS) + " are accepted",
                       {{"field", "rows"}}};
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string field = "rows[" + std::to_string(r) + "]";
        auto cells = cells_of(rows[r], field, MAX_CATALOGUE_COLUMNS);
        if (cells.size() != table.columns.size()) {
            bad_table(field, "'" + field + "' has " + std::to_string(cells.size()) + " cells, expected " +
                                 std::to_string(table.columns.size()) + " (one per column)");
        }
        table.rows.push_back(std::move(cells));
    }
    return table;
}

std::string catalogue_text(const CatalogueTable& table, const std::string& line_end) {
    usecase::CsvTable csv;
    csv.header.cells = table.columns;
    for (const auto& row : table.rows) csv.rows.push_back({row, {}, {}});
    return usecase::write_csv(csv, line_end);
}

std::string line_end_of(const std::string& text) {
    return text.find("\r\n") == std::string::npos ? "\n" : "\r\n";
}

DiagnosticList check_profile_with(const std::vector<StoredFile>& stored, const std::string& robot,
                                  const CatalogueKind& kind, const std::optional<std::string>& text) {
    usecase::ProfileTexts texts;
    texts.folder = "robots/" + robot;
    auto text_of = [&](const std::string& file) {
        return file == kind.file ? text : find_text(stored, file);
    };
    DiagnosticList missing;
    auto required = [&](const std::string& file, std::string& into) {
        if (auto t = text_of(file)) {
            into = *t;
        } else {
            missing.error("profile.missing-file", {texts.folder + "/" + file, 0, 0, 0, 0},
                          "robot profile '" + robot + "' has no " + file);
        }
    };
    required("robot.yaml", texts.robot_yaml);
    required("LowActions.csv", texts.low_actions);
    required("Variables.csv", texts.variables);
    texts.speech = text_of("Speech.csv");
    texts.animations = text_of("Animations.csv");
    auto read = usecase::read_robot_profile(texts);
    DiagnosticList out = std::move(missing);
    // A missing required file reads as empty text: its csv.empty says it twice.
    for (const auto& d : read.diagnostics()) {
        const bool repeated = std::any_of(out.begin(), out.end(), [&](const Diagnostic& m) {
            return m.code == "profile.missing-file" && m.span.file == d.span.file;
        });
        if (!repeated) out.add(d);
    }
    return out;
}

DiagnosticList refusing_errors(const DiagnosticList& before, const DiagnosticList& after,
                               const std::string& catalogue_file) {
    DiagnosticList refusing;
    for (const auto& d : after) {
        if (d.severity != Severity::error) continue;
        const bool was_there =
            std::any_of(before.begin(), before.end(), [&](const Diagnostic& b) { return same_error(b, d); });
        if (d.span.file == catalogue_file || !was_there) refusing.add(d);
    }
    return refusing;
}

json located_diagnostics_json(const DiagnosticList& diagnostics, const std::string& file,
                              const std::string& text) {
    const auto table = usecase::read_csv(text, file);
    json list = json::array();
    for (const auto& d : diagnostics) {
        json entry = diagnostic_json(d);
        if (d.span.file == file && table.ok() && d.span.line != 0) {
            const auto& t = table.value();
            auto locate = [&](const usecase::CsvRow& row, int index) {
                for (std::size_t c = 0; c < row.cells.size(); ++c) {
                    if (row.lines[c] == d.span.line && row.columns[c] == d.span.column) {
                        entry["row"] = index;
                        entry["cell"] = c;
                        return true;
                    }
                }
                if (row.line() == d.span.line) {
                    entry["row"] = index;
                    return true;
                }
                return false;
            };
            if (!locate(t.header, -1)) {
                for (std::size_t r = 0; r < t.rows.size(); ++r)
                    if (locate(t.rows[r], static_cast<int>(r))) break;
            }
        }
        list.push_back(std::move(entry));
    }
    return list;
}

std::optional<std::string> stored_text(const std::vector<StoredFile>& files, const std::string& name) {
    return find_text(files, name);
}

std::string catalogue_path(const std::string& robot, const CatalogueKind& kind) {
    return "robots/" + robot + "/" + kind.file;
}

CheckedCatalogue check_catalogue_text(const std::vector<StoredFile>& stored, const std::string& robot,
                                      const CatalogueKind& kind, std::string text) {
    CheckedCatalogue out;
    const auto before = check_profile_with(stored, robot, kind, find_text(stored, kind.file));
    out.diagnostics = check_profile_with(stored, robot, kind, text);
    out.refusing = refusing_errors(before, out.diagnostics, catalogue_path(robot, kind));
    out.text = std::move(text);
    return out;
}

void refuse_catalogue(const CheckedCatalogue& checked, const std::string& file) {
    const Diagnostic& first = checked.refusing.items().front();
    std::string message = first.span.to_string() + ": " + first.message;
    if (checked.refusing.size() > 1)
        message += " (and " + std::to_string(checked.refusing.size() - 1) + " more)";
    throw ApiError{
        422,
        "studio.bad-catalogue",
        "not saved, " + file + " would not read: " + message,
        {{"file", file}, {"diagnostics", located_diagnostics_json(checked.refusing, file, checked.text)}}};
}

void check_catalogue_file(const Project& project, const std::string& robot, const std::string& file,
                          const std::string& text) {
    const CatalogueKind* kind = catalogue_of_file(file);
    if (kind == nullptr) return;
    const auto checked = check_catalogue_text(project.read_robot(robot), robot, *kind, text);
    if (!checked.refusing.empty()) refuse_catalogue(checked, catalogue_path(robot, *kind));
}

}  // namespace optio::server
