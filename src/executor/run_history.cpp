#include "executor/run_history.h"

#include <cerrno>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <stdexcept>

#include <sqlite3.h>
#include <unistd.h>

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
    "trace_file, pid, optio_version, (SELECT COUNT(*) FROM events WHERE run_id = runs.id)";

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
    try {
        sqlite3_busy_timeout(db, 5000);
        history->exec("PRAGMA journal_mode=WAL");
        history->exec("PRAGMA synchronous=NORMAL");
        history->exec(
            "CREATE TABLE IF NOT EXISTS runs(id INTEGER PRIMARY KEY AUTOINCREMENT, use_case TEXT, problem "
            "TEXT, "
            "robot TEXT, planner TEXT, started_at TEXT, finished_at TEXT, status TEXT, reason TEXT, "
            "actions INTEGER DEFAULT 0, commands INTEGER DEFAULT 0, replans INTEGER DEFAULT 0, trace_file "
            "TEXT, "
            "pid INTEGER, optio_version TEXT)");
        history->exec(
            "CREATE TABLE IF NOT EXISTS events(run_id INTEGER NOT NULL REFERENCES runs(id), seq INTEGER NOT "
            "NULL, "
            "t_ms INTEGER, kind TEXT, message TEXT, data TEXT, PRIMARY KEY(run_id, seq))");
    } catch (const std::exception& failure) {
        diagnostics.error("executor.history-open", SourceSpan{path, 0, 0},
                          "cannot use '" + path + "' as a run history: " + failure.what());
        return diagnostics;
    }
    return history;
}

RunHistory::~RunHistory() {
    sqlite3_close(db_);
}

void RunHistory::exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
        std::string text = message ? message : "unknown error";
        sqlite3_free(message);
        throw std::runtime_error(text);
    }
}

std::int64_t RunHistory::begin(const RunRecord& run) {
    Statement insert(
        db_,
        "INSERT INTO runs(use_case, problem, robot, planner, started_at, status, trace_file, pid, "
        "optio_version) VALUES(?, ?, ?, ?, ?, 'running', ?, ?, ?)");
    insert.bind(1, run.use_case)
        .bind(2, run.problem)
        .bind(3, run.robot)
        .bind(4, run.planner)
        .bind(5, run.started_at.empty() ? now_iso() : run.started_at)
        .bind(6, run.trace_file)
        .bind(7, run.pid != 0 ? run.pid : static_cast<std::int64_t>(::getpid()))
        .bind(8, run.optio_version);
    insert.step();
    return sqlite3_last_insert_rowid(db_);
}

void RunHistory::record(std::int64_t run, const RunEvent& event) {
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
    Statement select(db_,
                     (std::string("SELECT ") + RUN_COLUMNS + " FROM runs ORDER BY id DESC LIMIT ?").c_str());
    select.bind(1, static_cast<std::int64_t>(limit));
    std::vector<RunRecord> runs;
    while (select.step()) runs.push_back(read_run(select));
    return runs;
}

std::optional<RunRecord> RunHistory::find(std::int64_t run) const {
    Statement select(db_, (std::string("SELECT ") + RUN_COLUMNS + " FROM runs WHERE id = ?").c_str());
    select.bind(1, run);
    if (!select.step()) return std::nullopt;
    return read_run(select);
}

std::vector<StoredEvent> RunHistory::events(std::int64_t run) const {
    Statement select(db_, "SELECT seq, t_ms, kind, message, data FROM events WHERE run_id = ? ORDER BY seq");
    select.bind(1, run);
    std::vector<StoredEvent> events;
    while (select.step()) {
        events.push_back(
            {select.integer(0), select.integer(1), select.text(2), select.text(3), select.text(4)});
    }
    return events;
}

}  // namespace optio::executor
