// The gbfs portfolio: lama-first interleaved, by expansions, with the same
// search that also prefers landmark achievers. Each wins where the other is
// lost; the interleaving is deterministic and respects the limits. Counts are
// expansions (deterministic), never times.
#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "planner/landmarks.h"
#include "planner/search/lazy_gbfs.h"
#include "support.h"

namespace optio::planner {
namespace {

using Task = testing::GroundedTask;
using testing::ground_task;

Task benchmark_task(const char* domain, const char* problem) {
    return ground_task(
        testing::load(testing::benchmark(domain, "domain.pddl"), testing::benchmark(domain, problem)));
}

SearchOptions gbfs(bool portfolio) {
    SearchOptions options;
    options.algorithm = SearchAlgorithm::gbfs;
    options.portfolio = portfolio;
    options.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    return options;
}

SearchResult search(const Task& t, const SearchOptions& options) {
    return run_search(t.ground, initial_state(t.ground), t.ground.goal, options);
}

::testing::AssertionResult valid(const Task& t, const SearchResult& r) {
    if (r.outcome != SearchOutcome::solved) return ::testing::AssertionFailure() << "not solved";
    return testing::plan_is_valid(t.loaded, to_plan(t.ground, r.plan));
}

// The same plan after the same work: the second search did not run, or runs alike.
::testing::AssertionResult same_search(const SearchResult& a, const SearchResult& b) {
    if (a.plan != b.plan) return ::testing::AssertionFailure() << "different plans";
    if (a.statistics.expansions != b.statistics.expansions ||
        a.statistics.evaluations != b.statistics.evaluations)
        return ::testing::AssertionFailure()
               << "expansions " << a.statistics.expansions << " and " << b.statistics.expansions
               << ", evaluations " << a.statistics.evaluations << " and " << b.statistics.evaluations;
    return ::testing::AssertionSuccess();
}

TEST(Portfolio, LandmarkAchieversSolveDepots8WhereLamaFirstWanders) {
    // lama-first alone: 6,832 expansions; preferring landmark achievers: 241,
    // so the portfolio ends in the second search's first slice.
    Task t = benchmark_task("depots", "instance-8.pddl");
    SearchResult alone = search(t, gbfs(false));
    SearchResult both = search(t, gbfs(true));
    ASSERT_TRUE(valid(t, alone));
    ASSERT_TRUE(valid(t, both));
    EXPECT_GT(alone.statistics.expansions, 5000u);
    EXPECT_LT(both.statistics.expansions, 1500u);
}

TEST(Portfolio, LamaFirstSolvesChildsnack1InItsFirstSliceAlone) {
    // Preferring landmark achievers gets lost here (no plan in 77,000
    // expansions); lama-first needs 355, within its first turn.
    Task t = benchmark_task("childsnack-sat14", "instance-1.pddl");
    SearchResult alone = search(t, gbfs(false));
    SearchResult both = search(t, gbfs(true));
    ASSERT_TRUE(valid(t, both));
    EXPECT_TRUE(same_search(both, alone));
}

TEST(Portfolio, TheSamePlanAndCountsTwice) {
    Task t = benchmark_task("depots", "instance-7.pddl");
    SearchResult first = search(t, gbfs(true));
    SearchResult again = search(t, gbfs(true));
    ASSERT_TRUE(valid(t, first));
    EXPECT_TRUE(same_search(again, first));
}

TEST(Portfolio, WithoutLandmarksThereIsOneSearch) {
    // Landmark achievers cannot be preferred without landmarks: no second search.
    Task t = benchmark_task("depots", "instance-7.pddl");
    SearchOptions off = gbfs(false);
    SearchOptions on = gbfs(true);
    off.landmarks = on.landmarks = false;
    SearchResult alone = search(t, off);
    SearchResult both = search(t, on);
    ASSERT_TRUE(valid(t, both));
    EXPECT_GT(alone.statistics.expansions, 1000u);  // past the first slice
    EXPECT_TRUE(same_search(both, alone));
}

TEST(Portfolio, APassedDeadlineStopsBothSearches) {
    Task t = benchmark_task("depots", "instance-5.pddl");  // lama-first: 229,065 expansions
    SearchOptions options = gbfs(true);
    options.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    SearchResult r = search(t, options);
    EXPECT_EQ(r.outcome, SearchOutcome::time_limit);
    EXPECT_TRUE(r.plan.empty());
    EXPECT_LT(r.statistics.expansions, 1000u);
}

TEST(Portfolio, ASearchResumedInSlicesEqualsOneRun) {
    // The portfolio relies on run(budget) picking up exactly where it stopped.
    Task t = benchmark_task("depots", "instance-7.pddl");
    const State initial = initial_state(t.ground);
    const LandmarkGraph graph = find_landmarks(t.ground, initial, t.ground.goal);
    const LandmarkCount count(t.ground, graph);
    auto heuristic = make_heuristic(HeuristicKind::ff, t.ground, t.ground.goal, false);
    const SuccessorGenerator generator(t.ground);
    const search::SharedParts shared{*heuristic, generator, &count};
    const SearchOptions options = gbfs(false);
    search::LazyGreedySearch whole(t.ground, initial, t.ground.goal, options, search::Guidance{}, shared);
    search::LazyGreedySearch sliced(t.ground, initial, t.ground.goal, options, search::Guidance{}, shared);
    const std::optional<SearchOutcome> at_once = whole.run(UINT64_MAX);
    std::optional<SearchOutcome> in_slices;
    int turns = 0;
    while (!in_slices) {
        in_slices = sliced.run(7);
        ++turns;
    }
    ASSERT_EQ(at_once, SearchOutcome::solved);
    EXPECT_EQ(in_slices, SearchOutcome::solved);
    EXPECT_GT(turns, 100);
    EXPECT_EQ(sliced.result().plan, whole.result().plan);
    EXPECT_EQ(sliced.result().statistics.expansions, whole.result().statistics.expansions);
    EXPECT_EQ(sliced.result().statistics.generated, whole.result().statistics.generated);
}

}  // namespace
}  // namespace optio::planner
