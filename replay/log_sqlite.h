// Thin RAII wrappers over the SQLite C API for the match log: a connection, a prepared statement
// and one error type, so that every failure carries SQLite's message and the file's path.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

// SQLite's own types, declared rather than included: SQLite is a PRIVATE dependency of the
// replay module, so its header reaches only the .cpp files that use its API.
struct sqlite3;
struct sqlite3_stmt;

namespace vsss::replay::detail {

class SqliteError : public std::runtime_error {
 public:
  SqliteError(int code, const std::string& message) : std::runtime_error(message), code_(code) {}
  int code() const { return code_; }

 private:
  int code_;
};

class Database {
 public:
  Database() = default;
  // Throws SqliteError "<path>: <what SQLite said>".
  Database(const std::string& path, int flags);
  ~Database();
  Database(Database&& o) noexcept : db_(o.db_), path_(std::move(o.path_)) { o.db_ = nullptr; }
  Database& operator=(Database&& o) noexcept;
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  sqlite3* get() const { return db_; }
  const std::string& path() const { return path_; }
  void exec(const char* sql);
  void close();
  [[noreturn]] void fail(int code, std::string_view what) const;

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
};

class Statement {
 public:
  Statement() = default;
  Statement(const Database& db, const char* sql);
  ~Statement();
  Statement(Statement&& o) noexcept : db_(o.db_), stmt_(o.stmt_) { o.stmt_ = nullptr; }
  Statement& operator=(Statement&& o) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool valid() const { return stmt_ != nullptr; }
  // Resets and clears bindings, so a cached statement starts clean.
  void reset();
  void bind(int i, std::int64_t v);
  void bind(int i,
            double v);  // NaN becomes NULL (SQLite's rule): callers keep exact bits elsewhere
  void bind(int i, std::string_view text);
  void bind_blob(int i, const void* data, std::size_t size);
  void bind_null(int i);
  // True on a row, false when done; throws SqliteError on anything else (corruption included).
  bool step();
  void run() {
    step();
    reset();
  }

  bool is_null(int c) const;
  std::int64_t int64(int c) const;
  double real(int c) const;
  std::string text(int c) const;
  std::string_view blob(int c) const;

 private:
  const Database* db_ = nullptr;
  sqlite3_stmt* stmt_ = nullptr;
};

// A transaction-free read or write of one value: "PRAGMA x" and the like.
std::string query_text(const Database& db, const char* sql);

}  // namespace vsss::replay::detail
