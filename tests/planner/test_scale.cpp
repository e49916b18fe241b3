// The planner at use-case scale (issue 16, item 4): the videocall with hundreds
// of halls is ground in halves (N + N move actions, not N * N) and planned
// without detours; the invariants the halves and the memoised quantifiers rely on.
#include <gtest/gtest.h>

#include "../../bench/planner/scale_videocall.h"
#include "planner/plan_improvement.h"
#include "support.h"

namespace optio::planner {
namespace {

testing::Loaded from_text(const std::string& domain, const std::string& problem) {
    Result<pddl::Domain> d = pddl::read_domain(domain);
    if (!d.ok()) throw std::runtime_error(format_diagnostics(d.diagnostics()));
    testing::Loaded out{std::move(d).value(), {}};
    Result<pddl::Problem> p = pddl::read_problem(problem, out.domain);
    if (!p.ok()) throw std::runtime_error(format_diagnostics(p.diagnostics()));
    out.problem = std::move(p).value();
    return out;
}

GroundTask ground_ok(const testing::Loaded& t, const GroundingOptions& options = {}) {
    Result<GroundTask> g = ground(t.domain, t.problem, options);
    if (!g.ok()) throw std::runtime_error(format_diagnostics(g.diagnostics()));
    return std::move(g).value();
}

PlanResult plan_ok(const testing::Loaded& t, PlanOptions options = {}) {
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    EXPECT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    if (r.plan) {
        EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    }
    return r;
}

TEST(UseCaseScale, ThreeHundredHallsPlanWithoutDetour) {
    const bench::ScaleVideocall generated = bench::scale_videocall(300, 100, 3, 1);
    const testing::Loaded t = from_text(generated.domain, generated.problem);
    const PlanResult r = plan_ok(t);
    ASSERT_TRUE(r.plan);
    EXPECT_EQ(r.plan->steps.size(), generated.optimal_length);  // 8: no hall -> base -> hall
    // Halves: about 2 x 302 move actions, not 302 x 302.
    EXPECT_LT(r.statistics.actions, 2000u);
}

TEST(UseCaseScale, SeveralPatientsNoStepThatOneStepReplaces) {
    const bench::ScaleVideocall generated = bench::scale_videocall(300, 100, 3, 3);
    const testing::Loaded t = from_text(generated.domain, generated.problem);
    const PlanResult r = plan_ok(t);
    ASSERT_TRUE(r.plan);
    // Calling each patient in turn is 7 steps each and the way back; never two moves in a row.
    EXPECT_LE(r.plan->steps.size(), 7u * 3u + 1u);
    const auto move = *t.domain.find_action("move");
    for (std::size_t i = 1; i < r.plan->steps.size(); ++i)
        EXPECT_FALSE(r.plan->steps[i - 1].action == move && r.plan->steps[i].action == move) << "step " << i;
}

TEST(PlanImprovement, RemovesTheDetourWithoutTheShorteningSearch) {
    // The compiled videocall where greedy search detours through the base (10 steps, not 9).
    const testing::Loaded t = testing::load_fixture("detour");
    PlanOptions improved_only;
    improved_only.shorten_small_tasks = false;
    PlanOptions neither = improved_only;
    neither.improve_plans = false;
    const PlanResult greedy = plan_ok(t, neither);
    const PlanResult improved = plan_ok(t, improved_only);
    ASSERT_TRUE(greedy.plan && improved.plan);
    EXPECT_EQ(greedy.plan->steps.size(), 10u);
    EXPECT_EQ(improved.plan->steps.size(), 9u);
}

TEST(Halves, SameShortestPlanAsTheWholeGrounding) {
    const bench::ScaleVideocall generated = bench::scale_videocall(80, 20, 3, 1);
    const testing::Loaded t = from_text(generated.domain, generated.problem);
    const GroundTask halves = ground_ok(t);
    GroundingOptions whole_options;
    whole_options.split_free_parameters = 0;
    const GroundTask whole = ground_ok(t, whole_options);
    EXPECT_EQ(halves.pending_facts.size(), 1u);  // move only
    EXPECT_TRUE(whole.pending_facts.empty());
    EXPECT_LT(halves.actions.size() * 10, whole.actions.size());
    PlanOptions astar;
    astar.algorithm = SearchAlgorithm::astar;
    const PlanResult a = plan_ok(t, astar);
    ASSERT_TRUE(a.plan);
    EXPECT_EQ(a.plan->steps.size(), generated.optimal_length);  // the halves cost one step together
}

TEST(Halves, EveryOtherActionAndTheGoalNeedNothingPending) {
    const bench::ScaleVideocall generated = bench::scale_videocall(80, 20, 3, 1);
    const GroundTask task = ground_ok(from_text(generated.domain, generated.problem));
    ASSERT_EQ(task.pending_facts.size(), 1u);
    const FactId pending = task.pending_facts[0];
    const auto has = [](const std::vector<FactId>& v, FactId f) {
        return std::find(v.begin(), v.end(), f) != v.end();
    };
    std::size_t firsts = 0;
    std::size_t seconds = 0;
    for (const GroundAction& a : task.actions) {
        if (a.part == ActionPart::second_half) {
            ++seconds;
            EXPECT_TRUE(has(a.precondition.positive, pending));
            EXPECT_TRUE(has(a.del, pending));
            EXPECT_TRUE(a.is_step());
            continue;
        }
        EXPECT_TRUE(has(a.precondition.negative, pending));
        if (a.part == ActionPart::first_half) {
            ++firsts;
            EXPECT_TRUE(has(a.add, pending));
            EXPECT_FALSE(a.is_step());
            EXPECT_EQ(a.cost, 0.0);
        }
    }
    EXPECT_EQ(firsts, 82u);  // one per point the robot can be at
    EXPECT_EQ(seconds, 82u);
    EXPECT_TRUE(has(task.goal.negative, pending));
    EXPECT_FALSE(initial_state(task).has(pending));
}

// A domain `name` over places with `body` (predicates and one action), 70 places (above the 64
// bindings that make halves pay off), the robot at p0.
testing::Loaded places_task(const std::string& name, const std::string& body, const std::string& goal) {
    std::string objects;
    for (int i = 0; i < 70; ++i) objects += " p" + std::to_string(i);
    return from_text(
        "(define (domain " + name + ") (:requirements :strips :typing) (:types place) " + body + ")",
        "(define (problem p) (:domain " + name + ") (:objects" + objects +
            " - place) (:init (at p0)) (:goal " + goal + "))");
}

TEST(Halves, NotWhereAFirstHalfAddCouldBeUndoneByASecondHalfDelete) {
    // paint ?here ?there with ?here = ?there: PDDL deletes first, then adds, so (marked p0)
    // holds after (paint p0 p0). Halves would delete it after adding it: not split.
    const testing::Loaded t = places_task("paint", R"((:predicates (at ?p - place) (marked ?p - place))
  (:action paint :parameters (?here ?there - place) :precondition (at ?here)
    :effect (and (marked ?here) (not (marked ?there)))))",
                                          "(marked p0)");
    const GroundTask task = ground_ok(t);
    EXPECT_TRUE(task.pending_facts.empty());
    const PlanResult r = plan_ok(t);
    ASSERT_TRUE(r.plan);
    EXPECT_EQ(r.plan->steps.size(), 1u);
}

TEST(Halves, SameStateAsTheWholeActionWhenBothHalvesTouchOneFact) {
    // go p0 p0: the first half deletes (at p0), the second adds it back, as PDDL does it.
    const testing::Loaded t = places_task("go", R"((:predicates (at ?p - place) (left ?p - place))
  (:action go :parameters (?from ?to - place) :precondition (at ?from)
    :effect (and (not (at ?from)) (left ?from) (at ?to))))",
                                          "(and (left p0) (at p0))");
    const GroundTask task = ground_ok(t);
    EXPECT_EQ(task.pending_facts.size(), 1u);
    const PlanResult r = plan_ok(t);
    ASSERT_TRUE(r.plan);
    ASSERT_EQ(r.plan->steps.size(), 1u);  // (go p0 p0), both arguments set
    EXPECT_EQ(t.problem.object(r.plan->steps[0].args[0]).name, "p0");
    EXPECT_EQ(t.problem.object(r.plan->steps[0].args[1]).name, "p0");
}

