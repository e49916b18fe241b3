// The server_handler fuzz target's properties (fuzz/server_handler.cpp: status
// in range, JSON bodies parse, errors carry {code, message}, no 5xx, no header
// injection, nothing served from outside the project) on its seed corpus (real
// requests) and on every saved crash input, in CTest and without clang.
#include <string>
#include <string_view>

#include <gtest/gtest.h>

#include "fuzz_inputs.h"

namespace optio::server::fuzzing {
std::string check_request(std::string_view input);  // defined in fuzz/server_handler.cpp
}

namespace {

using optio::testing::FUZZ_DIR;
using optio::testing::fuzz_input_bytes;
using optio::testing::fuzz_inputs;

TEST(FuzzServerHandler, SeedRequestsKeepEveryProperty) {
    const auto seeds = fuzz_inputs(FUZZ_DIR / "corpus" / "server_handler");
    ASSERT_GE(seeds.size(), 20u);
    for (const auto& seed : seeds) {
        EXPECT_EQ(optio::server::fuzzing::check_request(fuzz_input_bytes(seed)), "") << seed.filename();
    }
}

TEST(FuzzServerHandler, SavedCrashInputsNoLongerBreakAnything) {
    for (const auto& input : fuzz_inputs(FUZZ_DIR / "regressions" / "server_handler")) {
        EXPECT_EQ(optio::server::fuzzing::check_request(fuzz_input_bytes(input)), "") << input.filename();
    }
}

TEST(FuzzServerHandler, TraversalAndTruncatedBodiesAreAnsweredCleanly) {
    // The canary beside the project must stay unreachable; a cut-off body gets a 4xx with {code, message}.
    EXPECT_EQ(optio::server::fuzzing::check_request("GET /assets/../../secret.txt\nhost: localhost\n\n"), "");
    EXPECT_EQ(optio::server::fuzzing::check_request("POST /api/check\n\n{\"model\": "), "");
}

}  // namespace
