// Where the tests find benchmark PDDL. Two collections with one layout
// (<domain>/domain.pddl, <domain>/instance-N.pddl, <domain>/plans/instance-N.plan):
//   - the corpus, tests/corpus: the few IPC files the tests use, copied verbatim
//     into the repository (tests/corpus/README.md), so a fresh clone is complete;
//   - the full set (optional): every benchmark problem bench/ runs, outside the
//     repository, named by OPTIO_BENCHMARKS_DIR (docs/benchmarks.md).
// Tests that need the full set skip, saying what to set, when it is absent.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <gtest/gtest.h>

namespace optio::test_corpus {

inline std::filesystem::path corpus_dir() {
    return std::filesystem::path(OPTIO_SOURCE_DIR) / "tests" / "corpus";
}

// A file of the corpus, by its path inside it: corpus_file("blocksworld/instance-1.pddl").
inline std::string corpus_file(const std::string& relative) {
    return (corpus_dir() / relative).string();
}

// The full set's folder: the environment variable OPTIO_BENCHMARKS_DIR, else
// the CMake cache variable of the same name (by default ../shared/benchmarks
// beside the source tree when that folder exists at configure time); nullopt
// when neither names one. A test skips on nullopt (full_set_missing()) and
// fails when the named path is no folder (is_full_set): a misspelt setting
// must not pass as an absent one.
inline std::optional<std::filesystem::path> full_set_dir() {
    const char* from_environment = std::getenv("OPTIO_BENCHMARKS_DIR");
    const std::string dir =
        from_environment != nullptr && *from_environment != '\0' ? from_environment : OPTIO_BENCHMARKS_DIR;
    if (dir.empty()) return std::nullopt;
    return std::filesystem::path(dir);
}

inline ::testing::AssertionResult is_full_set(const std::filesystem::path& dir) {
    std::error_code error;
    if (std::filesystem::is_directory(dir, error)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "OPTIO_BENCHMARKS_DIR names " << dir << ", which is not a folder";
}

// What a test that needs the full set prints when it skips.
inline std::string full_set_missing() {
    return "the full benchmark set is not configured: set OPTIO_BENCHMARKS_DIR (environment, or "
           "cmake -DOPTIO_BENCHMARKS_DIR=...) to its folder to run this test (docs/benchmarks.md)";
}

}  // namespace optio::test_corpus
