// The catalogue routes of the studio API: a robot's CSV catalogues read and
// saved as tables, each save checked by the profile reader before it is
// written (catalogues.h) and against the revision it was based on
// (Project::replace_robot_file), docs/api.md#catalogues.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/api_support.h"
#include "server/catalogues.h"
#include "server/studio_api.h"
#include "server/studio_api_route.h"
#include "usecase/csv.h"

namespace optio::server {

using nlohmann::json;

namespace {

const CatalogueKind& catalogue_named(const std::string& name) {
    if (const auto* kind = find_catalogue(name)) return *kind;
    std::string names;
    for (const auto& kind : catalogue_kinds()) names += (names.empty() ? "" : ", ") + kind.name;
    throw ApiError{404,
                   "studio.no-catalogue",
                   "'" + name.substr(0, 64) + "' is not a catalogue of a robot profile: use " + names,
                   {{"catalogue", name.substr(0, 64)}}};
}

CheckedCatalogue check_table(const std::vector<StoredFile>& stored, const std::string& robot,
                             const CatalogueKind& kind, const json& body) {
    const auto table = catalogue_table_from_json(body);
    const auto current = stored_text(stored, kind.file);
    return check_catalogue_text(stored, robot, kind,
                                catalogue_text(table, line_end_of(current.value_or(""))));
}

json catalogue_json(const std::vector<StoredFile>& stored, const std::string& robot,
                    const CatalogueKind& kind) {
    const std::string file = catalogue_path(robot, kind);
    const auto text = stored_text(stored, kind.file);
    json out = {{"robot", robot},
                {"catalogue", kind.name},
                {"file", file},
                {"exists", text.has_value()},
                {"revision", text ? revision_of(*text) : ""},
                {"required", kind.required},
                {"optional", kind.optional},
                {"text", text.value_or("")}};
    json columns = json::array();
    json rows = json::array();
    bool readable = true;
    if (text) {
        auto table = usecase::read_csv(*text, file);
        readable = table.ok();
        if (readable) {
            columns = table->header.cells;
            for (const auto& row : table->rows) rows.push_back(row.cells);
        }
    }
    if (!text || !readable) {
        for (const auto& c : kind.required) columns.push_back(c);
        for (const auto& c : kind.optional) columns.push_back(c);
    }
    out["columns"] = columns;
    out["rows"] = rows;
    out["readable"] = readable;
    out["diagnostics"] =
        located_diagnostics_json(check_profile_with(stored, robot, kind, text), file, text.value_or(""));
    return out;
}

}  // namespace

HttpResponse StudioApi::read_catalogue(const Call& call) {
    const std::string& robot = call.params[0];
    const auto& kind = catalogue_named(call.params[1]);
    return json_response(200, catalogue_json(project_.read_robot(robot), robot, kind));
}

HttpResponse StudioApi::check_catalogue(const Call& call) {
    const std::string& robot = call.params[0];
    const auto& kind = catalogue_named(call.params[1]);
    const json body = parse_body(call.request);
    const auto checked = check_table(project_.read_robot(robot), robot, kind, body);
    const std::string file = catalogue_path(robot, kind);
    return json_response(
        200, {{"ok", checked.refusing.empty()},
              {"file", file},
              {"diagnostics", located_diagnostics_json(checked.diagnostics, file, checked.text)}});
}

HttpResponse StudioApi::save_catalogue(const Call& call) {
    const std::string& robot = call.params[0];
    const auto& kind = catalogue_named(call.params[1]);
    const json body = parse_body(call.request);
    // Required, "" for a catalogue not written yet: a save never overwrites blindly.
    if (!body.contains("revision")) {
        throw ApiError{
            400,
            "studio.missing-field",
            "request body: field 'revision' is required (\"\" for a catalogue the robot has not got yet)",
            {{"field", "revision"}}};
    }
    const std::string revision = string_field(body, "revision", true);
    const auto stored = project_.read_robot(robot);
    const auto checked = check_table(stored, robot, kind, body);
    const std::string file = catalogue_path(robot, kind);
    if (!checked.refusing.empty()) refuse_catalogue(checked, file);
    try {
        const auto saved = project_.replace_robot_file(robot, kind.file, checked.text, revision);
        call.publish(events_, "saved",
                     {{"kind", "robot"}, {"id", robot}, {"file", kind.file}, {"revision", saved.revision}});
    } catch (const ProjectError& error) {
        if (error.status() != 409) throw;
        return error_response(
            409, error.code(), error.what(),
            {{"your_revision", revision}, {"current_revision", error.current_revision()}, {"file", file}});
    }
    return json_response(200, catalogue_json(project_.read_robot(robot), robot, kind));
}

}  // namespace optio::server
