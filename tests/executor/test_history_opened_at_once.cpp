// A new run history opened by several processes at once (optio run beside the
// studio, the service beside a CLI run): each sets the schema up in turn, so
// every open succeeds. Before, two could both find no `origin` column and
// one's ALTER TABLE failed ("duplicate column name"), so its open failed.
#include <atomic>
#include <filesystem>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "executor/run_history.h"

using namespace optio::executor;
namespace fs = std::filesystem;

TEST(HistoryOpenedAtOnce, EveryConnectionOpensANewHistory) {
    const fs::path dir = fs::temp_directory_path() / ("optio-opened-at-once-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (int round = 0; round < 25; ++round) {
        const std::string path = (dir / ("runs-" + std::to_string(round) + ".sqlite")).string();
        constexpr int CONNECTIONS = 4;  // each RunHistory is its own SQLite connection, as a process's is
        std::atomic<int> ready{0};
        std::atomic<int> opened{0};
        std::vector<std::string> errors(CONNECTIONS);
        std::vector<std::thread> threads;
        for (int i = 0; i < CONNECTIONS; ++i)
            threads.emplace_back([&, i] {
                ++ready;
                while (ready.load() < CONNECTIONS) std::this_thread::yield();  // all open together
                auto history = RunHistory::open(path);
                if (history.ok()) {
                    RunRecord record;
                    record.use_case = "announcer";
                    record.origin = "service";
                    if (history.value()->begin(record) > 0) ++opened;
                } else {
                    errors[static_cast<std::size_t>(i)] = history.diagnostics().items().front().message;
                }
            });
        for (auto& thread : threads) thread.join();
        for (const auto& error : errors) EXPECT_EQ(error, "") << "round " << round;
        ASSERT_EQ(opened.load(), CONNECTIONS) << "round " << round;
    }
    auto history = RunHistory::open((dir / "runs-0.sqlite").string());
    ASSERT_TRUE(history.ok());
    const auto runs = history.value()->list();
    ASSERT_EQ(runs.size(), 4U);
    for (const auto& run : runs) EXPECT_EQ(run.origin, "service");
    fs::remove_all(dir);
}
