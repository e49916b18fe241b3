// Writing a compiled bundle to a folder (docs/compiler.md, "The bundle"):
//   domain.pddl, problem-<name>.pddl (one per problem),
//   high_to_low.rules, low_to_high.rules,
//   robot/robot.yaml and robot/*.csv (copies of the robot's files),
//   manifest.json (Optio version, SHA-256 of each source, origins of every PDDL element).
#pragma once

#include <string>

#include "compiler/compiler.h"
#include "core/result.h"

namespace optio::compiler {

// Creates `folder` if needed; returns the list of files written.
[[nodiscard]] Result<std::vector<std::string>> write_bundle(const Bundle& bundle, const std::string& folder);

// manifest.json text (stable key order, two-space indentation).
[[nodiscard]] std::string manifest_json(const Manifest& manifest);

// SHA-256 of a text (OpenSSL libcrypto), as "sha256:<64 lower-case hex digits>".
[[nodiscard]] std::string content_hash(std::string_view text);

// The manifest format written by manifest_json: 2 since source hashes are
// SHA-256 in a field named "sha256"; manifests without "manifest_version" are
// version 1, whose sources carry {"hash": "fnv1a64:<16 hex>"}.
inline constexpr int MANIFEST_VERSION = 2;

// The sources listed in a manifest.json text, hashes normalised to
// "<algorithm>:<hex>" ("sha256:..." or, from version-1 bundles, "fnv1a64:...").
// A malformed manifest, a newer manifest_version or an unknown hash is an
// error (compiler.bundle-manifest) naming the file and the source entry.
[[nodiscard]] Result<std::vector<SourceFile>> read_manifest_sources(std::string_view manifest_text,
                                                                    const std::string& file);

}  // namespace optio::compiler
