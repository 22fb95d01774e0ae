#include "server/service/http_server.hpp"

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <algorithm>
#include <chrono>

namespace dambreak::service {

namespace {
constexpr std::size_t kThreadsKeptIdle = 8;  // enough for a few clients polling without a thread start each
constexpr std::size_t kRequestsPerConnection = 100;  // then it is closed, as cpp-httplib's keep-alive count does
}

HttpServer::HttpServer(int max_threads, ConnectionLimits limits)
    : threads_(std::min(kThreadsKeptIdle, static_cast<std::size_t>(std::max(1, max_threads))), static_cast<std::size_t>(std::max(1, max_threads))),
      room_(limits, [this](Connection&& c) { threads_.enqueue([this, c = std::move(c)]() mutable { serve(std::move(c)); }); }) {
  // cpp-httplib's own pool only hands each accepted socket to the room: one thread is enough.
  new_task_queue = [] { return new ElasticThreadPool(1, 2); };
  set_keep_alive_timeout(std::chrono::duration_cast<std::chrono::seconds>(limits.keep_alive).count());
  set_keep_alive_max_count(kRequestsPerConnection);
  set_read_timeout(10);  // within a request whose head has arrived: its long body, on a thread
  // An answer goes out as its header and then its body: with Nagle's algorithm the body waited for
  // the client's delayed acknowledgement of the header, on every answer to a client polling over
  // one keep-alive connection (measured: docs/performance.md).
  set_tcp_nodelay(true);
}

HttpServer::~HttpServer() { stop(); }

int HttpServer::bind(const std::string& host, int port) {
  const int bound = port == 0 ? bind_to_any_port(host) : (bind_to_port(host, port) ? port : -1);
  // Debian's compiled cpp-httplib (0.11) listens with a backlog of 5, whatever the header's macro
  // says: eight clients connecting at once overflowed it (poll_slowdown_bench: 10 to 16 SYNs dropped
  // a run, /proc/net/netstat ListenOverflows), and each dropped client waited out TCP's one-second
  // retransmission. listen() again on the listening socket only deepens its queue (Linux caps it at
  // net.core.somaxconn).
  if (bound >= 0) ::listen(svr_sock_, SOMAXCONN);
  return bound;
}

void HttpServer::stop() {
  httplib::Server::stop();
  room_.stop();
  threads_.shutdown();
}

bool HttpServer::process_and_close_socket(socket_t sock) {
  const int on = 1;  // the accepted socket, unlike the listening one, may not carry it
  ::setsockopt(sock, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
  room_.admit(sock);
  return true;
}

void HttpServer::serve(Connection&& c) {
  bool keep = false;
  {
    ConnectionStream stream(c, std::chrono::seconds(read_timeout_sec_) + std::chrono::microseconds(read_timeout_usec_),
                            std::chrono::seconds(write_timeout_sec_) + std::chrono::microseconds(write_timeout_usec_));
    const bool last = ++c.served >= keep_alive_max_count_ || !is_running();
    bool closed_by_client = false;
    keep = process_request(stream, last, closed_by_client, nullptr) && !closed_by_client && !last;
  }  // the stream leaves in c what it received past this request
  if (keep && is_running())
    room_.wait(std::move(c));
  else
    room_.close(c);
}

}  // namespace dambreak::service
