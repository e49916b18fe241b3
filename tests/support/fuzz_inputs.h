// The committed inputs of a fuzz target, for the tests that check its
// properties in CTest: fuzz/corpus/<name>/ (seeds) and fuzz/regressions/<name>/
// (saved crash inputs), each file's bytes.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace optio::testing {

inline const std::filesystem::path FUZZ_DIR = std::filesystem::path(OPTIO_SOURCE_DIR) / "fuzz";

// The files of `folder` by name; none when it does not exist.
inline std::vector<std::filesystem::path> fuzz_inputs(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> out;
    if (std::filesystem::is_directory(folder)) {
        for (const auto& entry : std::filesystem::directory_iterator(folder)) out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

inline std::string fuzz_input_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace optio::testing
