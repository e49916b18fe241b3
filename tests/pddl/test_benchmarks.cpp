// Every domain and problem of a benchmark collection reads and checks without
// errors, and the round trip read -> write -> read -> write holds. Always on
// the corpus in tests/corpus; also on the full set when OPTIO_BENCHMARKS_DIR
// names it (support/benchmark_sets.h), skipped with a message otherwise.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pddl/reader.h"
#include "pddl/writer.h"
#include "support.h"

namespace fs = std::filesystem;
using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

struct BenchmarkSet {
    fs::path domain;
    std::vector<fs::path> problems;
};

std::vector<BenchmarkSet> benchmark_sets(const fs::path& root) {
    std::vector<BenchmarkSet> sets;
    for (const auto& entry : fs::directory_iterator(root)) {
        if (!entry.is_directory() || !fs::exists(entry.path() / "domain.pddl")) continue;
        BenchmarkSet set{entry.path() / "domain.pddl", {}};
        for (const auto& file : fs::directory_iterator(entry.path()))
            if (file.path().extension() == ".pddl" && file.path().filename() != "domain.pddl")
                set.problems.push_back(file.path());
        std::sort(set.problems.begin(), set.problems.end());
        sets.push_back(std::move(set));
    }
    std::sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.domain < b.domain; });
    return sets;
}

// Only miconic declares :strips yet uses types; its warning is real and expected.
bool warning_expected(const fs::path& path) {
    return path.string().find("/miconic/") != std::string::npos;
}

void expect_clean(const DiagnosticList& diagnostics, const fs::path& path) {
    for (const auto& d : diagnostics) {
        EXPECT_TRUE(d.severity != Severity::warning || warning_expected(path)) << format_diagnostic(d);
        EXPECT_EQ(d.code, "pddl.requirement-not-declared") << format_diagnostic(d);
    }
}

// A collection and the least it must hold, so that a missing folder fails.
struct Collection {
    const char* name;
    std::size_t domains, problems;
};
// Test names and ctest's listing show the collection by its name.
void PrintTo(const Collection& collection, std::ostream* out) {
    *out << collection.name;
}

class Benchmarks : public ::testing::TestWithParam<Collection> {
protected:
    void SetUp() override {
        if (std::string(GetParam().name) == "corpus") {
            root_ = test_corpus::corpus_dir();
            return;
        }
        const auto dir = test_corpus::full_set_dir();
        if (!dir) GTEST_SKIP() << test_corpus::full_set_missing();
        ASSERT_TRUE(test_corpus::is_full_set(*dir));
        root_ = *dir;
    }
    fs::path root_;
};

}  // namespace

TEST_P(Benchmarks, EveryDomainAndProblemReadsAndChecksClean) {
    const auto sets = benchmark_sets(root_);
    ASSERT_GE(sets.size(), GetParam().domains);
    std::size_t problems = 0;
    for (const auto& set : sets) {
        auto domain = read_domain_file(set.domain.string());
        ASSERT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
        expect_clean(domain.diagnostics(), set.domain);
        for (const auto& path : set.problems) {
            auto problem = read_problem_file(path.string(), *domain);
            ASSERT_TRUE(problem.ok()) << format_diagnostics(problem.diagnostics());
            expect_clean(problem.diagnostics(), path);
            EXPECT_FALSE(problem->init.empty()) << path;
            ++problems;
        }
    }
    EXPECT_GE(problems, GetParam().problems);
}

TEST_P(Benchmarks, RoundTripGivesTheSameModelAndTheSameText) {
    for (const auto& set : benchmark_sets(root_)) {
        auto domain = read_domain_file(set.domain.string());
        ASSERT_TRUE(domain.ok());
        const std::string domain_text = write_domain(*domain);
        auto domain2 = read_domain(domain_text, "written");
        ASSERT_TRUE(domain2.ok()) << set.domain << "\n"
                                  << format_diagnostics(domain2.diagnostics()) << domain_text;
        EXPECT_TRUE(same(*domain, *domain2)) << set.domain << "\n" << domain_text;
        EXPECT_EQ(domain_text, write_domain(*domain2)) << set.domain;
        for (const auto& path : set.problems) {
            auto problem = read_problem_file(path.string(), *domain);
            ASSERT_TRUE(problem.ok());
            const std::string text = write_problem(*problem, *domain);
            auto problem2 = read_problem(text, *domain2, "written");
            ASSERT_TRUE(problem2.ok()) << path << "\n" << format_diagnostics(problem2.diagnostics()) << text;
            EXPECT_TRUE(same(*problem, *problem2)) << path;
            EXPECT_EQ(text, write_problem(*problem2, *domain2)) << path;
        }
    }
}

// The corpus: 19 domains, 44 problems (tests/corpus/README.md); the full set
// as of docs/benchmarks-planner.md: 19 domains, 311 problems.
INSTANTIATE_TEST_SUITE_P(Collections, Benchmarks,
                         ::testing::Values(Collection{"corpus", 19, 44}, Collection{"full_set", 19, 300}),
                         [](const ::testing::TestParamInfo<Collection>& param) { return param.param.name; });