// Opening a door needs no key to block it: the forall reads ?x.
testing::Loaded doors(const std::string& goal_door) {
    return from_text(
        R"((define (domain open) (:requirements :strips :typing :universal-preconditions :negative-preconditions)
  (:types door key)
  (:predicates (blocked ?d - door ?k - key) (opened ?d - door))
  (:action open :parameters (?x - door)
    :precondition (forall (?k - key) (not (blocked ?x ?k)))
    :effect (opened ?x)))
)",
        "(define (problem p) (:domain open) (:objects d1 d2 - door k1 k2 - key) (:init (blocked d1 k2)) "
        "(:goal (opened " +
            goal_door + ")))");
}

TEST(QuantifiedConditions, GroundOncePerBindingOfTheirFreeVariables) {
    // The forall's ground form differs per ?x: memoised by ?x's value, not shared between doors.
    const testing::Loaded open = doors("d2");
    const PlanResult r = plan_ok(open);
    ASSERT_TRUE(r.plan);
    EXPECT_EQ(r.plan->steps.size(), 1u);
    const testing::Loaded blocked = doors("d1");
    const PlanResult none = EmbeddedPlanner().plan(blocked.domain, blocked.problem, PlanOptions{});
    EXPECT_EQ(none.status, PlanStatus::unsolvable);
}

