// A robot's CSV catalogues as the studio edits them (docs/api.md#catalogues):
// a catalogue travels as a table (columns and rows of cells), is written as
// CSV by the usecase library's writer, and is checked by reading the whole
// robot profile with the new text in place of the stored one, so a save is
// judged by the same reader as `optio check` and a run. Each diagnostic about
// the catalogue also names the table cell it is about (row, cell), found from
// the file:line:col the reader gives.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/diagnostic.h"
#include "server/project.h"

namespace optio::server {

// One catalogue of a robot profile (docs/robot-profile.md#csv-catalogues).
struct CatalogueKind {
    std::string name;  // "Speech": the route's {catalogue} segment
    std::string file;  // "Speech.csv"
    std::vector<std::string> required;
    std::vector<std::string> optional;
};

[[nodiscard]] const std::vector<CatalogueKind>& catalogue_kinds();
// nullptr for a name that is not a catalogue.
[[nodiscard]] const CatalogueKind* find_catalogue(const std::string& name);
// The catalogue a profile file name is, if any ("Speech.csv" -> Speech).
[[nodiscard]] const CatalogueKind* catalogue_of_file(const std::string& file);

// Bounds on what one save may hold, checked where the body enters.
inline constexpr std::size_t MAX_CATALOGUE_COLUMNS = 32;
inline constexpr std::size_t MAX_CATALOGUE_ROWS = 10'000;
inline constexpr std::size_t MAX_CATALOGUE_CELL = 16 * 1024;

struct CatalogueTable {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
};

// {"columns": [...], "rows": [[...], ...]} of a request body; throws ApiError
// (studio.bad-field with the field, studio.too-large) on any other shape.
[[nodiscard]] CatalogueTable catalogue_table_from_json(const nlohmann::json& body);
// The CSV text of a table, with `line_end` after every row.
[[nodiscard]] std::string catalogue_text(const CatalogueTable& table, const std::string& line_end);
// The line end a stored catalogue uses ("\r\n" when it has one, else "\n").
[[nodiscard]] std::string line_end_of(const std::string& text);

// What the profile reader says when `kind` holds `text` (nullopt: the file is
// absent) and the other files are as stored. Files are named
// "robots/<robot>/<file>".
[[nodiscard]] DiagnosticList check_profile_with(const std::vector<StoredFile>& stored,
                                                const std::string& robot, const CatalogueKind& kind,
                                                const std::optional<std::string>& text);

// The errors that refuse a save: every error about the catalogue itself, and
// every error elsewhere in the profile that the stored files did not have
// (a timeout in robot.yaml for a command taken out of LowActions.csv).
[[nodiscard]] DiagnosticList refusing_errors(const DiagnosticList& before, const DiagnosticList& after,
                                             const std::string& catalogue_file);

// Diagnostics as JSON; those in `file` also carry "row" (index into the rows,
// -1 for the header) and "cell" (column index) when their position is a cell
// of `text`, or "row" alone for a whole row.
[[nodiscard]] nlohmann::json located_diagnostics_json(const DiagnosticList& diagnostics,
                                                      const std::string& file, const std::string& text);

// The stored text of a file of a profile, nullopt when it has none.
[[nodiscard]] std::optional<std::string> stored_text(const std::vector<StoredFile>& files,
                                                     const std::string& name);
// "robots/<robot>/<file>", as diagnostics and answers name a catalogue.
[[nodiscard]] std::string catalogue_path(const std::string& robot, const CatalogueKind& kind);

// A catalogue's new text, what the profile reader says of it and the errors that refuse it.
struct CheckedCatalogue {
    std::string text;
    DiagnosticList diagnostics;
    DiagnosticList refusing;
};
[[nodiscard]] CheckedCatalogue check_catalogue_text(const std::vector<StoredFile>& stored,
                                                    const std::string& robot, const CatalogueKind& kind,
                                                    std::string text);
// Throws ApiError 422 studio.bad-catalogue naming the first refusing error,
// with every one located in "diagnostics". `checked.refusing` must not be empty.
[[noreturn]] void refuse_catalogue(const CheckedCatalogue& checked, const std::string& file);
// The check of a catalogue written as a raw file (PUT .../files/{file});
// nothing for a file that is not a catalogue.
void check_catalogue_file(const Project& project, const std::string& robot, const std::string& file,
                          const std::string& text);

}  // namespace optio::server
