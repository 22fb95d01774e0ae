#pragma once
// Where the HTTP server's connections wait for their next request without holding a thread.
// cpp-httplib serves a connection on one thread from its first byte to its close, so a few hundred
// connections that sent nothing, or a byte a second, held every thread and locked the other
// clients out (issue 36). Here one thread watches every waiting connection with epoll and hands a
// connection to the server's threads only once its request has arrived whole; it closes those
// that miss a deadline, and refuses connections past a cap per client address and in all.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "server/service/connection.hpp"
#include "server/service/connection_limits.hpp"

namespace dambreak::service {

class ConnectionRoom {
 public:
  using Ready = std::function<void(Connection&&)>;  // a connection whose request has arrived
  ConnectionRoom(ConnectionLimits limits, Ready ready);  // std::system_error when epoll cannot be had
  ~ConnectionRoom();
  ConnectionRoom(const ConnectionRoom&) = delete;
  ConnectionRoom& operator=(const ConnectionRoom&) = delete;

  void admit(int fd);            // a connection just accepted: counted, or refused
  void wait(Connection&& c);     // one answered and kept alive, for its next request
  void close(Connection& c);     // one a thread has done with
  void stop();                   // closes every waiting connection; later ones are closed at once
  ConnectionCounts counts() const;
  const ConnectionLimits& limits() const { return limits_; }

 private:
  using Clock = std::chrono::steady_clock;
  struct Waiting {
    Connection c;
    Clock::time_point since, deadline;
    bool started = false;  // some of its request has arrived
  };

  void run();
  void on_readable(int fd, bool client_done);  // client_done: it shut its side, sending no more
  void expire(Clock::time_point now);
  void add_locked(Connection&& c, bool started, Clock::time_point now);
  void drop_locked(int fd, int status);  // closes a waiting one, answering status first when not 0
  void uncount_locked(const std::string& peer);

  const ConnectionLimits limits_;
  const Ready ready_;
  int epoll_ = -1, wake_ = -1;
  mutable std::mutex mutex_;
  std::unordered_map<int, Waiting> waiting_;
  std::unordered_map<std::string, std::size_t> per_peer_;
  ConnectionCounts counts_;
  bool stopping_ = false;
  std::vector<char> scratch_;  // the room thread's: what a waiting connection has sent so far
  std::thread thread_;
};

}  // namespace dambreak::service
