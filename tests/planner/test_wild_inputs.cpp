// Inputs as the IPC files write them (tests/pddl/good fixtures) plan: grounding
// follows every parent of a type and every type of an object.
#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

std::string pddl_fixture(const std::string& name) {
    return std::string(OPTIO_SOURCE_DIR) + "/tests/pddl/good/" + name;
}

TEST(WildInputs, TypesWithTwoParentsAndObjectsWithTwoTypesGroundAndPlan) {
    const auto t = testing::load(pddl_fixture("domain_ok_type_two_parents.pddl"),
                                 pddl_fixture("problem_ok_object_several_types.pddl"));
    PlanOptions options;
    options.time_limit_seconds = 20;
    EmbeddedPlanner planner;
    const PlanResult r = planner.plan(t.domain, t.problem, options);
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    // go to p11 (a place as an area), light it (a zone), go on to hall.
    ASSERT_EQ(r.plan->steps.size(), 3u);
}

TEST(WildInputs, VarsArePlannedAsParameters) {
    const auto t = testing::load(pddl_fixture("domain_ok_vars.pddl"), pddl_fixture("problem_ok_vars.pddl"));
    EmbeddedPlanner planner;
    const PlanResult r = planner.plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    ASSERT_EQ(r.plan->steps.size(), 2u);
    std::vector<std::string> args;
    for (pddl::ObjectId o : r.plan->steps[0].args) args.push_back(t.problem.object(o).name);
    EXPECT_EQ(args, (std::vector<std::string>{"box", "a", "b"}));
}

TEST(WildInputs, DerivedPredicatesArePlanned) {
    // Once refused with planner.derived-predicates; tests/planner/test_axioms.cpp covers axioms.
    const auto t =
        testing::load(pddl_fixture("domain_ok_derived.pddl"), pddl_fixture("problem_ok_derived.pddl"));
    EmbeddedPlanner planner;
    const PlanResult r = planner.plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    ASSERT_TRUE(r.plan);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    EXPECT_EQ(r.plan->steps.size(), 2u);  // switch a (lights b through the door), switch c
}

}  // namespace
}  // namespace optio::planner
