// An interrupted run's history carries its counts (issue 17): the counts of
// actions done, commands sent and replans grow with the run's events, so a
// run killed before finish() no longer shows 0/0/0.
#include <filesystem>

#include <gtest/gtest.h>
#include <unistd.h>

#include "executor/run_history.h"

using namespace optio::executor;
namespace fs = std::filesystem;

namespace {

struct HistoryFile {
    fs::path path = fs::temp_directory_path() / ("optio-counts-" + std::to_string(::getpid()) + ".sqlite");
    HistoryFile() { fs::remove(path); }
    ~HistoryFile() {
        for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(path.string() + suffix);
    }
};

RunEvent event_of(EventKind kind, std::uint64_t sequence) {
    RunEvent event;
    event.kind = kind;
    event.sequence = sequence;
    return event;
}

}  // namespace

TEST(HistoryCounts, ARunWithoutAnEndKeepsTheCountsOfItsEvents) {
    HistoryFile file;
    std::int64_t id = 0;
    {
        auto history = RunHistory::open(file.path.string());
        ASSERT_TRUE(history.ok());
        RunRecord record;
        record.use_case = "announcer";
        record.pid = 999999999;  // no such process: the run reads as interrupted
        id = (*history)->begin(record);
        std::uint64_t sequence = 0;
        for (const auto kind :
             {EventKind::run_started, EventKind::plan, EventKind::action_started, EventKind::command_sent,
              EventKind::command_done, EventKind::command_sent, EventKind::command_done,
              EventKind::action_done, EventKind::replan, EventKind::action_started, EventKind::command_sent})
            (*history)->record(id, event_of(kind, ++sequence));
        // The process is killed here: finish() never runs.
    }
    auto reopened = RunHistory::open(file.path.string());
    ASSERT_TRUE(reopened.ok());
    const auto run = (*reopened)->find(id);
    ASSERT_TRUE(run.has_value());
    EXPECT_EQ(run->status, "interrupted");
    EXPECT_EQ(run->actions, 1);
    EXPECT_EQ(run->commands, 3);
    EXPECT_EQ(run->replans, 1);
    EXPECT_EQ(run->event_count, 11);
}

TEST(HistoryCounts, FinishWritesTheRunsOwnFinalCounts) {
    HistoryFile file;
    auto history = RunHistory::open(file.path.string());
    ASSERT_TRUE(history.ok());
    const auto id = (*history)->begin(RunRecord{});
    (*history)->record(id, event_of(EventKind::command_sent, 1));
    RunResult result;
    result.status = RunStatus::goals_reached;
    result.actions_done = 4;
    result.commands_sent = 9;
    result.replans = 2;
    (*history)->finish(id, result);
    const auto run = (*history)->find(id);
    ASSERT_TRUE(run.has_value());
    EXPECT_EQ(run->actions, 4);
    EXPECT_EQ(run->commands, 9);
    EXPECT_EQ(run->replans, 2);
}
