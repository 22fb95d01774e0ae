#pragma once
// The HTTP server `dambreak serve` runs, shared with the tests and the request fuzzer so that they
// exercise the same one: its threads (elastic_thread_pool.hpp), keep-alive and read timeouts, and a
// listen backlog deep enough for a burst of new connections.
#include <httplib.h>

#include <string>

namespace dambreak::service {

class HttpServer : public httplib::Server {
 public:
  // Up to max_threads connections served at once (threads are started as connections need them).
  explicit HttpServer(int max_threads);
  // Binds host:port (port 0: any free one) and returns the port, or -1 when it cannot be bound.
  int bind(const std::string& host, int port);
};

}  // namespace dambreak::service
