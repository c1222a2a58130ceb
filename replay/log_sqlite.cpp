#include "replay/log_sqlite.h"

#include <sqlite3.h>

#include <utility>

namespace vsss::replay::detail {

Database::Database(const std::string& path, int flags) : path_(path) {
  const int rc = sqlite3_open_v2(path.c_str(), &db_, flags, nullptr);
  if (rc != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close_v2(db_);
    db_ = nullptr;
    throw SqliteError(rc, path + ": " + msg);
  }
  sqlite3_extended_result_codes(db_, 0);
}

Database::~Database() {
  close();
}

Database& Database::operator=(Database&& o) noexcept {
  if (this != &o) {
    close();
    db_ = std::exchange(o.db_, nullptr);
    path_ = std::move(o.path_);
  }
  return *this;
}

void Database::close() {
  if (db_) sqlite3_close_v2(db_);
  db_ = nullptr;
}

void Database::exec(const char* sql) {
  char* err = nullptr;
  const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &err);
  if (rc != SQLITE_OK) {
    const std::string msg = err ? err : sqlite3_errstr(rc);
    sqlite3_free(err);
    throw SqliteError(rc, path_ + ": " + msg);
  }
}

void Database::fail(int code, std::string_view what) const {
  throw SqliteError(code, path_ + ": " + std::string(what) + ": " +
                              (db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(code)));
}

Statement::Statement(const Database& db, const char* sql) : db_(&db) {
  const int rc = sqlite3_prepare_v3(db.get(), sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt_, nullptr);
  if (rc != SQLITE_OK) db.fail(rc, "cannot prepare a statement");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::operator=(Statement&& o) noexcept {
  if (this != &o) {
    sqlite3_finalize(stmt_);
    db_ = o.db_;
    stmt_ = std::exchange(o.stmt_, nullptr);
  }
  return *this;
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

void Statement::bind(int i, std::int64_t v) {
  sqlite3_bind_int64(stmt_, i, v);
}

void Statement::bind(int i, double v) {
  sqlite3_bind_double(stmt_, i, v);
}

void Statement::bind(int i, std::string_view text) {
  sqlite3_bind_text(stmt_, i, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

void Statement::bind_blob(int i, const void* data, std::size_t size) {
  // An empty blob must still be a blob, not NULL: SQLite needs a non-null pointer for that.
  static const char kEmpty = 0;
  sqlite3_bind_blob64(stmt_, i, size ? data : &kEmpty, size, SQLITE_TRANSIENT);
}

void Statement::bind_null(int i) {
  sqlite3_bind_null(stmt_, i);
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  // The error stays readable until reset, so take the message first.
  const std::string msg = sqlite3_errmsg(db_->get());
  sqlite3_reset(stmt_);
  throw SqliteError(rc, db_->path() + ": " + msg);
}

bool Statement::is_null(int c) const {
  return sqlite3_column_type(stmt_, c) == SQLITE_NULL;
}
std::int64_t Statement::int64(int c) const {
  return sqlite3_column_int64(stmt_, c);
}
double Statement::real(int c) const {
  return sqlite3_column_double(stmt_, c);
}

std::string Statement::text(int c) const {
  const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(stmt_, c));
  const int n = sqlite3_column_bytes(stmt_, c);
  return p ? std::string(p, static_cast<std::size_t>(n)) : std::string();
}

std::string_view Statement::blob(int c) const {
  const auto* p = static_cast<const char*>(sqlite3_column_blob(stmt_, c));
  const int n = sqlite3_column_bytes(stmt_, c);
  return p ? std::string_view(p, static_cast<std::size_t>(n)) : std::string_view();
}

std::string query_text(const Database& db, const char* sql) {
  Statement s(db, sql);
  return s.step() ? s.text(0) : std::string();
}

}  // namespace vsss::replay::detail
