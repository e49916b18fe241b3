// Every domain and problem under /work/shared/benchmarks reads and checks
// without errors, and the round trip read -> write -> read -> write holds.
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

std::vector<BenchmarkSet> benchmark_sets() {
    std::vector<BenchmarkSet> sets;
    const fs::path root = fs::path(OPTIO_SHARED_DIR) / "benchmarks";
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

}  // namespace

TEST(Benchmarks, EveryDomainAndProblemReadsAndChecksClean) {
    const auto sets = benchmark_sets();
    ASSERT_GE(sets.size(), 19u);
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
    EXPECT_GE(problems, 300u);
}

TEST(Benchmarks, RoundTripGivesTheSameModelAndTheSameText) {
    for (const auto& set : benchmark_sets()) {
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
