#pragma once
// One SQLite connection and its statements, as the history uses them. Every
// failure becomes a HistoryError naming the database file and SQLite's own
// words, so a damaged or locked file is reported as that file's problem.
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/error.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace litbench {

// A history file that cannot be opened, read or written: the user's file to
// fix or move away, so an InputError (exit 2).
class HistoryError : public InputError {
public:
    using InputError::InputError;
};

class Statement {
public:
    Statement(sqlite3* db, const std::string& sql, const std::filesystem::path& file);
    Statement(Statement&& other) noexcept;
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    ~Statement();

    // 1-based, as SQLite counts parameters.
    Statement& bind(int index, const std::string& value);
    Statement& bind(int index, double value);
    Statement& bind(int index, std::int64_t value);
    // True while there is a row to read; false once done.
    bool step();
    void reset();

    double real(int column) const;
    std::int64_t integer(int column) const;
    std::string text(int column) const;

private:
    [[noreturn]] void fail(const char* doing) const;
    sqlite3* db_;
    sqlite3_stmt* statement_ = nullptr;
    std::filesystem::path file_;
};

class Database {
public:
    // Opens (creating it and its folder if absent) with a busy timeout, so
    // writers from other processes wait for each other instead of failing.
    explicit Database(const std::filesystem::path& file);
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database();

    void exec(const std::string& sql);
    Statement prepare(const std::string& sql) const;
    // The value of a one-row, one-column query (a PRAGMA).
    std::string scalar(const std::string& sql) const;
    std::int64_t last_insert_id() const;
    const std::filesystem::path& file() const { return file_; }

private:
    sqlite3* db_ = nullptr;
    std::filesystem::path file_;
};

// BEGIN IMMEDIATE: the write lock is taken at the start, so two writers never
// deadlock upgrading a read lock. Rolled back unless committed: a run that
// fails while it is being stored leaves nothing of itself behind.
class Transaction {
public:
    explicit Transaction(Database& db);
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    ~Transaction();
    void commit();

private:
    Database& db_;
    bool done_ = false;
};

}  // namespace litbench
