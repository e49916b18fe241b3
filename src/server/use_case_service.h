// Bridges the studio to the libraries the CLI uses: the use case reader, the
// compiler (diagnostics with element ids, the bundle's files and manifest)
// and the planner (the plan, each step mapped to the edge it came from).
// Input and output are JSON because this is the HTTP edge.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/project.h"
#include "server/zip.h"

namespace optio::server {

class UseCaseService {
public:
    explicit UseCaseService(const Project& project) : project_(project) {}

    // {"ok": bool, "diagnostics": [...], "edges": [...]}: `edges` is what each arrow
    // compiles to (changes, parameters with their objects, rules), docs/api.md.
    [[nodiscard]] nlohmann::json check(const std::string& yaml_text, const std::string& file_name) const;
    // {"ok", "diagnostics", "edges", "files": [{"name","kind","text"}], "manifest": {...}}
    [[nodiscard]] nlohmann::json compile(const std::string& yaml_text, const std::string& file_name) const;
    // {"ok", "diagnostics", "problem", "status", "steps": [{"index","text","action","args","edge"}],
    //  "numbered", "time_ms"}
    [[nodiscard]] nlohmann::json plan(const std::string& yaml_text, const std::string& file_name,
                                      const std::string& problem) const;
    // {"ok", "diagnostics", "edges", "files", "plan": {...}}: everything the editor refreshes after an edit.
    [[nodiscard]] nlohmann::json refresh(const std::string& yaml_text, const std::string& file_name,
                                         const std::string& problem) const;
    // The canonical YAML layout of the use case writer when the text reads
    // without errors, else the text unchanged (so a half-finished drawing still saves).
    [[nodiscard]] std::string canonical_text(const std::string& yaml_text) const;
    // Translation rules for the studio's rule editors, read and written by the
    // rules library (docs/api.md#translation-rules): `text` -> {"ok", "rules":
    // {"high_to_low": [...], "low_to_high": [...]}, "diagnostics"}, each rule with
    // the byte range [start, end) of the text it was read from.
    [[nodiscard]] nlohmann::json read_rules(const std::string& text) const;
    // {"high_to_low": [...], "low_to_high": [...]} -> {"text", "high_to_low": [rule text...],
    // "low_to_high": [...]}: the canonical text of the whole set and of each rule.
    [[nodiscard]] nlohmann::json write_rules(const nlohmann::json& rules) const;
    // The bundle's files; empty with diagnostics filled when it does not compile.
    [[nodiscard]] std::vector<ZipEntry> bundle(const std::string& yaml_text, const std::string& file_name,
                                               nlohmann::json& diagnostics) const;

private:
    const Project& project_;
};

}  // namespace optio::server
