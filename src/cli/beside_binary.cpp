#include "cli/beside_binary.h"

#include <vector>

namespace optio::cli {

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> search_roots() {
    std::vector<fs::path> roots;
    std::error_code error;
    roots.push_back(fs::current_path(error));
    fs::path exe = fs::read_symlink("/proc/self/exe", error);
    if (!error) {
        for (fs::path dir = exe.parent_path(); !dir.empty() && dir != dir.root_path();
             dir = dir.parent_path()) {
            roots.push_back(dir);
        }
    }
    return roots;
}

}  // namespace

fs::path find_beside(const fs::path& relative, const fs::path& marker) {
    std::error_code error;
    for (const auto& root : search_roots()) {
        if (fs::exists(root / relative / marker, error)) return root / relative;
    }
    return {};
}

}  // namespace optio::cli
