// Derived predicates (PDDL 2.2 axioms) in the embedded planner: grounded into
// GroundTask::axioms, evaluated in every state stratum by stratum, seen by the
// heuristics as zero-cost relaxed actions. Every plan is checked by the
// validator, which evaluates the axioms on its own (pddl/validator.h).
#include <gtest/gtest.h>

#include "planner/axioms.h"
#include "support.h"

namespace optio::planner {
namespace {

FactId fact(const GroundTask& task, const testing::Loaded& t, const std::string& predicate,
            const std::vector<std::string>& args) {
    const pddl::GroundAtom a = testing::atom(t, predicate, args);
    const std::optional<FactId> f = task.find_fact(a.predicate, a.args);
    if (!f) throw std::runtime_error("no fact (" + predicate + " ...)");
    return *f;
}

// Applies the ground action named `name` with `args` (the first applicable one).
State apply(const GroundTask& task, const testing::Loaded& t, const State& state, const std::string& name,
            const std::vector<std::string>& args) {
    const pddl::ActionId id = *t.domain.find_action(name);
    std::vector<pddl::ObjectId> objects;
    for (const std::string& a : args) objects.push_back(*t.problem.find_object(a));
    for (const GroundAction& a : task.actions)
        if (a.schema == id && a.args == objects && applicable(a, state)) return successor(task, a, state);
    throw std::runtime_error(name + " is not applicable");
}

TEST(Axioms, RecursiveReachabilityIsEvaluatedInEveryState) {
    const auto g = testing::ground_task(testing::load_fixture("derived_recursive"));
    const GroundTask& task = g.ground;
    const testing::Loaded& t = g.loaded;
    ASSERT_FALSE(task.axioms.empty());
    ASSERT_TRUE(task.axiom_evaluator);
    State s = initial_state(task);
    EXPECT_TRUE(s.has(fact(task, t, "powered", {"n0"})));
    // n2 - n3 are cabled but cut off from the source.
    for (const char* n : {"n1", "n2", "n3", "n4"}) EXPECT_FALSE(s.has(fact(task, t, "powered", {n}))) << n;
    s = apply(task, t, s, "lay-cable", {"n0", "n1"});
    EXPECT_TRUE(s.has(fact(task, t, "powered", {"n1"})));
    EXPECT_FALSE(s.has(fact(task, t, "powered", {"n3"})));
    s = apply(task, t, s, "lay-cable", {"n1", "n2"});
    // The fixpoint runs through the old cable: n2 powers n3.
    EXPECT_TRUE(s.has(fact(task, t, "powered", {"n2"})));
    EXPECT_TRUE(s.has(fact(task, t, "powered", {"n3"})));
    EXPECT_FALSE(s.has(fact(task, t, "powered", {"n4"})));
    EXPECT_TRUE(task.axiom_evaluator->is_derived(fact(task, t, "powered", {"n3"})));
    EXPECT_FALSE(task.axiom_evaluator->is_derived(fact(task, t, "cable", {"n0", "n1"})));
}

TEST(Axioms, NegationSeesOnlyCompleteLowerStrata) {
    const auto g = testing::ground_task(testing::load_fixture("derived_stratified"));
    const GroundTask& task = g.ground;
    const testing::Loaded& t = g.loaded;
    for (std::size_t i = 1; i < task.axioms.size(); ++i)
        EXPECT_LE(task.axioms[i - 1].stratum, task.axioms[i].stratum);
    const FactId lit_hall = fact(task, t, "lit", {"hall"});
    const FactId dark_hall = fact(task, t, "dark", {"hall"});
    for (const GroundAxiom& a : task.axioms)
        if (a.head == dark_hall) {
            ASSERT_EQ(a.body.negative, std::vector<FactId>{lit_hall});
            for (const GroundAxiom& b : task.axioms)
                if (b.head == lit_hall) {
                    EXPECT_LT(b.stratum, a.stratum);
                }
        }
    State s = initial_state(task);
    EXPECT_TRUE(s.has(dark_hall));
    EXPECT_FALSE(s.has(lit_hall));
    s = apply(task, t, s, "switch-on", {"s-hall", "hall"});
    EXPECT_TRUE(s.has(lit_hall));
    EXPECT_FALSE(s.has(dark_hall));
    EXPECT_FALSE(s.has(fact(task, t, "dark", {"lab"})));
    EXPECT_TRUE(s.has(fact(task, t, "dark", {"store"})));
}

struct SearchCase {
    const char* fixture;
    SearchAlgorithm algorithm;
    std::size_t shortest;  // length of an optimal plan
};

class AxiomTask : public ::testing::TestWithParam<SearchCase> {};

// Derived goals (all-inspected, dark, powered), derived and negated derived preconditions, and
// a derived condition of a conditional effect (noted-dark), under every search.
TEST_P(AxiomTask, IsPlannedWithAValidPlan) {
    const auto t = testing::load_fixture(GetParam().fixture);
    PlanOptions options;
    options.algorithm = GetParam().algorithm;
    options.time_limit_seconds = 30;
    const PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    // Small tasks are shortened (A*, h_max over the axioms): the plan is the shortest.
    EXPECT_EQ(r.plan->steps.size(), GetParam().shortest);
}

INSTANTIATE_TEST_SUITE_P(EverySearch, AxiomTask,
                         ::testing::Values(SearchCase{"derived_stratified", SearchAlgorithm::gbfs, 10},
                                           SearchCase{"derived_stratified", SearchAlgorithm::ehc, 10},
                                           SearchCase{"derived_stratified", SearchAlgorithm::wastar, 10},
                                           SearchCase{"derived_stratified", SearchAlgorithm::astar, 10},
                                           SearchCase{"derived_recursive", SearchAlgorithm::gbfs, 6},
                                           SearchCase{"derived_recursive", SearchAlgorithm::ehc, 6},
                                           SearchCase{"derived_recursive", SearchAlgorithm::wastar, 6},
                                           SearchCase{"derived_recursive", SearchAlgorithm::astar, 6}));

TEST(Axioms, TheStoreIsNotedDarkBeforeItIsLit) {
    // noted-dark needs the derived (dark store) in a conditional effect's condition when the lab is
    // inspected: so the lab is inspected before the store's switch goes on.
    const auto t = testing::load_fixture("derived_stratified");
    const PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    std::vector<std::string> names;
    for (const pddl::PlanStep& step : r.plan->steps) {
        std::string name = t.domain.action(step.action).name;
        for (pddl::ObjectId o : step.args) name += " " + t.problem.object(o).name;
        names.push_back(name);
    }
    const auto at = [&](const std::string& n) {
        return std::find(names.begin(), names.end(), n) - names.begin();
    };
    EXPECT_LT(at("inspect lab"), at("switch-on s-store lab"));
    EXPECT_LT(at("switch-on s-store lab"), static_cast<std::ptrdiff_t>(names.size()));
}

TEST(Axioms, AnUnreachableDerivedGoalIsUnsolvable) {
    const auto t = testing::load(testing::fixture("domain_ok_derived_recursive.pddl"),
                                 testing::fixture("problem_unsolvable_derived_recursive.pddl"));
    const PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    EXPECT_EQ(r.status, PlanStatus::unsolvable) << format_diagnostics(r.diagnostics);
    EXPECT_FALSE(r.plan);
}

TEST(Axioms, TheReplannerPlansFromAStateWithDerivedFacts) {
    const auto t = testing::load_fixture("derived_recursive");
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok()) << format_diagnostics(replanner.diagnostics());
    // Cables n0 - n1 - n2 laid: n3 is powered through the old cable; a stale (powered n6) is
    // listed by mistake and must be recomputed, not believed.
    std::vector<pddl::GroundAtom> atoms;
    for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
             {"n0", "n1"}, {"n1", "n0"}, {"n1", "n2"}, {"n2", "n1"}, {"n2", "n3"}, {"n3", "n2"}})
        atoms.push_back(testing::atom(t, "cable", {a, b}));
    atoms.push_back(testing::atom(t, "powered", {"n6"}));
    const PlanResult r = replanner.value().plan_from(atoms, {});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    // lay n3-n4, n4-n5, n5-n6 and start m4.
    EXPECT_EQ(r.plan->steps.size(), 4u);
}

TEST(Axioms, ADerivedAtomListedInAStateIsRecomputedEvenWhereNoAxiomReachesIt) {
    // (powered n6) has no ground axiom: nothing can power n6. Listed in the replanner's state,
    // it leaves the grounded universe (a re-grounding from that state) and must still be false.
    const auto t = testing::load(testing::fixture("domain_ok_derived_recursive.pddl"),
                                 testing::fixture("problem_unsolvable_derived_recursive.pddl"));
    Result<Replanner> replanner = Replanner::create(t.domain, t.problem);
    ASSERT_TRUE(replanner.ok()) << format_diagnostics(replanner.diagnostics());
    const std::vector<pddl::GroundAtom> atoms{testing::atom(t, "powered", {"n6"})};
    const PlanResult r = replanner.value().plan_from(atoms, {});
    EXPECT_EQ(r.status, PlanStatus::unsolvable) << format_diagnostics(r.diagnostics);
}

}  // namespace
}  // namespace optio::planner
