// The server_handler fuzz target's properties (fuzz/server_handler.cpp: status
// in range, JSON bodies parse, errors carry {code, message}, no 5xx, no header
// injection, nothing served from outside the project) on its seed corpus (real
// requests) and on every saved crash input, in CTest and without clang.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace optio::server::fuzzing {
std::string check_request(std::string_view input);  // defined in fuzz/server_handler.cpp
}

namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const fs::path& folder) {
    std::vector<fs::path> out;
    if (fs::is_directory(folder)) {
        for (const auto& entry : fs::directory_iterator(folder)) out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string slurp(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path FUZZ = fs::path(OPTIO_SOURCE_DIR) / "fuzz";

TEST(FuzzServerHandler, SeedRequestsKeepEveryProperty) {
    const auto seeds = inputs(FUZZ / "corpus" / "server_handler");
    ASSERT_GE(seeds.size(), 20u);
    for (const auto& seed : seeds) {
        EXPECT_EQ(optio::server::fuzzing::check_request(slurp(seed)), "") << seed.filename();
    }
}

TEST(FuzzServerHandler, SavedCrashInputsNoLongerBreakAnything) {
    for (const auto& input : inputs(FUZZ / "regressions" / "server_handler")) {
        EXPECT_EQ(optio::server::fuzzing::check_request(slurp(input)), "") << input.filename();
    }
}

TEST(FuzzServerHandler, TraversalAndTruncatedBodiesAreAnsweredCleanly) {
    // The canary beside the project must stay unreachable; a cut-off body gets a 4xx with {code, message}.
    EXPECT_EQ(optio::server::fuzzing::check_request("GET /assets/../../secret.txt\nhost: localhost\n\n"), "");
    EXPECT_EQ(optio::server::fuzzing::check_request("POST /api/check\n\n{\"model\": "), "");
}

}  // namespace
