#include "server/service/connection.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace dambreak::service {

namespace {

bool wait_for(int fd, short events, std::chrono::microseconds timeout) {
  pollfd p{fd, events, 0};
  const int ms = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count());
  int r;
  do r = ::poll(&p, 1, ms);
  while (r < 0 && errno == EINTR);
  return r == 1 && (p.revents & (events | POLLHUP)) != 0;
}

void address_of(const sockaddr_storage& at, std::string& ip, int& port) {
  char text[INET6_ADDRSTRLEN] = "";
  if (at.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(at);
    ::inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (at.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(at);
    ::inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  ip = text;
}

}  // namespace

bool peer_of(int fd, std::string& ip, int& port) {
  sockaddr_storage at{};
  socklen_t size = sizeof at;
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&at), &size) != 0) return false;
  address_of(at, ip, port);
  return !ip.empty();
}

ConnectionStream::ConnectionStream(Connection& c, std::chrono::microseconds read_timeout, std::chrono::microseconds write_timeout)
    : c_(c), read_timeout_(read_timeout), write_timeout_(write_timeout) {}

ConnectionStream::~ConnectionStream() {
  std::string rest = c_.unread.substr(unread_at_);
  rest.append(buffer_ + buffer_at_, buffer_end_ - buffer_at_);
  c_.unread = std::move(rest);
}

bool ConnectionStream::is_readable() const {
  return unread_at_ < c_.unread.size() || buffer_at_ < buffer_end_ || wait_for(c_.fd, POLLIN, read_timeout_);
}

bool ConnectionStream::is_writable() const { return wait_for(c_.fd, POLLOUT, write_timeout_); }

ssize_t ConnectionStream::read(char* ptr, std::size_t size) {
  if (unread_at_ < c_.unread.size()) {  // the pipelined bytes first
    const std::size_t n = std::min(size, c_.unread.size() - unread_at_);
    std::memcpy(ptr, c_.unread.data() + unread_at_, n);
    unread_at_ += n;
    return static_cast<ssize_t>(n);
  }
  if (buffer_at_ == buffer_end_) {  // cpp-httplib reads a head a byte at a time: one recv a buffer
    if (!wait_for(c_.fd, POLLIN, read_timeout_)) return -1;
    ssize_t n;
    do n = ::recv(c_.fd, buffer_, sizeof buffer_, 0);
    while (n < 0 && errno == EINTR);
    if (n <= 0) return n;
    buffer_at_ = 0, buffer_end_ = static_cast<std::size_t>(n);
  }
  const std::size_t n = std::min(size, buffer_end_ - buffer_at_);
  std::memcpy(ptr, buffer_ + buffer_at_, n);
  buffer_at_ += n;
  return static_cast<ssize_t>(n);
}

ssize_t ConnectionStream::write(const char* ptr, std::size_t size) {
  if (!is_writable()) return -1;
  ssize_t n;
  do n = ::send(c_.fd, ptr, size, MSG_NOSIGNAL);
  while (n < 0 && errno == EINTR);
  return n;
}

void ConnectionStream::get_remote_ip_and_port(std::string& ip, int& port) const { ip = c_.peer, port = c_.peer_port; }

void ConnectionStream::get_local_ip_and_port(std::string& ip, int& port) const {
  sockaddr_storage at{};
  socklen_t size = sizeof at;
  if (::getsockname(c_.fd, reinterpret_cast<sockaddr*>(&at), &size) == 0) address_of(at, ip, port);
}

}  // namespace dambreak::service
