// `optio plan` end to end: exit-code bands, plan on stdout, statistics on stderr.
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include "support.h"

namespace optio::planner {
namespace {

struct CliRun {
    int exit_code = -1;
    std::string out;
    std::string err;
};

CliRun optio_plan(const std::string& arguments) {
    const std::string base = std::string(OPTIO_BINARY_DIR) + "/planner-cli-test-" + std::to_string(getpid());
    const std::string command = std::string(OPTIO_BINARY_DIR) + "/src/cli/optio plan " + arguments + " > " +
                                base + ".out 2> " + base + ".err";
    CliRun run;
    const int status = std::system(command.c_str());
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    auto slurp = [](const std::string& path) {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        std::remove(path.c_str());
        return s.str();
    };
    run.out = slurp(base + ".out");
    run.err = slurp(base + ".err");
    return run;
}

std::string pair(const std::string& stem, const std::string& problem = "") {
    return testing::fixture("domain_ok_" + stem + ".pddl") + " " +
           testing::fixture(problem.empty() ? "problem_ok_" + stem + ".pddl" : problem);
}

TEST(CliPlan, PlanOnStdoutStatisticsOnStderr) {
    CliRun r = optio_plan(pair("videocall") + " --format numbered");
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.out.rfind("0: (LEAVE-BASE BASE)", 0), 0u) << r.out;
    EXPECT_NE(r.err.find("expansions:"), std::string::npos);
    EXPECT_NE(r.err.find("grounding time:"), std::string::npos);
}

TEST(CliPlan, ExitCodeBands) {
    EXPECT_EQ(optio_plan(pair("one_hand", "problem_unsolvable_search.pddl")).exit_code, 10);
    EXPECT_EQ(optio_plan(pair("typing", "problem_ok_videocall.pddl")).exit_code, 2);  // wrong domain
    EXPECT_EQ(optio_plan(pair("typing") + " --search nosuch").exit_code, 2);
    EXPECT_EQ(optio_plan(testing::benchmark("visitall-sat11", "domain.pddl") + " " +
                         testing::benchmark("visitall-sat11", "instance-1.pddl") +
                         " --search astar --time-limit 0.2")
                  .exit_code,
              20);
}

TEST(CliPlan, JsonAndOutFile) {
    const std::string file =
        std::string(OPTIO_BINARY_DIR) + "/planner-cli-plan-" + std::to_string(getpid()) + ".txt";
    CliRun r = optio_plan(pair("costs") + " --search astar --json --out " + file);
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_NE(r.out.find("\"status\": \"solved\""), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\"cost\": 3.0"), std::string::npos);
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first, "(stairs f0 f1)");
    std::remove(file.c_str());
}

TEST(CliPlan, AxiomsAreCountedInTheStatistics) {
    CliRun r = optio_plan(pair("derived_recursive"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("axioms: "), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("axioms: 0\n"), std::string::npos) << r.err;
    CliRun j = optio_plan(pair("videocall") + " --json");
    EXPECT_NE(j.out.find("\"axioms\": 0"), std::string::npos) << j.out;
}

}  // namespace
}  // namespace optio::planner
