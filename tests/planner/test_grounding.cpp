#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;

TEST(Grounding, FoldsStaticFactsAndKeepsOnlyReachableActions) {
    auto t = load_fixture("typing");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok()) << format_diagnostics(g.diagnostics());
    // adjacent is static: no fact for it; moves exist only along the 6 adjacent pairs.
    for (const GroundFact& f : g->facts) EXPECT_NE(t.domain.predicate(f.predicate).name, "adjacent");
    std::size_t moves = 0;
    for (const GroundAction& a : g->actions)
        if (t.domain.action(a.schema).name == "move") ++moves;
    EXPECT_EQ(moves, 6u);
    // at: 4 rooms; item-at: 2 items x 4 rooms; holding: 2; free: 1.
    EXPECT_EQ(g->facts.size(), 4u + 8u + 2u + 1u);
    EXPECT_FALSE(g->goal_impossible);
}

TEST(Grounding, EqualityAndNegativePreconditions) {
    auto t = load_fixture("negative_equality");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    for (const GroundAction& a : g->actions) {
        if (t.domain.action(a.schema).name == "move") {
            EXPECT_NE(a.args[0], a.args[1]);  // (not (= ?from ?to)) folded at grounding time
            // (not (locked ?to)) stays only where ?to can be locked; elsewhere it is true forever.
            const bool to_vault = t.problem.object(a.args[1]).name == "vault";
            EXPECT_EQ(a.precondition.negative.size(), to_vault ? 1u : 0u);
        }
    }
}

TEST(Grounding, QuantifiersExpandAndDisjunctionsSplit) {
    auto t = load_fixture("quantifiers");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    std::size_t ring = 0;
    std::size_t sweep = 0;
    for (const GroundAction& a : g->actions) {
        const std::string& name = t.domain.action(a.schema).name;
        if (name == "ring") ++ring;  // exists over 3 toys -> 3 alternatives
        if (name == "sweep") {       // (or alarm tidy) -> 2 alternatives, forall delete of 3 facts
            ++sweep;
            EXPECT_EQ(a.del.size(), 3u);
        }
        if (name == "declare-tidy") {
            EXPECT_EQ(a.precondition.positive.size(), 3u);
        }
    }
    EXPECT_EQ(ring, 3u);
    EXPECT_EQ(sweep, 2u);
}

TEST(Grounding, ConditionalEffectsStayConditional) {
    auto t = load_fixture("conditional");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    bool found = false;
    for (const GroundAction& a : g->actions)
        if (t.domain.action(a.schema).name == "move" && a.args[0] != a.args[1]) {
            EXPECT_EQ(a.conditional.size(), 2u);  // one per portable
            found = true;
        }
    EXPECT_TRUE(found);
}

TEST(Grounding, NumericFluentsBecomeLinearAndIrrelevantOnesCosts) {
    auto t = load_fixture("numeric");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    // fuel (in conditions) and flights (in the goal) are state variables; distance/capacity are folded.
    EXPECT_EQ(g->numeric_vars.size(), 2u);
    for (const GroundAction& a : g->actions)
        for (const NumericCondition& c : a.precondition.numeric) EXPECT_EQ(c.expression.terms.size(), 1u);
}

TEST(Grounding, ActionCostsFromTheMetric) {
    auto t = load_fixture("costs");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    EXPECT_TRUE(g->has_costs);
    EXPECT_EQ(g->numeric_vars.size(), 0u);  // total-cost is not kept in the state
    for (const GroundAction& a : g->actions)
        EXPECT_DOUBLE_EQ(a.cost, t.domain.action(a.schema).name == "lift" ? 10.0 : 1.0);
}

TEST(Grounding, UnreachableGoalIsDetected) {
    auto t = load_fixture("negative_equality", "problem_unsolvable_relaxed.pddl");
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    EXPECT_TRUE(g->goal_impossible);
}

TEST(Grounding, TimeLimitIsReported) {
    auto t = testing::load(testing::benchmark("visitall-sat11", "domain.pddl"),
                           testing::benchmark("visitall-sat11", "instance-1.pddl"));
    GroundingOptions options;
    options.deadline = std::chrono::steady_clock::now();  // already over
    Result<GroundTask> g = ground(t.domain, t.problem, options);
    ASSERT_FALSE(g.ok());
    EXPECT_EQ(g.diagnostics().items().front().code, "planner.time-limit");
}

}  // namespace
}  // namespace optio::planner
