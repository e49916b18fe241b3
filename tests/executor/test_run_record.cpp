// The record a run begins with in the history (executor::run_record), one
// function for `optio run` and the service: the service's runs were recorded
// with origin "cli" and a version without the git revision.
#include <gtest/gtest.h>

#include "core/version.h"
#include "executor/run_history.h"
#include "support.h"

namespace optio::executor {
namespace {

TEST(RunRecord, NamesTheMissionTheRobotThePlannerTheBuildAndWhoStartedTheRun) {
    testing::UseCaseRun run("announcer", "");
    const auto record = run_record(run.mission, *run.link, *run.planner, "service");
    EXPECT_EQ(record.use_case, "announcer");
    EXPECT_FALSE(record.problem.empty());
    EXPECT_EQ(record.problem, run.mission.problem_name);
    EXPECT_EQ(record.robot, "simulator");
    EXPECT_EQ(record.planner, run.planner->describe());
    EXPECT_EQ(record.optio_version, std::string(optio::version()) + " (" + optio::git_revision() + ")");
    EXPECT_EQ(record.origin, "service");
    EXPECT_TRUE(record.trace_file.empty());
    EXPECT_EQ(record.pid, 0);  // RunHistory::begin writes this process's
}

}  // namespace
}  // namespace optio::executor
