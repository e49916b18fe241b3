#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;
using testing::plan_is_valid;

struct Case {
    const char* stem;
    SearchAlgorithm algorithm;
};

class EverySearchSolvesEveryFeature : public ::testing::TestWithParam<Case> {};

TEST_P(EverySearchSolvesEveryFeature, WithAValidPlan) {
    auto t = load_fixture(GetParam().stem);
    PlanOptions options;
    options.algorithm = GetParam().algorithm;
    options.time_limit_seconds = 20;
    EmbeddedPlanner planner;
    PlanResult r = planner.plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved) << to_string(r.status) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_FALSE(r.plan->steps.empty());
    EXPECT_TRUE(plan_is_valid(t, *r.plan));
    EXPECT_GT(r.statistics.facts, 0u);
    EXPECT_GT(r.statistics.actions, 0u);
}

std::vector<Case> all_cases() {
    std::vector<Case> out;
    for (const char* stem :
         {"typing", "negative_equality", "quantifiers", "conditional", "numeric", "costs", "videocall"})
        for (SearchAlgorithm a :
             {SearchAlgorithm::ehc, SearchAlgorithm::gbfs, SearchAlgorithm::wastar, SearchAlgorithm::astar})
            out.push_back({stem, a});
    return out;
}

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
    static const char* names[] = {"ehc", "gbfs", "wastar", "astar"};
    return std::string(info.param.stem) + "_" + names[static_cast<int>(info.param.algorithm)];
}

INSTANTIATE_TEST_SUITE_P(Features, EverySearchSolvesEveryFeature, ::testing::ValuesIn(all_cases()),
                         case_name);

TEST(AStar, FindsTheCheapestPlanByMetric) {
    auto t = load_fixture("costs");
    PlanOptions options;
    options.algorithm = SearchAlgorithm::astar;
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved);
    EXPECT_DOUBLE_EQ(r.cost, 3.0);  // three flights of stairs, not one lift ride at 10
    EXPECT_EQ(r.plan->steps.size(), 3u);
}

TEST(AStar, FindsTheShortestPlan) {
    auto t = load_fixture("typing");
    PlanOptions options;
    options.algorithm = SearchAlgorithm::astar;
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved);
    // cup: pick, move, move, drop; book: move, pick, move, move, move, drop.
    EXPECT_EQ(r.plan->steps.size(), 10u);
    EXPECT_TRUE(plan_is_valid(t, *r.plan));
}

TEST(Numeric, RefuelsBeforeEachLongFlight) {
    auto t = load_fixture("numeric");
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved);
    std::size_t refuels = 0;
    for (const pddl::PlanStep& s : r.plan->steps)
        if (t.domain.action(s.action).name == "refuel") ++refuels;
    EXPECT_GE(refuels, 3u);
    EXPECT_TRUE(plan_is_valid(t, *r.plan));
}

TEST(Anytime, NeverWorseThanTheFirstPlan) {
    auto t = load_fixture("costs");
    PlanOptions first;
    first.algorithm = SearchAlgorithm::gbfs;
    PlanResult a = EmbeddedPlanner().plan(t.domain, t.problem, first);
    PlanOptions anytime = first;
    anytime.anytime_seconds = 2.0;
    PlanResult b = EmbeddedPlanner().plan(t.domain, t.problem, anytime);
    ASSERT_EQ(a.status, PlanStatus::solved);
    ASSERT_EQ(b.status, PlanStatus::solved);
    EXPECT_LE(b.cost, a.cost);
    EXPECT_DOUBLE_EQ(b.cost, 3.0);
    EXPECT_TRUE(plan_is_valid(t, *b.plan));
}

TEST(Determinism, SameInputSamePlan) {
    for (SearchAlgorithm algorithm : {SearchAlgorithm::ehc, SearchAlgorithm::gbfs, SearchAlgorithm::wastar}) {
        auto t = testing::load(testing::benchmark("logistics00", "domain.pddl"),
                               testing::benchmark("logistics00", "instance-10.pddl"));
        PlanOptions options;
        options.algorithm = algorithm;
        PlanResult a = EmbeddedPlanner().plan(t.domain, t.problem, options);
        auto t2 = testing::load(testing::benchmark("logistics00", "domain.pddl"),
                                testing::benchmark("logistics00", "instance-10.pddl"));
        PlanResult b = EmbeddedPlanner().plan(t2.domain, t2.problem, options);
        ASSERT_EQ(a.status, PlanStatus::solved);
        ASSERT_EQ(b.status, PlanStatus::solved);
        EXPECT_EQ(a.plan->steps, b.plan->steps);
    }
}

}  // namespace
}  // namespace optio::planner