// A plan with a detour and a useless step: go a b, ring, go b c (go a c does it in one step).
struct Walk {
    testing::Loaded loaded;
    GroundTask task;
    std::vector<OperatorId> detour;

    Walk()
        : loaded(from_text(R"((define (domain walk) (:requirements :strips :typing)
  (:types place)
  (:predicates (at ?p - place) (rang))
  (:action go :parameters (?from ?to - place) :precondition (at ?from)
    :effect (and (not (at ?from)) (at ?to)))
  (:action ring :parameters () :precondition () :effect (rang)))
)",
                           "(define (problem p) (:domain walk) (:objects a b c - place) (:init (at a)) "
                           "(:goal (at c)))")),
          task(ground_ok(loaded)),
          detour{op("go", {"a", "b"}), op("ring", {}), op("go", {"b", "c"})} {}

    OperatorId op(const std::string& name, const std::vector<std::string>& args) const {
        for (std::size_t i = 0; i < task.actions.size(); ++i) {
            const GroundAction& a = task.actions[i];
            if (a.artificial() || loaded.domain.action(a.schema).name != name || a.args.size() != args.size())
                continue;
            bool same = true;
            for (std::size_t k = 0; k < args.size(); ++k)
                same = same && loaded.problem.object(a.args[k]).name == args[k];
            if (same) return OperatorId(i);
        }
        throw std::runtime_error("no ground action " + name);
    }
};

TEST(PlanImprovement, ReplacesADetourByOneStepAndLeavesOutAUselessStep) {
    const Walk walk;
    const SuccessorGenerator generator(walk.task);
    PlanImprovementStatistics stats;
    const std::vector<OperatorId> better =
        improve_plan(walk.task, generator, initial_state(walk.task), walk.task.goal, walk.detour, {}, &stats);
    EXPECT_EQ(better, (std::vector<OperatorId>{walk.op("go", {"a", "c"})}));
    EXPECT_GE(stats.shortcuts + stats.eliminations, 2u);
}

TEST(PlanImprovement, StopsAtItsWorkBudget) {
    const Walk walk;
    const SuccessorGenerator generator(walk.task);
    PlanImprovementOptions none;
    none.work_budget = 0;
    PlanImprovementStatistics stats;
    EXPECT_EQ(improve_plan(walk.task, generator, initial_state(walk.task), walk.task.goal, walk.detour, none,
                           &stats),
              walk.detour);
    EXPECT_EQ(stats.work, 0u);
}

}  // namespace
}  // namespace optio::planner
