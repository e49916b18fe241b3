// Folders found beside the running binary: `optio studio` and `optio serve`
// look for the built web app (web/dist) and the examples there.
#pragma once

#include <filesystem>

namespace optio::cli {

// The first of the current folder and the folders above the binary
// (build/src/cli/optio -> the repository) holding `relative/marker`, as
// `root/relative`; empty when none does.
[[nodiscard]] std::filesystem::path find_beside(const std::filesystem::path& relative,
                                                const std::filesystem::path& marker);

}  // namespace optio::cli
