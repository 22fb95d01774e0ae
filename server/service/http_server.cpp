#include "server/service/http_server.hpp"

#include <sys/socket.h>

#include <algorithm>

#include "server/service/elastic_thread_pool.hpp"

namespace dambreak::service {

namespace {
constexpr std::size_t kThreadsKeptIdle = 8;  // enough for a few clients polling without a thread start each
}

HttpServer::HttpServer(int max_threads) {
  new_task_queue = [n = static_cast<std::size_t>(max_threads)] { return new ElasticThreadPool(std::min(kThreadsKeptIdle, n), n); };
  set_keep_alive_timeout(5);
  set_read_timeout(10);
  // An answer goes out as its header and then its body: with Nagle's algorithm the body waited for
  // the client's delayed acknowledgement of the header, on every answer to a client polling over
  // one keep-alive connection (measured: docs/performance.md).
  set_tcp_nodelay(true);
}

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

}  // namespace dambreak::service
