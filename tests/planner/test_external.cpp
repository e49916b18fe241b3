#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support.h"

namespace optio::planner {
namespace {

using testing::load_fixture;

std::string upper(std::string s) {
    for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return s;
}

// A plan from the embedded planner, written as a file in IPC or FF format.
std::string write_reference_plan(const testing::Loaded& t, bool ff_style) {
    PlanResult r = EmbeddedPlanner().plan(t.domain, t.problem, PlanOptions{});
    EXPECT_EQ(r.status, PlanStatus::solved);
    const auto path =
        std::filesystem::temp_directory_path() /
        (std::string("optio-test-plan-") + (ff_style ? "ff" : "ipc") + "-" + std::to_string(getpid()));
    std::ofstream out(path);
    if (ff_style) out << "ff: found legal plan as follows\n\n";
    for (std::size_t i = 0; i < r.plan->steps.size(); ++i) {
        std::string step = t.domain.action(r.plan->steps[i].action).name;
        for (pddl::ObjectId o : r.plan->steps[i].args) step += " " + t.problem.object(o).name;
        if (ff_style)
            out << (i == 0 ? "step " : "     ") << i << ": " << upper(step) << "\n";
        else
            out << "(" << step << ")\n";
    }
    if (ff_style) out << "\ntime spent: 0.00 seconds\n";
    return path.string();
}

TEST(ExternalPlanner, ReadsAnIpcPlanFile) {
    auto t = load_fixture("videocall");
    const std::string plan = write_reference_plan(t, false);
    ExternalPlanner planner({"cp " + plan + " {plan}", {}, {}, ""});
    PlanResult r = planner.plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
    EXPECT_EQ(r.statistics.exit_status, 0);
}

TEST(ExternalPlanner, ReadsFfOutputOnStdout) {
    auto t = load_fixture("videocall");
    const std::string plan = write_reference_plan(t, true);
    ExternalPlanner planner({"test -f {domain} && test -f {problem} && cat " + plan, {}, {}, ""});
    PlanResult r = planner.plan(t.domain, t.problem, PlanOptions{});
    ASSERT_EQ(r.status, PlanStatus::solved) << format_diagnostics(r.diagnostics);
    EXPECT_TRUE(testing::plan_is_valid(t, *r.plan));
}

TEST(ExternalPlanner, ReportsExitStatusAndStderr) {
    auto t = load_fixture("videocall");
    ExternalPlanner planner({"echo 'segfault in parser' >&2; exit 3", {}, {}, ""});
    PlanResult r = planner.plan(t.domain, t.problem, PlanOptions{});
    EXPECT_EQ(r.status, PlanStatus::planner_error);
    EXPECT_EQ(r.statistics.exit_status, 3);
    EXPECT_NE(r.statistics.planner_stderr.find("segfault in parser"), std::string::npos);
}

TEST(ExternalPlanner, RejectsAPlanThatNamesUnknownActions) {
    auto t = load_fixture("videocall");
    ExternalPlanner planner({"echo '(teleport base callpoint)' > {plan}", {}, {}, ""});
    PlanResult r = planner.plan(t.domain, t.problem, PlanOptions{});
    EXPECT_EQ(r.status, PlanStatus::planner_error);
    ASSERT_FALSE(r.diagnostics.empty());
    EXPECT_EQ(r.diagnostics.items().front().code, "planner.external-plan");
}

TEST(ExternalPlanner, TimeLimitKillsThePlanner) {
    auto t = load_fixture("videocall");
    ExternalPlanner planner({"sleep 30", {}, {}, ""});
    PlanOptions options;
    options.time_limit_seconds = 0.3;
    const auto start = std::chrono::steady_clock::now();
    PlanResult r = planner.plan(t.domain, t.problem, options);
    EXPECT_EQ(r.status, PlanStatus::time_limit);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10.0);
}

TEST(ExternalPlanner, MemoryLimitIsEnforced) {
    if (std::system("command -v python3 > /dev/null") != 0) GTEST_SKIP() << "python3 not installed";
    auto t = load_fixture("videocall");
    ExternalPlanner planner({"python3 -c 'x = bytearray(800 * 1024 * 1024)'", {}, {}, ""});
    PlanOptions options;
    options.memory_limit_mb = 200;
    PlanResult r = planner.plan(t.domain, t.problem, options);
    EXPECT_EQ(r.status, PlanStatus::memory_limit) << r.statistics.planner_stderr;
}

}  // namespace
}  // namespace optio::planner
