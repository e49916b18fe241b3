// The failure policy: a failed command is retried as the robot profile says,
// with a doubling back-off; once its retries are spent the ground action is
// left out of the run's next plans; when nothing else reaches the goals, the
// fallback. Each step is an alert.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "executor/mission_loader.h"
#include "sim_run.h"

using namespace optio;
using namespace optio::executor;
namespace fs = std::filesystem;

namespace {

const fs::path EXAMPLES = fs::path(OPTIO_SOURCE_DIR) / "examples";

// The examples' CLARC profile with `retry_lines` added under `link:`, and a scenario.
class FailurePolicy : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("optio-failure-policy-" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_);
        fs::copy(EXAMPLES / "robots" / "clarc", root_ / "clarc", fs::copy_options::recursive);
    }
    void TearDown() override { fs::remove_all(root_); }

    executor::testing::SimRun run(const std::string& use_case, const std::string& retry_lines,
                                  const std::string& scenario) {
        std::ifstream in(root_ / "clarc" / "robot.yaml");
        std::string profile((std::istreambuf_iterator<char>(in)), {});
        // The example's own failure policy goes; the test's takes its place.
        profile = profile.substr(0, profile.find("  # Failure policy"));
        const auto at = profile.find("link:\n");
        profile.insert(at + 6, retry_lines);
        std::ofstream(root_ / "clarc" / "robot.yaml") << profile;
        std::ofstream(root_ / "scenario.yaml") << scenario;
        auto loaded = load_mission((EXAMPLES / "usecases" / (use_case + ".yaml")).string(), "",
                                   (root_ / "clarc").string());
        if (!loaded.ok()) throw std::runtime_error(format_diagnostics(loaded.diagnostics()));
        return executor::testing::run_on_sim(loaded->mission, (root_ / "scenario.yaml").string());
    }

    static std::vector<std::string> alerts(const executor::testing::SimRun& run) {
        std::vector<std::string> out;
        for (const auto& event : run.events) {
            if (event.kind == EventKind::alert) out.push_back(event.message);
        }
        return out;
    }

    fs::path root_;
};

bool starts_with(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

TEST_F(FailurePolicy, RetriesWithDoublingBackOffThenSucceeds) {
    const auto result =
        run("announcer", "  retries:\n    move: 2\n  retry_backoff: 100ms\n",
            "faults:\n  - command: move(hall_announce)\n    fail: 2\n    reason: door closed\n");
    ASSERT_EQ(result.result.status, RunStatus::goals_reached) << result.result.reason;
    const auto said = alerts(result);
    ASSERT_EQ(said.size(), 2u);
    EXPECT_TRUE(starts_with(said[0], "retrying move(\"hall_announce\") (1 of 2) in 100 ms")) << said[0];
    EXPECT_TRUE(starts_with(said[1], "retrying move(\"hall_announce\") (2 of 2) in 200 ms")) << said[1];
    EXPECT_EQ(result.result.replans, 0);  // the same plan went on
    EXPECT_EQ(std::count(result.commands.begin(), result.commands.end(), "move(\"hall_announce\")"), 3);
}

TEST_F(FailurePolicy, ASpentActionIsLeftOutAndTheRunGoesAroundIt) {
    // The direct way to the call room fails three times; with two retries the
    // executor gives it up and the next plan goes through the TV hall.
    const auto result =
        run("videocall", "  retries:\n    move: 2\n  retry_backoff: 10ms\n",
            "faults:\n  - command: move(hall_call)\n    fail: 3\n    reason: lift out of order\n");
    ASSERT_EQ(result.result.status, RunStatus::goals_reached) << result.result.reason;
    const auto said = alerts(result);
    ASSERT_EQ(said.size(), 3u);
    EXPECT_TRUE(starts_with(said[2], "gave up on (move hall_announce hall_call) for the rest of this run"))
        << said[2];
    const RunEvent* replan = nullptr;
    for (const auto& event : result.events) {
        if (event.kind == EventKind::replan) replan = &event;
    }
    ASSERT_NE(replan, nullptr);
    EXPECT_EQ(std::find(replan->plan.begin(), replan->plan.end(), "(move hall_announce hall_call)"),
              replan->plan.end());
    // Another way into the call room was taken.
    EXPECT_NE(std::find_if(result.actions_done.begin(), result.actions_done.end(),
                           [](const std::string& a) {
                               return starts_with(a, "(move ") &&
                                      a.find(" hall_call)") != std::string::npos &&
                                      a != "(move hall_announce hall_call)";
                           }),
              result.actions_done.end());
}

TEST_F(FailurePolicy, NoWayAroundEndsInTheFallbackWithAnAlert) {
    const auto result =
        run("announcer", "  default_retries: 1\n  retry_backoff: 10ms\n",
            "faults:\n  - command: move(hall_announce)\n    fail: 99\n    reason: door closed\n");
    EXPECT_EQ(result.result.status, RunStatus::fallback_reached) << result.result.reason;
    const auto said = alerts(result);
    ASSERT_EQ(said.size(), 3u);
    EXPECT_TRUE(starts_with(said[0], "retrying move(\"hall_announce\") (1 of 1)")) << said[0];
    EXPECT_TRUE(starts_with(said[1], "gave up on (move charging_base hall_announce)")) << said[1];
    EXPECT_TRUE(starts_with(said[2], "pursuing the fallback")) << said[2];
}

}  // namespace
