// The validator accepts every reference plan under <collection>/*/plans and
// rejects mutated plans naming the step that fails. Always on the corpus in
// tests/corpus; also on the full set when OPTIO_BENCHMARKS_DIR names it
// (support/benchmark_sets.h), skipped with a message otherwise.
#include <filesystem>

#include <gtest/gtest.h>

#include "pddl/plan.h"
#include "pddl/reader.h"
#include "pddl/validator.h"
#include "support.h"

namespace fs = std::filesystem;
using namespace optio;
using namespace optio::pddl;
using namespace optio::pddl::testing;

namespace {

struct Case {
    fs::path domain, problem, plan;
};

std::vector<Case> reference_plans(const fs::path& root) {
    std::vector<Case> cases;
    for (const auto& dir : fs::directory_iterator(root)) {
        if (!fs::exists(dir.path() / "plans")) continue;
        for (const auto& plan : fs::directory_iterator(dir.path() / "plans")) {
            fs::path problem = dir.path() / plan.path().filename().replace_extension(".pddl");
            if (fs::exists(problem)) cases.push_back({dir.path() / "domain.pddl", problem, plan.path()});
        }
    }
    std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.plan < b.plan; });
    return cases;
}

struct Loaded {
    Domain domain;
    Problem problem;
    Plan plan;
};

Loaded load(const Case& c) {
    auto domain = read_domain_file(c.domain.string());
    EXPECT_TRUE(domain.ok()) << format_diagnostics(domain.diagnostics());
    auto problem = read_problem_file(c.problem.string(), *domain);
    EXPECT_TRUE(problem.ok()) << format_diagnostics(problem.diagnostics());
    auto plan = read_plan(slurp(c.plan.string()), *domain, *problem, c.plan.string());
    EXPECT_TRUE(plan.ok()) << format_diagnostics(plan.diagnostics());
    return {std::move(*domain), std::move(*problem), std::move(*plan)};
}

// A collection and the least number of reference plans it holds.
struct Collection {
    const char* name;
    std::size_t plans;
};
// Test names and ctest's listing show the collection by its name.
void PrintTo(const Collection& collection, std::ostream* out) {
    *out << collection.name;
}

class ReferencePlans : public ::testing::TestWithParam<Collection> {
protected:
    void SetUp() override {
        if (std::string(GetParam().name) == "corpus") {
            cases_ = reference_plans(test_corpus::corpus_dir());
            return;
        }
        const auto dir = test_corpus::full_set_dir();
        if (!dir) GTEST_SKIP() << test_corpus::full_set_missing();
        ASSERT_TRUE(test_corpus::is_full_set(*dir));
        cases_ = reference_plans(*dir);
    }
    std::vector<Case> cases_;
};

}  // namespace

TEST_P(ReferencePlans, AreAllAccepted) {
    const auto& cases = cases_;
    ASSERT_GE(cases.size(), GetParam().plans);
    for (const auto& c : cases) {
        const Loaded l = load(c);
        ASSERT_FALSE(l.plan.steps.empty()) << c.plan;
        const ValidationReport report = validate_plan(l.domain, l.problem, l.plan);
        EXPECT_TRUE(report.valid) << c.plan << ": " << format_diagnostics(report.diagnostics);
        if (!l.problem.metric) {
            EXPECT_EQ(report.cost, static_cast<double>(l.plan.steps.size())) << c.plan;
        }
    }
}

// Appends, after the goal is reached, the first step of the plan that is not
// applicable there; the validator must name exactly that step.
TEST_P(ReferencePlans, WithABadStepAppendedAfterTheGoalAreRejectedNamingThatStep) {
    for (const auto& c : cases_) {
        Loaded l = load(c);
        const std::size_t n = l.plan.steps.size();
        bool found = false;
        for (std::size_t candidate = 0; candidate < n && !found; ++candidate) {
            Plan mutated = l.plan;
            mutated.steps.push_back(l.plan.steps[candidate]);
            const ValidationReport report = validate_plan(l.domain, l.problem, mutated);
            if (report.valid) continue;
            found = true;
            ASSERT_TRUE(report.failed_step.has_value()) << c.plan;
            EXPECT_EQ(*report.failed_step, n) << c.plan;
            EXPECT_EQ(report.diagnostics.items()[0].code, "plan.precondition-unsatisfied") << c.plan;
            EXPECT_FALSE(report.reason.empty());
        }
        EXPECT_TRUE(found) << c.plan << ": every step is applicable after the goal";
    }
}

