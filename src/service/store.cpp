#include "service/store.h"

#include <filesystem>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include "core/json_text.h"
#include "executor/sqlite_statement.h"
#include "service/mission_json.h"

namespace optio::service {

namespace {

class Statement : public executor::SqliteStatement {
public:
    Statement(sqlite3* db, const char* sql) : SqliteStatement(db, sql, "service store") {}
};

constexpr const char* SCHEMA = R"sql(
CREATE TABLE IF NOT EXISTS missions (id INTEGER PRIMARY KEY, state TEXT NOT NULL, robot TEXT NOT NULL,
                                     record TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS worlds (robot TEXT PRIMARY KEY, facts TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS estimates (use_case TEXT PRIMARY KEY, ms INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS events (seq INTEGER PRIMARY KEY, at INTEGER NOT NULL, kind TEXT NOT NULL,
                                   mission INTEGER NOT NULL, robot TEXT NOT NULL, message TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS occurrences (entry TEXT NOT NULL, at INTEGER NOT NULL, state TEXT NOT NULL,
                                        mission INTEGER NOT NULL, PRIMARY KEY (entry, at));
)sql";

}  // namespace

Result<std::unique_ptr<MissionStore>> MissionStore::open(const std::string& path) {
    const auto fail = [&](const std::string& why) {
        Diagnostic diagnostic;
        diagnostic.code = "service.store-open";
        diagnostic.span.file = path;
        diagnostic.message = "cannot open the service store '" + path + "': " + why;
        return Result<std::unique_ptr<MissionStore>>(diagnostic);
    };
    std::error_code error;
    const auto folder = std::filesystem::path(path).parent_path();
    if (!folder.empty()) std::filesystem::create_directories(folder, error);
    if (error) return fail(error.message());
    sqlite3* db = nullptr;
    if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) {
        const std::string why = db ? sqlite3_errmsg(db) : "out of memory";
        sqlite3_close(db);
        return fail(why);
    }
    std::unique_ptr<MissionStore> store(new MissionStore(db, path));
    try {
        sqlite3_busy_timeout(db, 5000);
        store->exec("PRAGMA journal_mode=WAL;");
        store->exec("PRAGMA synchronous=NORMAL;");
        store->exec(SCHEMA);
    } catch (const std::exception& e) {
        return fail(e.what());
    }
    return store;
}

MissionStore::~MissionStore() {
    sqlite3_close(db_);
}

void MissionStore::exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
        const std::string text = message ? message : "unknown error";
        sqlite3_free(message);
        throw std::runtime_error("service store: " + text);
    }
}

void MissionStore::save(const MissionRecord& mission) {
    Statement statement(db_,
                        "INSERT OR REPLACE INTO missions (id, state, robot, record) VALUES (?, ?, ?, ?)");
    statement.bind(1, mission.id)
        .bind(2, std::string(to_string(mission.state)))
        .bind(3, mission.robot)
        .bind(4, dump_json_text(to_json(mission)));
    statement.step();
}

std::vector<MissionRecord> MissionStore::missions(std::vector<std::string>* damaged) const {
    std::vector<MissionRecord> out;
    Statement statement(db_, "SELECT id, record FROM missions ORDER BY id");
    while (statement.step()) {
        const auto json = nlohmann::json::parse(statement.text(1), nullptr, false);
        auto record = json.is_discarded() ? Result<MissionRecord>(Diagnostic{}) : record_from_json(json);
        if (record.ok()) {
            out.push_back(std::move(record).value());
        } else if (damaged) {
            damaged->push_back("mission " + std::to_string(statement.integer(0)));
        }
    }
    return out;
}

std::int64_t MissionStore::max_mission_id() const {
    Statement statement(db_, "SELECT COALESCE(MAX(id), 0) FROM missions");
    return statement.step() ? statement.integer(0) : 0;
}

void MissionStore::save_world(const std::string& robot, const std::vector<std::string>& facts) {
    Statement statement(db_, "INSERT OR REPLACE INTO worlds (robot, facts) VALUES (?, ?)");
    statement.bind(1, robot).bind(2, dump_json_text(nlohmann::json(facts)));
    statement.step();
}

std::map<std::string, std::vector<std::string>> MissionStore::worlds() const {
    std::map<std::string, std::vector<std::string>> out;
    Statement statement(db_, "SELECT robot, facts FROM worlds");
    while (statement.step()) {
        const auto json = nlohmann::json::parse(statement.text(1), nullptr, false);
        if (!json.is_array()) continue;
        auto& facts = out[statement.text(0)];
        for (const auto& fact : json)
            if (fact.is_string()) facts.push_back(fact.get<std::string>());
    }
    return out;
}

void MissionStore::save_estimate(const std::string& use_case, std::int64_t ms) {
    Statement statement(db_, "INSERT OR REPLACE INTO estimates (use_case, ms) VALUES (?, ?)");
    statement.bind(1, use_case).bind(2, ms);
    statement.step();
}

std::map<std::string, std::int64_t> MissionStore::estimates() const {
    std::map<std::string, std::int64_t> out;
    Statement statement(db_, "SELECT use_case, ms FROM estimates");
    while (statement.step()) out[statement.text(0)] = statement.integer(1);
    return out;
}

void MissionStore::append(const ServiceEvent& event) {
    Statement statement(
        db_, "INSERT INTO events (seq, at, kind, mission, robot, message) VALUES (?, ?, ?, ?, ?, ?)");
    statement.bind(1, static_cast<std::int64_t>(event.sequence))
        .bind(2, event.at)
        .bind(3, event.kind)
        .bind(4, event.mission)
        .bind(5, event.robot)
        .bind(6, event.message);
    statement.step();
}

std::vector<ServiceEvent> MissionStore::events(std::uint64_t after, std::size_t limit) const {
    std::vector<ServiceEvent> out;
    Statement statement(
        db_, "SELECT seq, at, kind, mission, robot, message FROM events WHERE seq > ? ORDER BY seq LIMIT ?");
    statement.bind(1, static_cast<std::int64_t>(after)).bind(2, static_cast<std::int64_t>(limit));
    while (statement.step()) {
        out.push_back(ServiceEvent{static_cast<std::uint64_t>(statement.integer(0)), statement.integer(1),
                                   statement.text(2), statement.integer(3), statement.text(4),
                                   statement.text(5)});
    }
    return out;
}

std::uint64_t MissionStore::last_sequence() const {
    Statement statement(db_, "SELECT COALESCE(MAX(seq), 0) FROM events");
    return statement.step() ? static_cast<std::uint64_t>(statement.integer(0)) : 0;
}

void MissionStore::save_scheduled(const MissionRecord& mission, Time at) {
    exec("BEGIN IMMEDIATE;");
    try {
        save(mission);
        Statement statement(
            db_, "INSERT INTO occurrences (entry, at, state, mission) VALUES (?, ?, 'created', ?)");
        statement.bind(1, mission.schedule_entry).bind(2, at).bind(3, mission.id);
        statement.step();
        exec("COMMIT;");
    } catch (...) {
        exec("ROLLBACK;");
        throw;
    }
}

void MissionStore::save_skipped(const std::string& entry, Time at) {
    Statement statement(
        db_, "INSERT OR IGNORE INTO occurrences (entry, at, state, mission) VALUES (?, ?, 'skipped', 0)");
    statement.bind(1, entry).bind(2, at);
    statement.step();
}

std::vector<MissionStore::StoredOccurrence> MissionStore::occurrences() const {
    std::vector<StoredOccurrence> out;
    Statement statement(db_, "SELECT entry, at, state, mission FROM occurrences ORDER BY at, entry");
    while (statement.step())
        out.push_back({statement.text(0), statement.integer(1), statement.text(2), statement.integer(3)});
    return out;
}

void MissionStore::set_meta(const std::string& key, const std::string& value) {
    Statement statement(db_, "INSERT OR REPLACE INTO meta (key, value) VALUES (?, ?)");
    statement.bind(1, key).bind(2, value);
    statement.step();
}

std::string MissionStore::meta(const std::string& key) const {
    Statement statement(db_, "SELECT value FROM meta WHERE key = ?");
    statement.bind(1, key);
    return statement.step() ? statement.text(0) : std::string();
}

}  // namespace optio::service
