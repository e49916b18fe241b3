// The time a plan source reports is the planning it did (it read ~0 when the
// clock was read as an argument beside the planning call, in whichever order
// the compiler chose).
#include <chrono>

#include <gtest/gtest.h>

#include "executor/mission_loader.h"
#include "executor/planner_source.h"

using namespace optio;
using namespace optio::executor;

TEST(PlanSourceTiming, TheEmbeddedPlannerReportsTheTimeItTook) {
    auto loaded = load_mission(std::string(OPTIO_SOURCE_DIR) + "/examples/usecases/videocall.yaml");
    ASSERT_TRUE(loaded.ok()) << format_diagnostics(loaded.diagnostics());
    const Mission& mission = loaded->mission;
    auto source = ReplannerSource::create(mission);
    ASSERT_TRUE(source.ok());
    const Belief belief(*mission.domain, *mission.problem);
    const auto started = std::chrono::steady_clock::now();
    const PlanAttempt attempt = (*source)->plan(belief, problem_goals(*mission.problem));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    ASSERT_EQ(attempt.status, PlanStatus::found) << attempt.message;
    EXPECT_GT(attempt.seconds, 0.0);
    EXPECT_LE(attempt.seconds, elapsed);
    // Planning is most of the call: the reported time is not a clock read before it.
    EXPECT_GT(attempt.seconds, 0.1 * elapsed);
}
