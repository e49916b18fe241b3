#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;

TEST(Unsolvable, RelaxedUnreachableGoalIsProvedWithoutSearch) {
    auto t = load_fixture("negative_equality", "problem_unsolvable_relaxed.pddl");
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    EXPECT_EQ(r.status, PlanStatus::unsolvable);
    EXPECT_FALSE(r.plan);
    EXPECT_EQ(r.statistics.expansions, 0u);
}

TEST(Unsolvable, ExhaustedStateSpaceIsProvedByEveryCompleteSearch) {
    auto t = load_fixture("one_hand", "problem_unsolvable_search.pddl");
    for (SearchAlgorithm a :
         {SearchAlgorithm::ehc, SearchAlgorithm::gbfs, SearchAlgorithm::wastar, SearchAlgorithm::astar}) {
        PlanOptions options;
        options.algorithm = a;
        PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
        EXPECT_EQ(r.status, PlanStatus::unsolvable) << static_cast<int>(a);
        EXPECT_FALSE(r.plan);
    }
}

}  // namespace
}  // namespace optio::planner