TEST_P(ReferencePlans, WithADroppedStepAreRejectedAtOrAfterIt) {
    for (const auto& c : cases_) {
        Loaded l = load(c);
        if (l.plan.steps.size() < 2) continue;
        const std::size_t k = l.plan.steps.size() / 2;
        l.plan.steps.erase(l.plan.steps.begin() + static_cast<long>(k));
        const ValidationReport report = validate_plan(l.domain, l.problem, l.plan);
        if (report.valid) continue;  // the reference plan had a redundant step
        if (report.failed_step) {
            EXPECT_GE(*report.failed_step, k) << c.plan;
        } else {
            EXPECT_EQ(report.diagnostics.items()[0].code, "plan.goal-unsatisfied") << c.plan;
        }
    }
}

// The corpus: 43 reference plans (tests/corpus/README.md); the full set: 277.
INSTANTIATE_TEST_SUITE_P(Collections, ReferencePlans,
                         ::testing::Values(Collection{"corpus", 43}, Collection{"full_set", 270}),
                         [](const ::testing::TestParamInfo<Collection>& param) { return param.param.name; });

TEST(Validator, BlocksworldMutationsNameTheFailingStepAndPrecondition) {
    const std::string dir = benchmark("blocksworld/");
    auto domain = read_domain_file(dir + "domain.pddl");
    ASSERT_TRUE(domain.ok());
    auto problem = read_problem_file(dir + "instance-1.pddl", *domain);
    ASSERT_TRUE(problem.ok());
    // Reference: (pick-up b) (stack b a) (pick-up c) (stack c b) (pick-up d) (stack d c)
    const std::string good = slurp(dir + "plans/instance-1.plan");
    {
        auto plan = read_plan(good, *domain, *problem);
        ASSERT_TRUE(plan.ok());
        EXPECT_TRUE(validate_plan(*domain, *problem, *plan).valid);
    }
    {  // step 0 dropped: (stack b a) now fails, at index 0
        auto plan =
            read_plan("(stack b a)\n(pick-up c)\n(stack c b)\n(pick-up d)\n(stack d c)\n", *domain, *problem);
        ASSERT_TRUE(plan.ok());
        const auto report = validate_plan(*domain, *problem, *plan);
        EXPECT_FALSE(report.valid);
        ASSERT_TRUE(report.failed_step.has_value());
        EXPECT_EQ(*report.failed_step, 0u);
        EXPECT_EQ(report.reason, "(holding b)");
        EXPECT_EQ(report.diagnostics.items()[0].code, "plan.precondition-unsatisfied");
        EXPECT_EQ(report.diagnostics.items()[0].span.line, 1u);
    }
    {  // arguments of step 1 swapped: (stack a b) needs (holding a)
        auto plan =
            read_plan("(pick-up b)\n(stack a b)\n(pick-up c)\n(stack c b)\n(pick-up d)\n(stack d c)\n",
                      *domain, *problem);
        ASSERT_TRUE(plan.ok());
        const auto report = validate_plan(*domain, *problem, *plan);
        ASSERT_TRUE(report.failed_step.has_value());
        EXPECT_EQ(*report.failed_step, 1u);
        EXPECT_EQ(report.reason, "(holding a)");
    }
    {  // a step appended after the goal whose precondition is violated
        auto plan = read_plan(good + "(unstack c d)\n", *domain, *problem);
        ASSERT_TRUE(plan.ok());
        const auto report = validate_plan(*domain, *problem, *plan);
        ASSERT_TRUE(report.failed_step.has_value());
        EXPECT_EQ(*report.failed_step, 6u);
        EXPECT_NE(report.diagnostics.items()[0].message.find("step 6 (unstack c d)"), std::string::npos)
            << report.diagnostics.items()[0].message;
    }
    {  // last step dropped: every step applies, the goal fails
        auto plan =
            read_plan("(pick-up b)\n(stack b a)\n(pick-up c)\n(stack c b)\n(pick-up d)\n", *domain, *problem);
        ASSERT_TRUE(plan.ok());
        const auto report = validate_plan(*domain, *problem, *plan);
        EXPECT_FALSE(report.valid);
        EXPECT_FALSE(report.failed_step.has_value());
        EXPECT_EQ(report.diagnostics.items()[0].code, "plan.goal-unsatisfied");
        EXPECT_EQ(report.reason, "(on d c)");
    }
}
