// RunHistory: every run, stored in a SQLite file (by default
// `.optio/runs.sqlite` in the project folder). WAL journal and one small
// transaction per event, so a run killed at any moment leaves its record and
// every event before the kill; a run without an end shows as "running" until
// `optio runs list` finds that its process is gone ("interrupted"). The
// counts (actions done, commands sent, replans) grow with each event, so an
// interrupted run shows what it did.
//
// Tables: runs(id, use_case, problem, robot, planner, started_at, finished_at,
// status, reason, actions, commands, replans, trace_file, pid, optio_version)
// and events(run_id, seq, t_ms, kind, message, data JSON).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/result.h"
#include "executor/events.h"
#include "executor/executor.h"

struct sqlite3;

namespace optio::executor {

struct RunRecord {
    std::int64_t id = 0;
    std::string use_case;
    std::string problem;
    std::string robot;
    std::string planner;
    std::string started_at;   // ISO 8601 UTC
    std::string finished_at;  // "" while running
    std::string status;       // running, goals-reached, fallback-reached, failed, stopped, interrupted
    std::string reason;
    int actions = 0;
    int commands = 0;
    int replans = 0;
    std::string trace_file;
    std::int64_t pid = 0;
    std::string optio_version;
    std::int64_t event_count = 0;
};

struct StoredEvent {
    std::int64_t sequence = 0;
    std::int64_t at_ms = 0;
    std::string kind;
    std::string message;
    std::string json;
};

class RunHistory {
public:
    // Creates the file and its folder if needed. Errors: executor.history-open.
    [[nodiscard]] static Result<std::unique_ptr<RunHistory>> open(const std::string& path);
    ~RunHistory();
    RunHistory(const RunHistory&) = delete;
    RunHistory& operator=(const RunHistory&) = delete;

    std::int64_t begin(const RunRecord& run);
    void record(std::int64_t run, const RunEvent& event);
    void finish(std::int64_t run, const RunResult& result);
    // Newest first.
    [[nodiscard]] std::vector<RunRecord> list(int limit = 50) const;
    [[nodiscard]] std::optional<RunRecord> find(std::int64_t run) const;
    [[nodiscard]] std::vector<StoredEvent> events(std::int64_t run) const;
    [[nodiscard]] const std::string& path() const { return path_; }

private:
    RunHistory(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
    void exec(const char* sql) const;
    void insert_event(std::int64_t run, const RunEvent& event);
    sqlite3* db_;
    std::string path_;
};

}  // namespace optio::executor
