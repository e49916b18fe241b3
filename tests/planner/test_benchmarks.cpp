// End to end on benchmark problems, every plan validated: the quick problems
// of the corpus (tests/corpus) always; with the full set (OPTIO_BENCHMARKS_DIR,
// support/benchmark_sets.h), also the first instance of each of its domains,
// so a domain added there is covered without a list here. Coverage and speed
// on every problem of the full set belong to bench/planner/run_benchmarks.py.
#include <charconv>
#include <filesystem>
#include <optional>
#include <string_view>

#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

struct Quick {
    const char* domain;
    const char* instance;
};

class QuickBenchmark : public ::testing::TestWithParam<Quick> {};

TEST_P(QuickBenchmark, SolvedWithAValidPlan) {
    auto t = testing::load(testing::benchmark(GetParam().domain, "domain.pddl"),
                           testing::benchmark(GetParam().domain, GetParam().instance));
    PlanOptions options;
    options.time_limit_seconds = 10;
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved) << to_string(r.status) << format_diagnostics(r.diagnostics);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
}

const Quick QUICK[] = {
    {"gripper", "instance-1.pddl"},
    {"gripper", "instance-3.pddl"},
    {"blocksworld", "instance-1.pddl"},
    {"blocksworld", "instance-5.pddl"},
    {"logistics00", "instance-1.pddl"},
    {"logistics00", "instance-5.pddl"},
    {"miconic", "instance-1.pddl"},
    {"miconic", "instance-10.pddl"},
    {"depots", "instance-1.pddl"},
    {"depots", "instance-2.pddl"},
    {"driverlog", "instance-1.pddl"},
    {"driverlog", "instance-3.pddl"},
    {"zenotravel", "instance-1.pddl"},
    {"zenotravel", "instance-3.pddl"},
    {"satellite", "instance-1.pddl"},
    {"satellite", "instance-3.pddl"},
    {"rovers", "instance-1.pddl"},
    {"rovers", "instance-3.pddl"},
    {"elevators-sat08", "instance-1.pddl"},
    {"childsnack-sat14", "instance-3.pddl"},
    {"mprime", "instance-1.pddl"},
    {"mprime", "instance-3.pddl"},
    {"tetris-sat14", "instance-1.pddl"},
    {"depots-numeric", "instance-1.pddl"},
    {"depots-numeric", "instance-2.pddl"},
    {"driverlog-numeric", "instance-1.pddl"},
    {"driverlog-numeric", "instance-2.pddl"},
    {"zenotravel-numeric", "instance-1.pddl"},
    {"zenotravel-numeric", "instance-3.pddl"},
    {"satellite-numeric", "instance-1.pddl"},
    {"satellite-numeric", "instance-2.pddl"},
    {"rovers-numeric", "instance-1.pddl"},
    {"rovers-numeric", "instance-2.pddl"},
};

std::string name(const ::testing::TestParamInfo<Quick>& info) {
    std::string n = std::string(info.param.domain) + "_" + info.param.instance;
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, QuickBenchmark, ::testing::ValuesIn(QUICK), name);

// N of "instance-N.pddl"; nullopt for any other name.
std::optional<unsigned> instance_number(const std::filesystem::path& file) {
    const std::string name = file.filename().string();
    const std::string_view prefix = "instance-";
    if (name.rfind(prefix, 0) != 0) return std::nullopt;
    unsigned n = 0;
    const auto [end, error] = std::from_chars(name.data() + prefix.size(), name.data() + name.size(), n);
    if (error != std::errc() || std::string_view(end, name.data() + name.size() - end) != ".pddl")
        return std::nullopt;
    return n;
}

TEST(FullBenchmarkSet, FirstInstanceOfEveryDomainSolvedWithAValidPlan) {
    namespace fs = std::filesystem;
    const auto dir = optio::test_corpus::full_set_dir();
    if (!dir) GTEST_SKIP() << optio::test_corpus::full_set_missing();
    ASSERT_TRUE(optio::test_corpus::is_full_set(*dir));
    std::size_t domains = 0;
    for (const auto& domain : fs::directory_iterator(*dir)) {
        if (!fs::exists(domain.path() / "domain.pddl")) continue;
        std::optional<fs::path> first;
        for (const auto& file : fs::directory_iterator(domain.path())) {
            const auto n = instance_number(file.path());
            if (n && (!first || *n < *instance_number(*first))) first = file.path();
        }
        if (!first) continue;
        ++domains;
        auto t = testing::load((domain.path() / "domain.pddl").string(), first->string());
        PlanOptions options;
        options.time_limit_seconds = 10;
        PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
        ASSERT_EQ(r.status, PlanStatus::solved)
            << *first << ": " << to_string(r.status) << format_diagnostics(r.diagnostics);
        EXPECT_TRUE(testing::plan_is_valid(t, *r.plan)) << *first;
    }
    EXPECT_GE(domains, 19u);
}

}  // namespace
}  // namespace optio::planner
