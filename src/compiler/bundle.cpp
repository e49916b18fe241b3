#include "compiler/bundle.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <openssl/evp.h>

#include "core/json_text.h"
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
    unsigned char digest[EVP_MAX_MD_SIZE];
    unsigned int length = 0;
    // EVP_Digest is the one-shot form; it only fails on allocation failure.
    if (EVP_Digest(text.data(), text.size(), digest, &length, EVP_sha256(), nullptr) != 1)
        throw std::runtime_error("SHA-256 failed (OpenSSL EVP_Digest)");
    static constexpr char HEX[] = "0123456789abcdef";
    std::string out = "sha256:";
    out.reserve(out.size() + 2 * length);
    for (unsigned int i = 0; i < length; ++i) {
        out.push_back(HEX[digest[i] >> 4]);
        out.push_back(HEX[digest[i] & 0x0f]);
    }
    return out;
}

namespace {

// "sha256:<hex>" -> {"sha256", "<hex>"}; the manifest names the field after the algorithm.
std::pair<std::string, std::string> split_hash(const std::string& hash) {
    const auto colon = hash.find(':');
    if (colon == std::string::npos) return {"sha256", hash};
    return {hash.substr(0, colon), hash.substr(colon + 1)};
}

bool is_hex(const std::string& text, std::size_t length) {
    return text.size() == length && std::all_of(text.begin(), text.end(), [](char c) {
               return std::isxdigit(static_cast<unsigned char>(c));
           });
}

}  // namespace

Result<std::vector<SourceFile>> read_manifest_sources(std::string_view manifest_text,
                                                      const std::string& file) {
    DiagnosticList diagnostics;
    auto fail = [&](const std::string& message, const std::string& element) {
        Diagnostic& d = diagnostics.error("compiler.bundle-manifest", {}, message);
        d.span.file = file;
        d.element = element;
        return Result<std::vector<SourceFile>>(std::move(diagnostics));
    };
    auto parsed = parse_json_text(manifest_text, file, "compiler.bundle-manifest");
    if (!parsed.ok()) {
        // Located where reading stopped (line, column), out-of-range numbers included.
        Diagnostic located = parsed.diagnostics().items().front();
        located.message = "manifest.json is not a JSON object (" + located.message + ")";
        return Result<std::vector<SourceFile>>(std::move(located));
    }
    const nlohmann::json& root = parsed.value();
    if (!root.is_object()) return fail("manifest.json is not a JSON object", "");
    const auto version_field = root.find("manifest_version");
    std::int64_t version = 1;
    if (version_field != root.end()) {
        if (!version_field->is_number_integer())
            return fail("manifest_version must be an integer", "manifest_version");
        version = version_field->get<std::int64_t>();
    }
    if (version < 1 || version > MANIFEST_VERSION) {
        return fail("manifest_version " + std::to_string(version) +
                        " is not supported (this Optio reads 1 to " + std::to_string(MANIFEST_VERSION) +
                        "); recompile the use case with this version",
                    "manifest_version");
    }
    const auto sources = root.find("sources");
    if (sources == root.end() || !sources->is_array())
        return fail("manifest.json has no \"sources\" list", "sources");
    std::vector<SourceFile> out;
    for (std::size_t i = 0; i < sources->size(); ++i) {
        const auto& entry = (*sources)[i];
        const std::string element = "sources[" + std::to_string(i) + "]";
        if (!entry.is_object() || !entry.contains("role") || !entry["role"].is_string() ||
            !entry.contains("path") || !entry["path"].is_string())
            return fail("a source needs a \"role\" and a \"path\" (strings)", element);
        SourceFile source{entry["role"].get<std::string>(), entry["path"].get<std::string>(), ""};
        if (const auto sha = entry.find("sha256"); sha != entry.end() && sha->is_string()) {
            if (!is_hex(sha->get<std::string>(), 64))
                return fail("\"sha256\" must be 64 hex digits", element);
            source.hash = "sha256:" + sha->get<std::string>();
        } else if (const auto legacy = entry.find("hash");
                   version == 1 && legacy != entry.end() && legacy->is_string()) {
            const auto [algorithm, hex] = split_hash(legacy->get<std::string>());
            if (algorithm != "fnv1a64" || !is_hex(hex, 16))
                return fail("unknown source hash \"" + legacy->get<std::string>() +
                                "\" (expected fnv1a64:<16 hex digits> in a version-1 manifest)",
                            element);
            source.hash = legacy->get<std::string>();
        } else {
            return fail(version == 1 ? "a source needs \"sha256\" or a version-1 \"hash\""
                                     : "a source needs \"sha256\" (64 hex digits)",
                        element);
        }
        out.push_back(std::move(source));
    }
    return Result<std::vector<SourceFile>>(std::move(out), std::move(diagnostics));
}

std::string manifest_json(const Manifest& m) {
    Json root;
    root["manifest_version"] = MANIFEST_VERSION;
    root["optio_version"] = m.optio_version;
    root["use_case"] = m.use_case;
    root["robot"] = m.robot;
    Json sources = Json::array();
    for (const auto& s : m.sources) {
        const auto [algorithm, hex] = split_hash(s.hash);
        sources.push_back(Json{{"role", s.role}, {"path", s.path}, {algorithm, hex}});
    }
    root["sources"] = sources;
    Json problems = Json::array();
    for (const auto& [name, file] : m.problems) problems.push_back(Json{{"name", name}, {"file", file}});
    root["problems"] = problems;
    Json actions = Json::array();
    for (const auto& a : m.actions) {
        Json action;
        action["action"] = a.action;
        action["kind"] = to_string(a.kind);
        if (a.bookkeeping) action["bookkeeping"] = true;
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
    return dump_json_text(root, 2) + "\n";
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
