#include "executor/run_history.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <thread>

#include <sqlite3.h>
#include <unistd.h>

#include "core/version.h"
#include "executor/sqlite_statement.h"
#include "executor/trace_jsonl.h"

namespace optio::executor {

namespace {

std::string now_iso() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return buffer;
}

using Statement = SqliteStatement;

constexpr const char* RUN_COLUMNS =
    "id, use_case, problem, robot, planner, started_at, finished_at, status, reason, actions, commands, "
    "replans, "
    "trace_file, pid, optio_version, (SELECT COUNT(*) FROM events WHERE run_id = runs.id), "
    "COALESCE(origin, 'cli'), (SELECT COUNT(*) FROM events WHERE run_id = runs.id AND kind = 'alert')";

RunRecord read_run(const Statement& row) {
    RunRecord run;
    run.id = row.integer(0);
    run.use_case = row.text(1);
    run.problem = row.text(2);
    run.robot = row.text(3);
    run.planner = row.text(4);
    run.started_at = row.text(5);
    run.finished_at = row.text(6);
    run.status = row.text(7);
    run.reason = row.text(8);
    run.actions = static_cast<int>(row.integer(9));
    run.commands = static_cast<int>(row.integer(10));
    run.replans = static_cast<int>(row.integer(11));
    run.trace_file = row.text(12);
    run.pid = row.integer(13);
    run.optio_version = row.text(14);
    run.event_count = row.integer(15);
    run.origin = row.text(16);
    run.alerts = static_cast<int>(row.integer(17));
    // A run whose process is gone without writing its end was killed.
    if (run.status == "running" && run.pid > 0 && ::kill(static_cast<pid_t>(run.pid), 0) != 0 &&
        errno == ESRCH) {
        run.status = "interrupted";
        if (run.reason.empty()) run.reason = "the process ended without closing the run";
    }
    return run;
}

}  // namespace

Result<std::unique_ptr<RunHistory>> RunHistory::open(const std::string& path) {
    DiagnosticList diagnostics;
    std::error_code error;
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent, error);
    sqlite3* db = nullptr;
    if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
        SQLITE_OK) {
        diagnostics.error(
            "executor.history-open", SourceSpan{path, 0, 0},
            "cannot open the run history '" + path + "': " + (db ? sqlite3_errmsg(db) : "out of memory"));
        sqlite3_close(db);
        return diagnostics;
    }
    std::unique_ptr<RunHistory> history(new RunHistory(db, path));
    sqlite3_busy_timeout(db, 5000);
    // A new history opened by several processes at once: SQLite answers "database is locked"
    // at once, without waiting, where waiting could deadlock (switching to WAL, a lock upgrade).
    // The set-up is idempotent, so it is tried again, for up to about 5 s.
    for (int attempt = 0;; ++attempt) {
        try {
            history->exec("PRAGMA journal_mode=WAL");
            history->exec("PRAGMA synchronous=NORMAL");
            history->exec(
                "CREATE TABLE IF NOT EXISTS runs(id INTEGER PRIMARY KEY AUTOINCREMENT, use_case TEXT, "
                "problem "
                "TEXT, "
                "robot TEXT, planner TEXT, started_at TEXT, finished_at TEXT, status TEXT, reason TEXT, "
                "actions INTEGER DEFAULT 0, commands INTEGER DEFAULT 0, replans INTEGER DEFAULT 0, "
                "trace_file "
                "TEXT, "
                "pid INTEGER, optio_version TEXT)");
            history->exec(
                "CREATE TABLE IF NOT EXISTS events(run_id INTEGER NOT NULL REFERENCES runs(id), seq INTEGER "
                "NOT "
                "NULL, "
                "t_ms INTEGER, kind TEXT, message TEXT, data TEXT, PRIMARY KEY(run_id, seq))");
            history->exec(
                "CREATE TABLE IF NOT EXISTS stop_requests(run_id INTEGER PRIMARY KEY, reason TEXT, "
                "requested_at "
                "TEXT)");
            history->add_missing_columns();
            break;
        } catch (const std::exception& failure) {
            const bool locked = std::string_view(failure.what()).find("locked") != std::string_view::npos;
            if (locked && attempt < 250) {
                std::this_thread::sleep_for(std::chrono::milliseconds(20));
                continue;
            }
            diagnostics.error("executor.history-open", SourceSpan{path, 0, 0},
                              "cannot use '" + path + "' as a run history: " + failure.what());
            return diagnostics;
        }
    }
    return history;
}

