#include <gtest/gtest.h>

#include "planner/grounding.h"
#include "support.h"

namespace optio::planner {
namespace {

using testing::atom;
using testing::load_fixture;

// The fluent atoms true after executing the first `steps` steps of `plan`.
std::vector<pddl::GroundAtom> state_after(const testing::Loaded& t, const pddl::Plan& plan,
                                          std::size_t steps) {
    Result<GroundTask> g = ground(t.domain, t.problem);
    State s = initial_state(g.value());
    for (std::size_t i = 0; i < steps; ++i)
        for (const GroundAction& a : g->actions)
            if (a.schema == plan.steps[i].action && a.args == plan.steps[i].args && applicable(a, s)) {
                s = successor(a, s);
                break;
            }
    std::vector<pddl::GroundAtom> atoms;
    for (std::size_t f = 0; f < g->facts.size(); ++f)
        if (s.has(FactId(f))) atoms.push_back(pddl::GroundAtom{g->facts[f].predicate, g->facts[f].args, {}});
    return atoms;
}

TEST(Replanning, FromEveryMidPlanStateWithoutGroundingAgain) {
    auto t = load_fixture("videocall");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    PlanResult first = replanner->plan_from(state_after(t, pddl::Plan{}, 0), {});
    ASSERT_EQ(first.status, PlanStatus::solved);
    const pddl::Plan plan = *first.plan;
    for (std::size_t k = 1; k <= plan.steps.size(); ++k) {
        PlanResult r = replanner->plan_from(state_after(t, plan, k), {});
        ASSERT_EQ(r.status, PlanStatus::solved) << "after step " << k;
        EXPECT_LE(r.plan->steps.size(), plan.steps.size() - k + 1);
    }
    EXPECT_EQ(replanner->regroundings(), 0u);
}

TEST(Replanning, WithANewGoal) {
    auto t = load_fixture("videocall");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    GoalSpec goal;
    goal.atoms.push_back(atom(t, "robot-at", {"hall3"}));
    goal.negated.push_back(atom(t, "charging", {}));
    PlanResult r = replanner->plan_from(state_after(t, pddl::Plan{}, 0), {}, goal);
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_EQ(r.plan->steps.size(), 2u);  // leave-base, move
    EXPECT_EQ(t.domain.action(r.plan->steps[1].action).name, "move");
    EXPECT_EQ(replanner->regroundings(), 0u);
}

TEST(Replanning, AnEmergencyMakesTheGoalUnreachable) {
    auto t = load_fixture("videocall");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    // (emergency) was unreachable at grounding time: the task is re-grounded from this state.
    auto atoms = state_after(t, pddl::Plan{}, 0);
    atoms.push_back(atom(t, "emergency", {}));
    PlanResult r = replanner->plan_from(atoms, {});
    EXPECT_EQ(r.status, PlanStatus::unsolvable);
    EXPECT_EQ(replanner->regroundings(), 1u);
}

TEST(Replanning, AFactOutsideTheUniverseIsRegroundedAndUsed) {
    auto t = load_fixture("videocall");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    // Maria walked to hall3 on her own: (patient-at maria hall3) was unreachable.
    std::vector<pddl::GroundAtom> atoms{atom(t, "robot-at", {"base"}), atom(t, "charging", {}),
                                        atom(t, "patient-at", {"maria", "hall3"})};
    PlanResult r = replanner->plan_from(atoms, {});
    ASSERT_EQ(r.status, PlanStatus::solved);
    EXPECT_EQ(replanner->regroundings(), 1u);
    bool visits_hall3 = false;
    for (const pddl::PlanStep& s : r.plan->steps)
        for (pddl::ObjectId o : s.args)
            if (t.problem.object(o).name == "hall3") visits_hall3 = true;
    EXPECT_TRUE(visits_hall3);
}

TEST(Replanning, NumericStateAndGoal) {
    auto t = load_fixture("numeric");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok());
    pddl::FluentValue fuel{*t.domain.find_function("fuel"), {*t.problem.find_object("p1")}, 5.0, {}};
    pddl::FluentValue flights{*t.domain.find_function("flights"), {}, 2.0, {}};
    // Already at c with a full tank and two flights done: one more flight.
    PlanResult r = replanner->plan_from({atom(t, "at", {"p1", "c"})}, {fuel, flights});
    ASSERT_EQ(r.status, PlanStatus::solved);
    EXPECT_EQ(r.plan->steps.size(), 1u);
    GoalSpec goal;
    goal.atoms.push_back(atom(t, "at", {"p1", "b"}));
    goal.numeric.push_back(
        NumericGoal{*t.domain.find_function("flights"), {}, pddl::Comparator::greater_equal, 4.0});
    PlanResult r2 = replanner->plan_from({atom(t, "at", {"p1", "c"})}, {fuel, flights}, goal);
    ASSERT_EQ(r2.status, PlanStatus::solved);
    EXPECT_GE(r2.plan->steps.size(), 2u);
    EXPECT_EQ(replanner->regroundings(), 0u);
}

}  // namespace
}  // namespace optio::planner
