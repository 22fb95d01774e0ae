#pragma once
// A thin RAII layer over libpq: one connection, its results, transactions, and a small pool so
// HTTP threads and workers each use a connection of their own (a libpq connection must not be
// used by two threads at once). A store that cannot serve throws pg::Error, which the service
// answers as 503 with PostgreSQL's own message; a statement PostgreSQL rejects on a sound
// connection throws pg::QueryError, a fault in this server (500), not an outage to wait out.
#include <libpq-fe.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "server/service/job_manager.hpp"

namespace dambreak::pg {

struct Error : service::StoreUnavailable {
  using service::StoreUnavailable::StoreUnavailable;
};

// A syntax error, an unknown column, a violated constraint: retrying will not help.
struct QueryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Whether an SQLSTATE means the store cannot serve now (PostgreSQL, Appendix A): class 08
// (connection), 40 (rolled back: deadlock, serialisation; try again), 53 (insufficient
// resources: disk full, too many connections), 57 (operator intervention: shutdown, a cancelled
// statement) and 58 (system error).
bool store_unavailable_state(const std::string& sqlstate);

// A query parameter in PostgreSQL's text form; nullopt is SQL NULL.
using Param = std::optional<std::string>;

class Result {
 public:
  explicit Result(PGresult* r) : r_(r, PQclear) {}
  int rows() const { return PQntuples(r_.get()); }
  bool null(int row, int col) const { return PQgetisnull(r_.get(), row, col) != 0; }
  std::string text(int row, int col) const { return {PQgetvalue(r_.get(), row, col), static_cast<std::size_t>(PQgetlength(r_.get(), row, col))}; }
  double number(int row, int col) const;
  long integer(int row, int col) const;
  bool boolean(int row, int col) const { return text(row, col) == "t"; }
  int column(const char* name) const;  // throws for a name the query did not select

 private:
  std::unique_ptr<PGresult, void (*)(PGresult*)> r_;
};

class Connection {
 public:
  explicit Connection(const std::string& conninfo);  // throws pg::Error naming the cause
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;
  // One statement with $1.. parameters (or, without parameters, several separated by ';').
  // A connection found broken is reset once before the statement is sent.
  Result exec(const std::string& sql, const std::vector<Param>& params = {});
  // The notifications received so far (LISTEN), after reading what the socket holds.
  std::vector<std::pair<std::string, std::string>> notifications();  // channel, payload
  // Waits until the server sends something or `seconds` pass.
  void wait_readable(double seconds);
  PGconn* raw() { return c_.get(); }

 private:
  std::unique_ptr<PGconn, void (*)(PGconn*)> c_;
};

// BEGIN on construction, ROLLBACK on destruction unless commit() was called.
class Transaction {
 public:
  // isolation: e.g. "REPEATABLE READ", for reads that must see one snapshot; empty: the default.
  explicit Transaction(Connection& c, const std::string& isolation = "") : c_(c) { c_.exec(isolation.empty() ? "BEGIN" : "BEGIN ISOLATION LEVEL " + isolation); }
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  void commit() {
    c_.exec("COMMIT");
    done_ = true;
  }

 private:
  Connection& c_;
  bool done_ = false;
};

class Pool {
 public:
  Pool(std::string conninfo, std::size_t size) : conninfo_(std::move(conninfo)), size_(size) {}
  class Lease {
   public:
    Lease(Pool& pool, std::unique_ptr<Connection> c) : pool_(&pool), c_(std::move(c)) {}
    Lease(Lease&&) = default;
    ~Lease() {
      if (c_) pool_->give_back(std::move(c_));
    }
    Connection* operator->() { return c_.get(); }
    Connection& operator*() { return *c_; }

   private:
    Pool* pool_;
    std::unique_ptr<Connection> c_;
  };
  Lease acquire();  // waits while `size` connections are in use; connects lazily
  const std::string& conninfo() const { return conninfo_; }

 private:
  void give_back(std::unique_ptr<Connection> c);
  const std::string conninfo_;
  const std::size_t size_;
  std::mutex mutex_;
  std::condition_variable freed_;
  std::vector<std::unique_ptr<Connection>> idle_;
  std::size_t open_ = 0;
};

// A conninfo or URL with any password replaced by "***", for logs and messages.
std::string redacted(const std::string& conninfo);

}  // namespace dambreak::pg
