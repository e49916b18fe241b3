// Small tasks get the shortest plan whatever the search: on this compiled
// videocall, greedy search alone detours through the charging base (10 steps);
// the bounded A* that follows it finds the paper's 9-step plan (Figure 12).
#include <gtest/gtest.h>

#include "pddl/plan.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;
using testing::plan_is_valid;

PlanResult plan_detour(SearchAlgorithm algorithm, bool shorten) {
    auto t = load_fixture("detour");
    PlanOptions options;
    options.algorithm = algorithm;
    options.shorten_small_tasks = shorten;
    EmbeddedPlanner planner;
    PlanResult r = planner.plan(t.domain, t.problem, options);
    EXPECT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    if (r.plan) {
        EXPECT_TRUE(plan_is_valid(t, *r.plan));
    }
    return r;
}

class ShortenedSearch : public ::testing::TestWithParam<SearchAlgorithm> {};

TEST_P(ShortenedSearch, GivesTheShortestPlanOnASmallTask) {
    auto t = load_fixture("detour");
    PlanResult r = plan_detour(GetParam(), true);
    ASSERT_TRUE(r.plan);
    EXPECT_EQ(pddl::write_plan(*r.plan, t.domain, t.problem, pddl::PlanFormat::numbered),
              "0: (MOVE CHARGING_BASE HALL_ANNOUNCE)\n"
              "1: (CALL_PATIENT HALL_ANNOUNCE PATIENT01)\n"
              "2: (MOVE HALL_ANNOUNCE HALL_CALL)\n"
              "3: (DETECT_PATIENT PATIENT01 HALL_CALL)\n"
              "4: (IDENTIFY_PATIENT PATIENT01)\n"
              "5: (START_VIDEOCALL PATIENT01)\n"
              "6: (FINISH_VIDEOCALL PATIENT01)\n"
              "7: (SAY_BYE PATIENT01)\n"
              "8: (MOVE HALL_CALL CHARGING_BASE)\n"
              "; cost = 9\n");
}

INSTANTIATE_TEST_SUITE_P(EverySearch, ShortenedSearch,
                         ::testing::Values(SearchAlgorithm::ehc, SearchAlgorithm::gbfs,
                                           SearchAlgorithm::wastar, SearchAlgorithm::astar));

TEST(ShortenedSearch, NeverLongerThanTheUnshortenedPlan) {
    for (SearchAlgorithm a : {SearchAlgorithm::ehc, SearchAlgorithm::gbfs, SearchAlgorithm::wastar}) {
        PlanResult plain = plan_detour(a, false);
        PlanResult shortened = plan_detour(a, true);
        ASSERT_TRUE(plain.plan && shortened.plan);
        EXPECT_LE(shortened.plan->steps.size(), plain.plan->steps.size());
        EXPECT_EQ(shortened.plan->steps.size(), 9u);
    }
}

TEST(ShortenedSearch, BudgetShrinksWithTheNumberOfActions) {
    // Regression: satellite instance-10 (1784 ground actions, first plan after
    // about 140 expansions) spent 20000 h_max expansions, seconds, failing to
    // shorten. The budget is now 50,000 / actions, about 28 here.
    auto t = testing::load(testing::benchmark("satellite", "domain.pddl"),
                           testing::benchmark("satellite", "instance-10.pddl"));
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved);
    ASSERT_GT(r.statistics.actions, 1000u);
    EXPECT_LT(r.statistics.expansions, 600u);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
}

}  // namespace
}  // namespace optio::planner
