// Writing a compiled bundle to a folder (docs/compiler.md, "The bundle"):
//   domain.pddl, problem-<name>.pddl (one per problem),
//   high_to_low.rules, low_to_high.rules,
//   robot/robot.yaml and robot/*.csv (copies of the robot's files),
//   manifest.json (Optio version, source hashes, origins of every PDDL element).
#pragma once

#include <string>

#include "compiler/compiler.h"
#include "core/result.h"

namespace optio::compiler {

// Creates `folder` if needed; returns the list of files written.
[[nodiscard]] Result<std::vector<std::string>> write_bundle(const Bundle& bundle, const std::string& folder);

// manifest.json text (stable key order, two-space indentation).
[[nodiscard]] std::string manifest_json(const Manifest& manifest);

// FNV-1a 64-bit hash of a text, as "fnv1a64:<16 hex digits>".
[[nodiscard]] std::string content_hash(std::string_view text);

}  // namespace optio::compiler
