// Stopping `optio run` from another process (the studio's stop button): a
// stop request in the run history ends the run with status "stopped" and
// exit code 130, as SIGINT does.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>

#include "executor/run_history.h"
#include "optio_process.h"

namespace fs = std::filesystem;
using namespace optio::executor;
using optio::testing::spawn_optio;
using optio::testing::wait_exit;

namespace {

const std::string EXAMPLES = std::string(OPTIO_SOURCE_DIR) + "/examples/";

}  // namespace

TEST(CliStopRequest, AStopRequestInTheHistoryEndsTheRunWithStopped) {
    const fs::path dir = fs::temp_directory_path() / ("optio-stop-request-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    // Wall time and a long first command: the run is still going when the request comes.
    std::ofstream(dir / "slow.yaml") << "durations: {default: 60s}\n";
    const std::string history_path = (dir / "runs.sqlite").string();
    const pid_t child = spawn_optio({"run", EXAMPLES + "usecases/videocall.yaml", "--scenario",
                                     (dir / "slow.yaml").string(), "--history", history_path, "-q"},
                                    (dir / "out.txt").string());
    // Wait for its first command in the history (the run is live then).
    std::int64_t run = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (run == 0 && std::chrono::steady_clock::now() < deadline) {
        if (fs::exists(history_path)) {
            auto history = RunHistory::open(history_path);
            ASSERT_TRUE(history.ok());
            for (const auto& record : history.value()->list()) {
                if (record.commands > 0) run = record.id;
            }
        }
        if (run == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_NE(run, 0);
    {
        auto history = RunHistory::open(history_path);
        ASSERT_TRUE(history.ok());
        history.value()->request_stop(run, "stopped from the studio");
    }
    EXPECT_EQ(wait_exit(child), 130);
    auto history = RunHistory::open(history_path);
    ASSERT_TRUE(history.ok());
    const auto record = history.value()->find(run);
    ASSERT_TRUE(record.has_value());
    EXPECT_EQ(record->status, "stopped");
    EXPECT_EQ(record->reason, "stopped from the studio");
    const auto events = history.value()->events(run);
    ASSERT_FALSE(events.empty());
    EXPECT_EQ(events.back().kind, "run_finished");
    fs::remove_all(dir);
}

TEST(CliStopRequest, AUseCaseInAProjectRecordsIntoTheProjectsHistory) {
    const fs::path project =
        fs::temp_directory_path() / ("optio-project-history-" + std::to_string(::getpid()));
    fs::remove_all(project);
    fs::create_directories(project / "usecases");
    fs::copy_file(EXAMPLES + "usecases/announcer.yaml", project / "usecases" / "announcer.yaml");
    fs::copy(EXAMPLES + "robots", project / "robots", fs::copy_options::recursive);
    const pid_t child =
        spawn_optio({"run", (project / "usecases" / "announcer.yaml").string(), "--virtual-time", "-q"},
                    (project / "out.txt").string());
    EXPECT_EQ(wait_exit(child), 0);
    auto history = RunHistory::open((project / ".optio" / "runs.sqlite").string());
    ASSERT_TRUE(history.ok());
    const auto runs = history.value()->list();
    ASSERT_EQ(runs.size(), 1U);
    EXPECT_EQ(runs[0].use_case, "announcer");
    EXPECT_EQ(runs[0].origin, "cli");
    EXPECT_EQ(runs[0].status, "goals-reached");
    fs::remove_all(project);
}
