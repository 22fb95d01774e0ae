#pragma once
// How much of an HTTP/1.1 request has arrived, judged from the bytes received so far: the
// connection room (connection_room.hpp) hands a connection to a thread only once its request is
// whole, so that a client sending nothing, or a byte at a time, holds no thread.
#include <cstddef>
#include <string_view>

namespace dambreak::service {

enum class Arrival {
  Partial,   // the head, or a body of at most body_limit bytes, is still coming
  Complete,  // the head and its Content-Length body (when at most body_limit) are all here
  Head,      // the head is here; its body is longer than body_limit or chunked, and is read on a thread
};

// bytes: what the client has sent since its last request ended. A head longer than head_limit
// without its blank line counts as Complete, so that the parser answers it (431) rather than the
// room waiting for it to its deadline.
Arrival arrival(std::string_view bytes, std::size_t head_limit, std::size_t body_limit);

}  // namespace dambreak::service