RunHistory::~RunHistory() {
    sqlite3_close(db_);
}

// A history written by an older optio has no `origin` column: added (its runs read as "cli").
void RunHistory::add_missing_columns() {
    Statement columns(db_, "PRAGMA table_info(runs)");
    bool has_origin = false;
    while (columns.step()) has_origin = has_origin || columns.text(1) == "origin";
    if (has_origin) return;
    try {
        exec("ALTER TABLE runs ADD COLUMN origin TEXT");
    } catch (const std::runtime_error&) {
        // Two processes opening a new history at once (optio run beside the studio) both
        // saw no `origin`; the other one added it first. Anything else is an error.
        Statement again(db_, "PRAGMA table_info(runs)");
        while (again.step())
            if (again.text(1) == "origin") return;
        throw;
    }
}

void RunHistory::exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
        std::string text = message ? message : "unknown error";
        sqlite3_free(message);
        throw std::runtime_error(text);
    }
}

RunRecord run_record(const Mission& mission, const robot::RobotLink& link, const PlanSource& planner,
                     std::string origin) {
    RunRecord record;
    record.use_case = mission.use_case;
    record.problem = mission.problem_name;
    record.robot = link.describe();
    record.planner = planner.describe();
    record.optio_version = std::string(optio::version()) + " (" + optio::git_revision() + ")";
    record.origin = std::move(origin);
    return record;
}

std::int64_t RunHistory::begin(const RunRecord& run) {
    std::lock_guard lock(mutex_);
    Statement insert(
        db_,
        "INSERT INTO runs(use_case, problem, robot, planner, started_at, status, trace_file, pid, "
        "optio_version, origin) VALUES(?, ?, ?, ?, ?, 'running', ?, ?, ?, ?)");
    insert.bind(1, run.use_case)
        .bind(2, run.problem)
        .bind(3, run.robot)
        .bind(4, run.planner)
        .bind(5, run.started_at.empty() ? now_iso() : run.started_at)
        .bind(6, run.trace_file)
        .bind(7, run.pid != 0 ? run.pid : static_cast<std::int64_t>(::getpid()))
        .bind(8, run.optio_version)
        .bind(9, run.origin);
    insert.step();
    return sqlite3_last_insert_rowid(db_);
}

