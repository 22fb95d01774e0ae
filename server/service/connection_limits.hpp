#pragma once
// The HTTP server's caps and deadlines on connections, and its counts of them (for /metrics).
// Apart from connection_room.hpp so that the metrics need not include cpp-httplib.
#include <chrono>
#include <cstddef>
#include <cstdint>

namespace dambreak::service {

struct ConnectionLimits {
  std::size_t per_client = 256;  // connections open at once from one address; past it: 429
  std::size_t total = 4096;      // from all clients; past it the longest-idle one is closed, or 503
  std::chrono::milliseconds first_byte{2000};  // from the accept to a new connection's first byte
  std::chrono::milliseconds request{5000};     // from its first byte to its whole head (and small body)
  std::chrono::milliseconds keep_alive{5000};  // from an answer to the next request's first byte
  std::size_t head_limit = 16 * 1024;          // a longer head goes to the parser, which refuses it
  std::size_t body_limit = 64 * 1024;          // a body up to this waits here too; a longer one is read on a thread
};

struct ConnectionCounts {
  std::size_t open = 0;     // accepted and not yet closed, waiting or being served
  std::size_t waiting = 0;  // of which waiting for a request, holding no thread
  std::uint64_t refused_per_client = 0, refused_full = 0;  // refused at the accept, by cap
  std::uint64_t timed_out = 0;  // new or part-sent ones closed at a deadline
  std::uint64_t evicted = 0;    // idle ones closed to make room for a new connection
};

}  // namespace dambreak::service
