// The lazy GBFS with FF and landmark-count queues (lama-first): valid plans,
// determinism, the options beside it, and unsolvability proved by landmarks.
#include <algorithm>

#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "planner/landmarks.h"
#include "support.h"

namespace optio::planner {
namespace {

using Task = testing::GroundedTask;
using testing::ground_task;

SearchResult search(const Task& t, bool landmarks, bool landmark_preferred = false) {
    SearchOptions options;
    options.algorithm = SearchAlgorithm::gbfs;
    options.landmarks = landmarks;
    options.landmark_preferred = landmark_preferred;
    options.deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    return run_search(t.ground, initial_state(t.ground), t.ground.goal, options);
}

::testing::AssertionResult valid(const Task& t, const SearchResult& r) {
    if (r.outcome != SearchOutcome::solved) return ::testing::AssertionFailure() << "not solved";
    return testing::plan_is_valid(t.loaded, to_plan(t.ground, r.plan));
}

struct Instance {
    const char* domain;
    const char* problem;
};

class LamaSearch : public ::testing::TestWithParam<Instance> {};

TEST_P(LamaSearch, ValidPlansWithAndWithoutLandmarksAndTheSamePlanTwice) {
    Task t = ground_task(testing::load(testing::benchmark(GetParam().domain, "domain.pddl"),
                                       testing::benchmark(GetParam().domain, GetParam().problem)));
    ASSERT_GT(find_landmarks(t.ground, initial_state(t.ground), t.ground.goal).size(),
              t.ground.goal.positive.size());
    SearchResult with = search(t, true);
    EXPECT_TRUE(valid(t, with));
    EXPECT_TRUE(valid(t, search(t, false)));
    EXPECT_TRUE(valid(t, search(t, true, true)));
    SearchResult again = search(t, true);
    EXPECT_EQ(again.plan, with.plan);
    EXPECT_EQ(again.statistics.expansions, with.statistics.expansions);
}

INSTANTIATE_TEST_SUITE_P(Benchmarks, LamaSearch,
                         ::testing::Values(Instance{"blocksworld", "instance-10.pddl"},
                                           Instance{"depots", "instance-3.pddl"},
                                           Instance{"depots-numeric", "instance-3.pddl"}),
                         [](const ::testing::TestParamInfo<Instance>& instance) {
                             std::string n =
                                 std::string(instance.param.domain) + "_" + instance.param.problem;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(LamaSearch, LandmarksSolveChildsnackWhereGoalCountGetsLost) {
    // Goal count (landmarks off) does not solve this one within seconds; lm-count does in well under one.
    Task t = ground_task(testing::load(testing::benchmark("childsnack-sat14", "domain.pddl"),
                                       testing::benchmark("childsnack-sat14", "instance-1.pddl")));
    LandmarkGraph graph = find_landmarks(t.ground, initial_state(t.ground), t.ground.goal);
    EXPECT_GT(std::count_if(graph.landmarks.begin(), graph.landmarks.end(),
                            [](const Landmark& l) { return l.disjunctive(); }),
              0);
    SearchResult r = search(t, true);
    EXPECT_TRUE(valid(t, r));
    EXPECT_EQ(search(t, true).plan, r.plan);
}

TEST(LamaSearch, SolvesTheKeysFixtureThroughTheDoor) {
    Task t = ground_task(testing::load_fixture("keys"));
    SearchResult r = search(t, true);
    ASSERT_TRUE(valid(t, r));
    EXPECT_EQ(r.plan.size(), 4u);  // move a b, pick k2 b, unlock k2 b c, pass b c
}

TEST(LamaSearch, LandmarksFromAStateProveItUnsolvable) {
    // Replanning from a state where both keys are gone: (open) has no first
    // achiever, so the landmark graph proves the goal unreachable at once.
    Task t = ground_task(testing::load_fixture("keys"));
    State s = initial_state(t.ground);
    for (std::size_t i = 0; i < t.ground.fact_count(); ++i) {
        const std::string n = t.ground.fact_name(FactId(i), t.loaded.domain, t.loaded.problem);
        if (n.rfind("(key-at", 0) == 0) s.clear(FactId(i));
    }
    EXPECT_TRUE(find_landmarks(t.ground, s, t.ground.goal).unsolvable);
    SearchOptions options;
    SearchResult r = run_search(t.ground, s, t.ground.goal, options);
    EXPECT_EQ(r.outcome, SearchOutcome::unsolvable);
    EXPECT_EQ(r.statistics.expansions, 0u);
}

}  // namespace
}  // namespace optio::planner
