#include "history/sqlite_database.hpp"

#include <sqlite3.h>

#include <utility>

#include <fmt/core.h>

namespace litbench {
namespace {

// Long enough for another run's whole transaction (well under a second) and a
// shard's beside it; a writer that waits longer than this has a stuck peer.
constexpr int busy_timeout_ms = 30000;

[[noreturn]] void throw_history_error(const std::filesystem::path& file, const char* doing, sqlite3* db) {
    const int code = db ? sqlite3_extended_errcode(db) : SQLITE_CANTOPEN;
    const std::string message = db ? sqlite3_errmsg(db) : "cannot open";
    const bool damaged = (code & 0xff) == SQLITE_NOTADB || (code & 0xff) == SQLITE_CORRUPT;
    throw HistoryError(fmt::format("{}: {} failed: {}{}", file.string(), doing, message,
                                   damaged ? " (the history is damaged: move it away and `litbench history import` the results folders "
                                             "to start a new one)"
                                           : ""));
}

}  // namespace

Statement::Statement(sqlite3* db, const std::string& sql, const std::filesystem::path& file) : db_(db), file_(file) {
    if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement_, nullptr) != SQLITE_OK) fail("preparing a query");
}

Statement::Statement(Statement&& other) noexcept
    : db_(other.db_), statement_(std::exchange(other.statement_, nullptr)), file_(std::move(other.file_)) {}

Statement::~Statement() { sqlite3_finalize(statement_); }

void Statement::fail(const char* doing) const { throw_history_error(file_, doing, db_); }

Statement& Statement::bind(int index, const std::string& value) {
    if (sqlite3_bind_text(statement_, index, value.c_str(), static_cast<int>(value.size()), SQLITE_TRANSIENT) != SQLITE_OK) fail("binding");
    return *this;
}

Statement& Statement::bind(int index, double value) {
    if (sqlite3_bind_double(statement_, index, value) != SQLITE_OK) fail("binding");
    return *this;
}

Statement& Statement::bind(int index, std::int64_t value) {
    if (sqlite3_bind_int64(statement_, index, value) != SQLITE_OK) fail("binding");
    return *this;
}

bool Statement::step() {
    const int code = sqlite3_step(statement_);
    if (code == SQLITE_ROW) return true;
    if (code == SQLITE_DONE) return false;
    fail("a query");
}

void Statement::reset() {
    sqlite3_reset(statement_);
    sqlite3_clear_bindings(statement_);
}

double Statement::real(int column) const { return sqlite3_column_double(statement_, column); }
std::int64_t Statement::integer(int column) const { return sqlite3_column_int64(statement_, column); }
std::string Statement::text(int column) const {
    const auto* text = sqlite3_column_text(statement_, column);
    return text ? reinterpret_cast<const char*>(text) : "";
}

Database::Database(const std::filesystem::path& file) : file_(file) {
    std::error_code ignored;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ignored);
    if (sqlite3_open_v2(file.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
        sqlite3* failed = std::exchange(db_, nullptr);
        const std::string message = failed ? sqlite3_errmsg(failed) : "out of memory";
        sqlite3_close(failed);
        throw HistoryError(fmt::format("{}: cannot open the history: {}", file.string(), message));
    }
    sqlite3_busy_timeout(db_, busy_timeout_ms);
}

Database::~Database() { sqlite3_close(db_); }

void Database::exec(const std::string& sql) {
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, nullptr) != SQLITE_OK) throw_history_error(file_, "writing", db_);
}

Statement Database::prepare(const std::string& sql) const { return Statement(db_, sql, file_); }

std::string Database::scalar(const std::string& sql) const {
    Statement query = prepare(sql);
    return query.step() ? query.text(0) : "";
}

std::int64_t Database::last_insert_id() const { return sqlite3_last_insert_rowid(db_); }

Transaction::Transaction(Database& db) : db_(db) { db_.exec("BEGIN IMMEDIATE"); }

Transaction::~Transaction() {
    if (done_) return;
    try {
        db_.exec("ROLLBACK");
    } catch (const HistoryError&) {
        // SQLite rolls back on its own after some errors; nothing is left to undo then.
    }
}

void Transaction::commit() {
    db_.exec("COMMIT");
    done_ = true;
}

}  // namespace litbench
