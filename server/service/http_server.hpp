#pragma once
// The HTTP server `dambreak serve` runs, shared with the tests and the request fuzzer so that they
// exercise the same one. A connection waits for each request in the connection room
// (connection_room.hpp), holding no thread, and takes one of the server's threads
// (elastic_thread_pool.hpp) only while its request is read, handled and answered. A listen backlog
// deep enough for a burst of new connections.
#include <httplib.h>

#include <string>

#include "server/service/connection_room.hpp"
#include "server/service/elastic_thread_pool.hpp"

namespace dambreak::service {

class HttpServer : public httplib::Server {
 public:
  // Up to max_threads requests handled at once (threads are started as requests need them).
  explicit HttpServer(int max_threads, ConnectionLimits limits = {});
  ~HttpServer() override;
  // Binds host:port (port 0: any free one) and returns the port, or -1 when it cannot be bound.
  int bind(const std::string& host, int port);
  // Stops listening, closes the waiting connections and waits for the requests being handled.
  // (It hides httplib::Server::stop, which would leave the waiting connections open.)
  void stop();
  ConnectionCounts connections() const { return room_.counts(); }

 private:
  bool process_and_close_socket(socket_t sock) override;  // an accepted connection: to the room
  void serve(Connection&& c);                              // one request of it, on a thread

  ElasticThreadPool threads_;
  ConnectionRoom room_;
};

}  // namespace dambreak::service
