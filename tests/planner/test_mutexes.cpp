// h^2 mutexes: the pairs blocksworld is known for, soundness along real plans, and the limits.
#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "planner/mutexes.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;

struct Blocks {
    testing::Loaded loaded;
    GroundTask task;
    FactId fact(const std::string& wanted) const {
        for (std::size_t i = 0; i < task.fact_count(); ++i)
            if (task.fact_name(FactId(i), loaded.domain, loaded.problem) == wanted) return FactId(i);
        throw std::runtime_error("no fact " + wanted);
    }
};

Blocks blocks() {
    auto t = load_fixture("blocks");
    Result<GroundTask> g = ground(t.domain, t.problem);
    if (!g.ok()) throw std::runtime_error(format_diagnostics(g.diagnostics()));
    GroundTask task = std::move(g).value();
    return {std::move(t), std::move(task)};
}

TEST(Mutexes, FindsTheBlocksworldPairs) {
    const Blocks b = blocks();
    const MutexTable m = find_mutexes(b.task, initial_state(b.task));
    ASSERT_TRUE(m.computed());
    EXPECT_TRUE(m.mutex(b.fact("(holding a)"), b.fact("(handempty)")));
    EXPECT_TRUE(m.mutex(b.fact("(holding a)"), b.fact("(holding b)")));
    EXPECT_TRUE(m.mutex(b.fact("(holding a)"), b.fact("(clear a)")));
    EXPECT_TRUE(m.mutex(b.fact("(on a b)"), b.fact("(clear b)")));
    EXPECT_TRUE(m.mutex(b.fact("(on a b)"), b.fact("(on c b)")));
    EXPECT_TRUE(m.mutex(b.fact("(on a b)"), b.fact("(holding b)")));
    EXPECT_TRUE(m.mutex(b.fact("(on a b)"), b.fact("(on b a)")));
    // Symmetric.
    EXPECT_TRUE(m.mutex(b.fact("(clear b)"), b.fact("(on a b)")));
    // These do hold together.
    EXPECT_FALSE(m.mutex(b.fact("(on a b)"), b.fact("(on b c)")));
    EXPECT_FALSE(m.mutex(b.fact("(holding a)"), b.fact("(on b c)")));
    EXPECT_FALSE(m.mutex(b.fact("(clear a)"), b.fact("(handempty)")));
    EXPECT_GT(m.pair_count(), 0u);
}

TEST(Mutexes, NoStateAlongAValidPlanHoldsAMutexPair) {
    // Soundness on a real benchmark: every state of the reference plan is a reachable state.
    auto t = testing::load(testing::benchmark("blocksworld", "domain.pddl"),
                           testing::benchmark("blocksworld", "instance-10.pddl"));
    Result<GroundTask> g = ground(t.domain, t.problem);
    ASSERT_TRUE(g.ok());
    const GroundTask& task = g.value();
    State state = initial_state(task);
    const MutexTable m = find_mutexes(task, state);
    ASSERT_TRUE(m.computed());
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    ASSERT_TRUE(r.plan);
    auto check = [&](const State& s) {
        std::vector<FactId> facts;
        for (std::size_t f = 0; f < task.fact_count(); ++f)
            if (s.has(FactId(f))) facts.push_back(FactId(f));
        for (FactId a : facts)
            for (FactId b : facts) ASSERT_FALSE(m.mutex(a, b));
    };
    check(state);
    for (const pddl::PlanStep& step : r.plan->steps) {
        const GroundAction* action = nullptr;
        for (const GroundAction& a : task.actions)
            if (a.schema == step.action && a.args == step.args) action = &a;
        ASSERT_NE(action, nullptr);
        ASSERT_TRUE(applicable(*action, state));
        state = successor(*action, state);
        check(state);
    }
}

TEST(Mutexes, OverTheLimitsTheTableStaysEmpty) {
    const Blocks b = blocks();
    MutexOptions few_facts;
    few_facts.max_facts = 3;
    EXPECT_FALSE(find_mutexes(b.task, initial_state(b.task), few_facts).computed());
    MutexOptions little_work;
    little_work.work_budget = 1;
    const MutexTable m = find_mutexes(b.task, initial_state(b.task), little_work);
    EXPECT_FALSE(m.computed());
    EXPECT_FALSE(m.mutex(b.fact("(holding a)"), b.fact("(handempty)")));  // unknown is never mutex
}

}  // namespace
}  // namespace optio::planner
