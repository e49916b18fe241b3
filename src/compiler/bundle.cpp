#include "compiler/bundle.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "pddl/writer.h"
#include "rules/writer.h"

namespace optio::compiler {

namespace {

// nlohmann's ordered_json keeps insertion order, so the file diffs well.
using Json = nlohmann::ordered_json;

Json origins(const std::vector<ElementOrigin>& list) {
    Json out = Json::array();
    for (const auto& o : list) out.push_back(Json{{"pddl", o.pddl}, {"from", o.origin}});
    return out;
}

bool write_file(const std::filesystem::path& path, const std::string& text, DiagnosticList& diagnostics) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (!out) {
        Diagnostic& d = diagnostics.error("compiler.write-failed", {}, "cannot write " + path.string());
        d.span.file = path.string();
        return false;
    }
    return true;
}

}  // namespace

std::string content_hash(std::string_view text) {
    std::uint64_t hash = 1469598103934665603ull;
    for (unsigned char c : text) {
        hash ^= c;
        hash *= 1099511628211ull;
    }
    char buffer[17];
    std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
    return std::string("fnv1a64:") + buffer;
}

std::string manifest_json(const Manifest& m) {
    Json root;
    root["optio_version"] = m.optio_version;
    root["use_case"] = m.use_case;
    root["robot"] = m.robot;
    Json sources = Json::array();
    for (const auto& s : m.sources)
        sources.push_back(Json{{"role", s.role}, {"path", s.path}, {"hash", s.hash}});
    root["sources"] = sources;
    Json problems = Json::array();
    for (const auto& [name, file] : m.problems) problems.push_back(Json{{"name", name}, {"file", file}});
    root["problems"] = problems;
    Json actions = Json::array();
    for (const auto& a : m.actions) {
        Json action;
        action["action"] = a.action;
        action["kind"] = to_string(a.kind);
        Json params = Json::array();
        for (const auto& [name, type] : a.parameters) params.push_back(Json{{"name", name}, {"type", type}});
        action["parameters"] = params;
        Json edges = Json::array();
        for (const auto& e : a.edges) {
            edges.push_back(Json{{"edge", e.edge.str()},
                                 {"source", e.source.str()},
                                 {"target", e.target.str()},
                                 {"arguments", e.arguments}});
        }
        action["edges"] = edges;
        if (a.kind == ActionKind::recovery) {
            action["checkpoint"] = a.checkpoint.str();
            action["event"] = a.event;
        }
        action["preconditions"] = origins(a.preconditions);
        action["effects"] = origins(a.effects);
        actions.push_back(action);
    }
    root["actions"] = actions;
    Json predicates = Json::array();
    for (const auto& p : m.predicates) {
        Json predicate{{"predicate", p.predicate}, {"generated", p.generated}};
        Json states = Json::array();
        for (const auto& s : p.states) states.push_back(s.str());
        Json edges = Json::array();
        for (const auto& e : p.edges) edges.push_back(e.str());
        predicate["states"] = states;
        predicate["edges"] = edges;
        if (!p.event.empty()) predicate["event"] = p.event;
        predicates.push_back(predicate);
    }
    root["predicates"] = predicates;
    root["fallback"] = m.fallback;
    return root.dump(2) + "\n";
}

Result<std::vector<std::string>> write_bundle(const Bundle& bundle, const std::string& folder) {
    namespace fs = std::filesystem;
    DiagnosticList diagnostics;
    std::error_code error;
    fs::create_directories(fs::path(folder) / "robot", error);
    if (error) {
        Diagnostic& d = diagnostics.error("compiler.write-failed", {},
                                          "cannot create " + folder + ": " + error.message());
        d.span.file = folder;
        return Result<std::vector<std::string>>(std::move(diagnostics));
    }
    std::vector<std::string> written;
    auto put = [&](const std::string& name, const std::string& text) {
        const fs::path path = fs::path(folder) / name;
        if (write_file(path, text, diagnostics)) written.push_back(path.string());
    };
    put("domain.pddl", pddl::write_domain(bundle.domain));
    for (const auto& p : bundle.problems) put(p.file, pddl::write_problem(p.problem, bundle.domain));
    put("high_to_low.rules", rules::write_rules(bundle.high_to_low));
    put("low_to_high.rules", rules::write_rules(bundle.low_to_high));
    for (const auto& source : bundle.manifest.sources) {
        if (source.role == "use case" || source.path.empty()) continue;
        const fs::path target = fs::path(folder) / "robot" / fs::path(source.path).filename();
        fs::copy_file(source.path, target, fs::copy_options::overwrite_existing, error);
        if (error) {
            Diagnostic& d = diagnostics.error("compiler.write-failed", {},
                                              "cannot copy " + source.path + ": " + error.message());
            d.span.file = source.path;
            continue;
        }
        written.push_back(target.string());
    }
    put("manifest.json", manifest_json(bundle.manifest));
    if (diagnostics.has_errors()) return Result<std::vector<std::string>>(std::move(diagnostics));
    return Result<std::vector<std::string>>(std::move(written), std::move(diagnostics));
}

}  // namespace optio::compiler
