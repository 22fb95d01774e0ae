#pragma once
// One client connection of the HTTP server, and the cpp-httplib stream a thread reads one request
// from and writes its answer to. Between requests the connection waits in the connection room
// (connection_room.hpp), holding no thread.
#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <string>

namespace dambreak::service {

struct Connection {
  int fd = -1;
  std::string peer;  // the client's address, by which connections are counted
  int peer_port = 0;
  std::string unread;  // bytes received past the request just served (a pipelined next one)
  std::size_t served = 0;  // requests answered on it
};

// The address and port at the other end of a connected socket (false when it has none).
bool peer_of(int fd, std::string& ip, int& port);

class ConnectionStream final : public httplib::Stream {
 public:
  ConnectionStream(Connection& c, std::chrono::microseconds read_timeout, std::chrono::microseconds write_timeout);
  ~ConnectionStream() override;  // leaves what was received and not read in c.unread
  ConnectionStream(const ConnectionStream&) = delete;
  ConnectionStream& operator=(const ConnectionStream&) = delete;

  bool is_readable() const override;
  bool is_writable() const override;
  ssize_t read(char* ptr, std::size_t size) override;
  ssize_t write(const char* ptr, std::size_t size) override;
  void get_remote_ip_and_port(std::string& ip, int& port) const override;
  void get_local_ip_and_port(std::string& ip, int& port) const override;
  socket_t socket() const override { return c_.fd; }

 private:
  Connection& c_;
  const std::chrono::microseconds read_timeout_, write_timeout_;
  std::size_t unread_at_ = 0;  // c_.unread is consumed from here; the rest goes back when done
  char buffer_[4096];
  std::size_t buffer_at_ = 0, buffer_end_ = 0;
};

}  // namespace dambreak::service
