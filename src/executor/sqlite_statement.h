// A prepared SQLite statement that finalizes itself, shared by the SQLite
// stores (the run history, the service's mission store). Errors throw
// std::runtime_error prefixed with the store's name; each store catches them
// at its boundary.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include <sqlite3.h>

namespace optio::executor {

class SqliteStatement {
public:
    SqliteStatement(sqlite3* db, const char* sql, const char* store = "run history")
        : db_(db), store_(store) {
        if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) {
            throw std::runtime_error(std::string(store_) + ": " + sqlite3_errmsg(db));
        }
    }
    ~SqliteStatement() { sqlite3_finalize(statement_); }
    SqliteStatement(const SqliteStatement&) = delete;
    SqliteStatement& operator=(const SqliteStatement&) = delete;
    SqliteStatement& bind(int index, const std::string& text) {
        sqlite3_bind_text(statement_, index, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
        return *this;
    }
    SqliteStatement& bind(int index, std::int64_t value) {
        sqlite3_bind_int64(statement_, index, value);
        return *this;
    }
    bool step() {
        const int rc = sqlite3_step(statement_);
        if (rc == SQLITE_ROW) return true;
        if (rc == SQLITE_DONE) return false;
        throw std::runtime_error(std::string(store_) + ": " + sqlite3_errmsg(db_));
    }
    [[nodiscard]] std::string text(int column) const {
        const auto* value = sqlite3_column_text(statement_, column);
        return value == nullptr ? std::string() : reinterpret_cast<const char*>(value);
    }
    [[nodiscard]] std::int64_t integer(int column) const { return sqlite3_column_int64(statement_, column); }

private:
    sqlite3* db_;
    const char* store_;
    sqlite3_stmt* statement_ = nullptr;
};

}  // namespace optio::executor
