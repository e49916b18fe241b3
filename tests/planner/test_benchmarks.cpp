// End to end on the quick problems of ../shared/benchmarks: every plan validated.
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

}  // namespace
}  // namespace optio::planner
