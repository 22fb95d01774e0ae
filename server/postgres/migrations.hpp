#pragma once
// The shared store's schema, created and upgraded on start by numbered migrations that each
// run once, in order, inside a transaction, under an advisory lock so that servers starting
// together do not race. A database newer than this server's code is refused, not downgraded.
#include <string>
#include <vector>

#include "server/postgres/connection.hpp"

namespace dambreak::pg {

struct Migration {
  int version;
  std::string description;
  std::string sql;
};

const std::vector<Migration>& migrations();  // in version order

// Applies the missing migrations up to `target` (all by default); returns the schema version.
// Throws pg::Error for a database whose version this code does not know.
int migrate(Connection& c, int target = -1);

}  // namespace dambreak::pg
