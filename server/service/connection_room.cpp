#include "server/service/connection_room.hpp"

#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "server/service/request_arrival.hpp"

namespace dambreak::service {

namespace {

constexpr auto kScanEvery = std::chrono::milliseconds(100);  // how late a deadline may be noticed

// A last answer on a connection that gets no thread: a problem+json (RFC 9457) and a close. The
// socket is left to the caller to close; what the client sent is read first, so that the close
// does not reset the connection before the client reads the answer.
void answer(int fd, int status, const std::string& title, const std::string& detail) {
  char sink[4096];
  while (::recv(fd, sink, sizeof sink, MSG_DONTWAIT) > 0) {
  }
  const std::string body = "{\"type\":\"about:blank\",\"title\":\"" + title + "\",\"status\":" + std::to_string(status) +
                           ",\"detail\":\"" + detail + "\"}";
  const std::string reason = status == 429 ? "Too Many Requests" : status == 503 ? "Service Unavailable" : "Request Timeout";
  const std::string text = "HTTP/1.1 " + std::to_string(status) + " " + reason +
                           "\r\nContent-Type: application/problem+json\r\nConnection: close\r\n" +
                           (status == 408 ? "" : "Retry-After: 1\r\n") + "Content-Length: " + std::to_string(body.size()) +
                           "\r\n\r\n" + body;
  (void)::send(fd, text.data(), text.size(), MSG_DONTWAIT | MSG_NOSIGNAL);  // a full buffer: the client gets only the close
  ::shutdown(fd, SHUT_WR);
}

void close_socket(int fd) {
  ::shutdown(fd, SHUT_RDWR);
  ::close(fd);
}

}  // namespace

ConnectionRoom::ConnectionRoom(ConnectionLimits limits, Ready ready)
    : limits_(limits), ready_(std::move(ready)), scratch_(limits.head_limit + 4 + limits.body_limit + 1) {
  epoll_ = ::epoll_create1(EPOLL_CLOEXEC);
  wake_ = ::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  if (epoll_ < 0 || wake_ < 0) {
    const int error = errno;
    if (epoll_ >= 0) ::close(epoll_);
    if (wake_ >= 0) ::close(wake_);
    throw std::system_error(error, std::generic_category(), "connection room: epoll or eventfd");
  }
  epoll_event e{};
  e.events = EPOLLIN;
  e.data.fd = wake_;
  ::epoll_ctl(epoll_, EPOLL_CTL_ADD, wake_, &e);
  thread_ = std::thread([this] { run(); });
}

ConnectionRoom::~ConnectionRoom() {
  stop();
  ::close(epoll_);
  ::close(wake_);
}

void ConnectionRoom::stop() {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  const std::uint64_t one = 1;
  (void)::write(wake_, &one, sizeof one);
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  for (auto& [fd, w] : waiting_) {
    close_socket(fd);
    uncount_locked(w.c.peer);
  }
  waiting_.clear();
}

void ConnectionRoom::admit(int fd) {
  Connection c;
  c.fd = fd;
  if (!peer_of(fd, c.peer, c.peer_port)) {  // gone already
    close_socket(fd);
    return;
  }
  std::lock_guard lock(mutex_);
  if (stopping_) {
    close_socket(fd);
    return;
  }
  std::size_t& from_peer = per_peer_[c.peer];
  if (from_peer >= limits_.per_client) {
    ++counts_.refused_per_client;
    answer(fd, 429, "Too many connections",
           "this address has " + std::to_string(from_peer) + " connections open, the most this server takes from one address");
    close_socket(fd);
    return;
  }
  if (counts_.open >= limits_.total) {  // make room: the connection idle longest goes first
    auto oldest = waiting_.end();
    for (auto it = waiting_.begin(); it != waiting_.end(); ++it)
      if (!it->second.started && (oldest == waiting_.end() || it->second.since < oldest->second.since)) oldest = it;
    if (oldest == waiting_.end()) {
      if (from_peer == 0) per_peer_.erase(c.peer);  // counted nothing
      ++counts_.refused_full;
      answer(fd, 503, "Server full", "the server has " + std::to_string(counts_.open) + " connections open, the most it takes");
      close_socket(fd);
      return;
    }
    ++counts_.evicted;
    drop_locked(oldest->first, 0);
  }
  ++from_peer;
  ++counts_.open;
  add_locked(std::move(c), false, Clock::now());
}

void ConnectionRoom::wait(Connection&& c) {
  std::unique_lock lock(mutex_);
  if (stopping_) {
    close_socket(c.fd);
    uncount_locked(c.peer);
    return;
  }
  if (arrival(c.unread, limits_.head_limit, limits_.body_limit) != Arrival::Partial) {  // a pipelined request, already whole
    lock.unlock();
    ready_(std::move(c));
    return;
  }
  const bool started = !c.unread.empty();
  add_locked(std::move(c), started, Clock::now());
}

void ConnectionRoom::close(Connection& c) {
  {
    std::lock_guard lock(mutex_);  // uncounted first: a client that sees the close finds it uncounted
    uncount_locked(c.peer);
  }
  close_socket(c.fd);
}

ConnectionCounts ConnectionRoom::counts() const {
  std::lock_guard lock(mutex_);
  ConnectionCounts out = counts_;
  out.waiting = waiting_.size();
  return out;
}

void ConnectionRoom::add_locked(Connection&& c, bool started, Clock::time_point now) {
  const int fd = c.fd;
  const auto wait_for = started ? limits_.request : c.served == 0 ? limits_.first_byte : limits_.keep_alive;
  waiting_[fd] = Waiting{std::move(c), now, now + wait_for, started};
  epoll_event e{};
  e.events = EPOLLIN | EPOLLRDHUP | EPOLLET;  // edge-triggered: bytes left unread do not wake it again
  e.data.fd = fd;
  if (::epoll_ctl(epoll_, EPOLL_CTL_ADD, fd, &e) != 0) drop_locked(fd, 0);
}

void ConnectionRoom::drop_locked(int fd, int status) {
  const auto it = waiting_.find(fd);
  if (it == waiting_.end()) return;
  if (status != 0) answer(fd, status, "Request too slow", "the request did not arrive whole in time");
  ::epoll_ctl(epoll_, EPOLL_CTL_DEL, fd, nullptr);
  close_socket(fd);
  uncount_locked(it->second.c.peer);
  waiting_.erase(it);
}

void ConnectionRoom::uncount_locked(const std::string& peer) {
  --counts_.open;
  if (const auto it = per_peer_.find(peer); it != per_peer_.end() && --it->second == 0) per_peer_.erase(it);
}

void ConnectionRoom::run() {
  std::vector<epoll_event> events(256);
  auto scanned = Clock::now();
  for (;;) {
    const int n = ::epoll_wait(epoll_, events.data(), static_cast<int>(events.size()), static_cast<int>(kScanEvery.count()));
    {
      std::lock_guard lock(mutex_);
      if (stopping_) return;
    }
    for (int k = 0; k < n; ++k)
      if (events[k].data.fd != wake_) on_readable(events[k].data.fd, (events[k].events & (EPOLLRDHUP | EPOLLHUP)) != 0);
    if (const auto now = Clock::now(); now - scanned >= kScanEvery) {
      expire(now);
      scanned = now;
    }
  }
}

void ConnectionRoom::on_readable(int fd, bool client_done) {
  std::unique_lock lock(mutex_);
  const auto it = waiting_.find(fd);
  if (it == waiting_.end()) return;
  Waiting& w = it->second;
  const std::size_t kept = std::min(w.c.unread.size(), scratch_.size());
  std::memcpy(scratch_.data(), w.c.unread.data(), kept);
  const ssize_t got = ::recv(fd, scratch_.data() + kept, scratch_.size() - kept, MSG_PEEK | MSG_DONTWAIT);
  if (got == 0 || (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {  // closed by the client
    drop_locked(fd, 0);
    return;
  }
  const std::size_t have = kept + static_cast<std::size_t>(std::max<ssize_t>(got, 0));
  if (have == 0) return;
  if (!w.started) w.started = true, w.deadline = Clock::now() + limits_.request;
  // A client that has shut its side sends no more: what it sent goes to the parser now (a 400 for
  // a part of a request), not to wait for the deadline.
  if (!client_done && arrival(std::string_view(scratch_.data(), have), limits_.head_limit, limits_.body_limit) == Arrival::Partial) return;
  ::epoll_ctl(epoll_, EPOLL_CTL_DEL, fd, nullptr);
  Connection c = std::move(w.c);
  waiting_.erase(it);
  lock.unlock();
  ready_(std::move(c));
}

void ConnectionRoom::expire(Clock::time_point now) {
  std::lock_guard lock(mutex_);
  struct Late {
    int fd;
    bool started, kept_alive;
  };
  std::vector<Late> late;
  for (const auto& [fd, w] : waiting_)
    if (now >= w.deadline) late.push_back({fd, w.started, w.c.served > 0});
  for (const Late& l : late) {
    counts_.timed_out += l.started || !l.kept_alive;  // an idle keep-alive ending is no fault
    drop_locked(l.fd, l.started ? 408 : 0);  // a silent one is just closed, as an idle keep-alive is
  }
}

}  // namespace dambreak::service
