// MissionStore: the service's durable state in SQLite, by default
// PROJECT/.optio/service.sqlite beside the run history. WAL journal, and one
// transaction per change, written before the change is acted on: a mission
// is stored before its acceptance is answered, and its state before a run
// starts or after it ends, so a kill -9 at any moment loses nothing accepted
// and never leaves a finished mission looking unfinished.
//
// Tables: missions(id, state, robot, record JSON), worlds(robot, facts JSON),
// estimates(use_case, ms), events(seq, at, kind, mission, robot, message),
// meta(key, value), occurrences(entry, at, state, mission): which occurrence
// of which schedule entry was created (in the same transaction as its
// mission) or skipped, so none is acted on twice.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/result.h"
#include "service/mission.h"

struct sqlite3;

namespace optio::service {

class MissionStore {
public:
    // Creates the file and its folder if needed. Errors: service.store-open.
    [[nodiscard]] static Result<std::unique_ptr<MissionStore>> open(const std::string& path);
    ~MissionStore();
    MissionStore(const MissionStore&) = delete;
    MissionStore& operator=(const MissionStore&) = delete;

    void save(const MissionRecord& mission);
    // Every stored mission, by id; damaged rows are skipped and listed in `damaged`.
    [[nodiscard]] std::vector<MissionRecord> missions(std::vector<std::string>* damaged = nullptr) const;
    [[nodiscard]] std::int64_t max_mission_id() const;

    void save_world(const std::string& robot, const std::vector<std::string>& facts);
    [[nodiscard]] std::map<std::string, std::vector<std::string>> worlds() const;

    void save_estimate(const std::string& use_case, std::int64_t ms);
    [[nodiscard]] std::map<std::string, std::int64_t> estimates() const;

    void append(const ServiceEvent& event);
    [[nodiscard]] std::vector<ServiceEvent> events(std::uint64_t after, std::size_t limit) const;
    [[nodiscard]] std::uint64_t last_sequence() const;

    // A schedule's occurrence, handled: `mission` and its occurrence in one transaction.
    struct StoredOccurrence {
        std::string entry;
        Time at = 0;
        std::string state;  // created, skipped
        std::int64_t mission = 0;
    };
    void save_scheduled(const MissionRecord& mission, Time at);  // entry: mission.schedule_entry
    void save_skipped(const std::string& entry, Time at);
    [[nodiscard]] std::vector<StoredOccurrence> occurrences() const;

    void set_meta(const std::string& key, const std::string& value);
    [[nodiscard]] std::string meta(const std::string& key) const;

    [[nodiscard]] const std::string& path() const { return path_; }

private:
    MissionStore(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
    void exec(const char* sql) const;
    sqlite3* db_;
    std::string path_;
};

}  // namespace optio::service
