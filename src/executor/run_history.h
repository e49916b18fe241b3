// RunHistory: every run, stored in a SQLite file (by default
// `.optio/runs.sqlite` in the project folder). WAL journal and one small
// transaction per event, so a run killed at any moment leaves its record and
// every event before the kill; a run without an end shows as "running" until
// `optio runs list` finds that its process is gone ("interrupted"). The
// counts (actions done, commands sent, replans) grow with each event, so an
// interrupted run shows what it did.
//
// Tables: runs(id, use_case, problem, robot, planner, started_at, finished_at,
// status, reason, actions, commands, replans, trace_file, pid, optio_version,
// origin), events(run_id, seq, t_ms, kind, message, data JSON) and
// stop_requests(run_id, reason, requested_at): another process (the studio)
// asks a run to stop by adding a row, which the run's StopRequestWatcher sees.
//
// Thread-safe: one connection, each call under a mutex. Other processes may
// read and write the same file at the same time (WAL; busy timeout 5 s).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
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
    std::string origin = "cli";  // cli, studio, service: who started the run
    std::int64_t event_count = 0;
    int alerts = 0;  // `alert` events
};

// The record a run of `mission` begins with (RunHistory::begin): its use case and problem, the
// robot and the planner as they describe themselves, this optio's version and git revision, and who
// started it (`origin`: cli, studio, service). The caller adds what only it knows (a trace file).
[[nodiscard]] RunRecord run_record(const Mission& mission, const robot::RobotLink& link,
                                   const PlanSource& planner, std::string origin);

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
    // Events with seq > `after`, in order, at most `limit`.
    [[nodiscard]] std::vector<StoredEvent> events_after(std::int64_t run, std::int64_t after,
                                                        int limit = 1000) const;
    // Asks the run to stop (from any process); the first request's reason is kept.
    void request_stop(std::int64_t run, const std::string& reason);
    // The reason of a stop request for the run, if there is one.
    [[nodiscard]] std::optional<std::string> stop_requested(std::int64_t run) const;
    [[nodiscard]] const std::string& path() const { return path_; }

private:
    RunHistory(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
    void exec(const char* sql) const;
    void insert_event(std::int64_t run, const RunEvent& event);
    void add_missing_columns();
    sqlite3* db_;
    std::string path_;
    mutable std::recursive_mutex mutex_;
};

// Watches the history for a stop request of one run, from a thread of its
// own, every `interval` (its own connection to the file), and calls
// `on_request(reason)` once when one appears. Destroying it ends the thread
// at once.
class StopRequestWatcher {
public:
    StopRequestWatcher(std::string history_path, std::int64_t run, std::chrono::milliseconds interval,
                       std::function<void(const std::string&)> on_request);
    ~StopRequestWatcher();
    StopRequestWatcher(const StopRequestWatcher&) = delete;
    StopRequestWatcher& operator=(const StopRequestWatcher&) = delete;

private:
    std::mutex mutex_;
    std::condition_variable wake_;
    bool done_ = false;
    std::thread thread_;
};

}  // namespace optio::executor