void RunHistory::record(std::int64_t run, const RunEvent& event) {
    std::lock_guard lock(mutex_);
    // The run's counts grow with its events, in the same transaction, so a
    // run killed or interrupted keeps what it did; finish() writes the final ones.
    const char* counter = event.kind == EventKind::action_done    ? "actions"
                          : event.kind == EventKind::command_sent ? "commands"
                          : event.kind == EventKind::replan       ? "replans"
                                                                  : nullptr;
    if (counter == nullptr) return insert_event(run, event);
    exec("BEGIN IMMEDIATE");
    try {
        insert_event(run, event);
        Statement update(
            db_, (std::string("UPDATE runs SET ") + counter + " = " + counter + " + 1 WHERE id = ?").c_str());
        update.bind(1, run);
        update.step();
        exec("COMMIT");
    } catch (...) {
        sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

void RunHistory::insert_event(std::int64_t run, const RunEvent& event) {
    Statement insert(
        db_,
        "INSERT OR REPLACE INTO events(run_id, seq, t_ms, kind, message, data) VALUES(?, ?, ?, ?, ?, ?)");
    insert.bind(1, run)
        .bind(2, static_cast<std::int64_t>(event.sequence))
        .bind(3, event.at_ms)
        .bind(4, std::string(to_string(event.kind)))
        .bind(5, event.message)
        .bind(6, event_to_json(event));
    insert.step();
}

void RunHistory::finish(std::int64_t run, const RunResult& result) {
    std::lock_guard lock(mutex_);
    Statement update(
        db_,
        "UPDATE runs SET finished_at = ?, status = ?, reason = ?, actions = ?, commands = ?, replans = ? "
        "WHERE id = ?");
    update.bind(1, now_iso())
        .bind(2, std::string(to_string(result.status)))
        .bind(3, result.reason)
        .bind(4, static_cast<std::int64_t>(result.actions_done))
        .bind(5, static_cast<std::int64_t>(result.commands_sent))
        .bind(6, static_cast<std::int64_t>(result.replans))
        .bind(7, run);
    update.step();
}

std::vector<RunRecord> RunHistory::list(int limit) const {
    std::lock_guard lock(mutex_);
    Statement select(db_,
                     (std::string("SELECT ") + RUN_COLUMNS + " FROM runs ORDER BY id DESC LIMIT ?").c_str());
    select.bind(1, static_cast<std::int64_t>(limit));
    std::vector<RunRecord> runs;
    while (select.step()) runs.push_back(read_run(select));
    return runs;
}

std::optional<RunRecord> RunHistory::find(std::int64_t run) const {
    std::lock_guard lock(mutex_);
    Statement select(db_, (std::string("SELECT ") + RUN_COLUMNS + " FROM runs WHERE id = ?").c_str());
    select.bind(1, run);
    if (!select.step()) return std::nullopt;
    return read_run(select);
}

std::vector<StoredEvent> RunHistory::events(std::int64_t run) const {
    std::lock_guard lock(mutex_);
    Statement select(db_, "SELECT seq, t_ms, kind, message, data FROM events WHERE run_id = ? ORDER BY seq");
    select.bind(1, run);
    std::vector<StoredEvent> events;
    while (select.step()) {
        events.push_back(
            {select.integer(0), select.integer(1), select.text(2), select.text(3), select.text(4)});
    }
    return events;
}

std::vector<StoredEvent> RunHistory::events_after(std::int64_t run, std::int64_t after, int limit) const {
    std::lock_guard lock(mutex_);
    Statement select(db_,
                     "SELECT seq, t_ms, kind, message, data FROM events WHERE run_id = ? AND seq > ? "
                     "ORDER BY seq LIMIT ?");
    select.bind(1, run).bind(2, after).bind(3, static_cast<std::int64_t>(limit));
    std::vector<StoredEvent> events;
    while (select.step()) {
        events.push_back(
            {select.integer(0), select.integer(1), select.text(2), select.text(3), select.text(4)});
    }
    return events;
}

void RunHistory::request_stop(std::int64_t run, const std::string& reason) {
    std::lock_guard lock(mutex_);
    Statement insert(db_,
                     "INSERT OR IGNORE INTO stop_requests(run_id, reason, requested_at) VALUES(?, ?, ?)");
    insert.bind(1, run).bind(2, reason).bind(3, now_iso());
    insert.step();
}

std::optional<std::string> RunHistory::stop_requested(std::int64_t run) const {
    std::lock_guard lock(mutex_);
    Statement select(db_, "SELECT reason FROM stop_requests WHERE run_id = ?");
    select.bind(1, run);
    if (!select.step()) return std::nullopt;
    return select.text(0);
}

StopRequestWatcher::StopRequestWatcher(std::string history_path, std::int64_t run,
                                       std::chrono::milliseconds interval,
                                       std::function<void(const std::string&)> on_request) {
    thread_ = std::thread(
        [this, path = std::move(history_path), run, interval, on_request = std::move(on_request)] {
            auto opened = RunHistory::open(path);
            if (!opened.ok()) return;  // the run records into it, so it opened before; nothing to watch
            const auto history = std::move(opened).value();
            std::unique_lock lock(mutex_);
            while (!done_) {
                lock.unlock();
                std::optional<std::string> reason;
                try {
                    reason = history->stop_requested(run);
                } catch (const std::exception&) {
                    // Busy or damaged for a moment: asked again at the next tick.
                }
                lock.lock();
                if (reason && !done_) {
                    lock.unlock();
                    on_request(*reason);
                    return;
                }
                wake_.wait_for(lock, interval, [this] { return done_; });
            }
        });
}

StopRequestWatcher::~StopRequestWatcher() {
    {
        std::lock_guard lock(mutex_);
        done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
}

}  // namespace optio::executor
