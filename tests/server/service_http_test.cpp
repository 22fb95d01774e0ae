// The HTTP layer: a burst of connections queued, silent connections that hold nobody up, the
// elastic pool behind them, token files, and the OpenAPI document of every route.
#include "service_suite.hpp"

namespace dambreak::test {
namespace {

INSTANTIATE_TEST_SUITE_P(Store, Service, ::testing::Values("files", "postgresql"), [](const auto& info) { return info.param; });

// The address of a server bound on 127.0.0.1:port, for the tests that open raw sockets.
sockaddr_in loopback(int port) {
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<std::uint16_t>(port));
  at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return at;
}

// A burst of new connections waits in the listen queue for the accept loop instead of being
// dropped: with cpp-httplib's backlog of 5 the kernel dropped the SYNs past it, and each of those
// clients waited out TCP's one-second retransmission (poll_slowdown_bench: 10 to 16 a run).
TEST(HttpServer, ABurstOfConnectionsIsQueuedNotDropped) {
  struct Unserved : service::HttpServer {  // bound and listening, never accepting
    Unserved() : HttpServer(2) {}
    ~Unserved() { ::close(svr_sock_); }
  } server;
  const int port = server.bind("127.0.0.1", 0);
  ASSERT_GT(port, 0);
  const sockaddr_in at = loopback(port);
  constexpr int kClients = 64;
  std::vector<pollfd> fds;
  for (int k = 0; k < kClients; ++k) {
    const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    ASSERT_GE(fd, 0);
    const int r = ::connect(fd, reinterpret_cast<const sockaddr*>(&at), sizeof at);
    ASSERT_TRUE(r == 0 || errno == EINPROGRESS) << std::strerror(errno);
    fds.push_back({fd, POLLOUT, 0});
  }
  // A handshake the queue takes completes at once. One whose SYN was dropped never does here: its
  // retries (after 1 and 3 s) find the queue still full, as nothing accepts. So the deadline only
  // bounds a failing run; a passing one returns at once.
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  int connected = 0;
  for (pollfd& p : fds) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    int error = -1;
    socklen_t size = sizeof error;
    if (::poll(&p, 1, static_cast<int>(std::max<long>(0, left.count()))) == 1 &&
        ::getsockopt(p.fd, SOL_SOCKET, SO_ERROR, &error, &size) == 0 && error == 0)
      ++connected;
    ::close(p.fd);
  }
  EXPECT_EQ(connected, kClients);
}

// Connections that send nothing no longer hold every thread: with cpp-httplib's fixed pool of 32,
// 40 of them kept GET /health waiting 4.7 s (the keep-alive timeout).
TEST(HttpServer, SilentConnectionsDoNotHoldTheOthersUp) {
  service::HttpServer server(256);
  server.Get("/ping", [](const httplib::Request&, httplib::Response& res) { res.set_content("pong", "text/plain"); });
  const int port = server.bind("127.0.0.1", 0);
  ASSERT_GT(port, 0);
  std::thread listener([&] { server.listen_after_bind(); });
  while (!server.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const sockaddr_in at = loopback(port);
  std::vector<int> silent;
  for (int k = 0; k < 64; ++k) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    EXPECT_EQ(::connect(fd, reinterpret_cast<const sockaddr*>(&at), sizeof at), 0) << std::strerror(errno);
    silent.push_back(fd);
  }
  // Time for the accept loop to hand each a thread. Were it too short, the ping could get a thread
  // first and pass without the point being made; it cannot make a good server fail.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  httplib::Client c("127.0.0.1", port);
  c.set_read_timeout(10);  // past the keep-alive timeout (5 s), after which a held thread is freed
  auto r = c.Get("/ping");
  EXPECT_TRUE(r && r->body == "pong");
  // Answered while every silent connection still held its thread: a pool too small answers only
  // once the server has closed one of them at its keep-alive timeout, which shows here as an end
  // of stream on that socket.
  int closed_by_server = 0;
  for (int fd : silent) {
    pollfd p{fd, POLLIN, 0};
    closed_by_server += ::poll(&p, 1, 0) == 1;
    ::close(fd);
  }
  EXPECT_EQ(closed_by_server, 0);
  server.stop();
  listener.join();
}

// The pool behind it: a thread started whenever a task finds none idle, up to its limit; the ones
// above its floor end after their linger without work; shutdown runs what is still queued.
TEST(ElasticThreadPool, GrowsToItsLimitShrinksToItsFloorAndDrainsOnShutdown) {
  service::ElasticThreadPool pool(2, 6, std::chrono::milliseconds(50));
  EXPECT_EQ(pool.threads(), 2u);
  std::mutex m;
  std::condition_variable cv;
  bool release = false;
  int started = 0, finished = 0;
  for (int k = 0; k < 10; ++k)
    pool.enqueue([&] {
      std::unique_lock lock(m);
      ++started;
      cv.notify_all();
      cv.wait(lock, [&] { return release; });
      ++finished;
    });
  {
    std::unique_lock lock(m);
    ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(5), [&] { return started == 6; }));
  }
  EXPECT_EQ(pool.threads(), 6u);  // the limit
  {
    std::lock_guard lock(m);
    EXPECT_EQ(started, 6);  // four wait in the queue
    release = true;
  }
  cv.notify_all();
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while ((pool.threads() > 2 || finished < 10) && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(pool.threads(), 2u);  // the floor
  EXPECT_EQ(finished, 10);
  pool.enqueue([] {});  // joins the threads that ended

  EXPECT_THROW(service::ElasticThreadPool(0, 4), std::invalid_argument);
  EXPECT_THROW(service::ElasticThreadPool(3, 2), std::invalid_argument);
  service::ElasticThreadPool one(1, 1);
  std::atomic<int> ran{0};
  for (int k = 0; k < 5; ++k) one.enqueue([&] { std::this_thread::sleep_for(std::chrono::milliseconds(5)), ++ran; });
  one.shutdown();
  EXPECT_EQ(ran.load(), 5);
}

TEST(BearerTokens, FilesAndLoopbackHosts) {
  const auto dir = fresh_dir("token-file");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tokens") << "# comment\n\n  first-token-0123456789  \nsecond-token-0123456789\n";
  const auto tokens = service::BearerTokens::from_file(dir / "tokens");
  EXPECT_EQ(tokens.size(), 2u);
  EXPECT_TRUE(tokens.accepts("Bearer first-token-0123456789"));
  EXPECT_TRUE(tokens.accepts("Bearer second-token-0123456789"));
  EXPECT_FALSE(tokens.accepts("Bearer # comment"));
  std::ofstream(dir / "empty") << "# nothing\n";
  EXPECT_THROW(service::BearerTokens::from_file(dir / "empty"), std::invalid_argument);
  EXPECT_THROW(service::BearerTokens::from_file(dir / "missing"), std::invalid_argument);
  EXPECT_THROW(service::BearerTokens({"short"}), std::invalid_argument);
  for (const char* host : {"127.0.0.1", "127.1.2.3", "localhost", "::1"}) EXPECT_TRUE(service::is_loopback_host(host)) << host;
  for (const char* host : {"0.0.0.0", "192.168.1.2", "::", "127.example.com", ""}) EXPECT_FALSE(service::is_loopback_host(host)) << host;
  std::filesystem::remove_all(dir);
}

TEST_P(Service, OpenApiDescribesEveryRoute) {
  TestServer server(store("openapi"));
  auto c = server.client();
  const std::string id = submit(c, small_paper_case(0.25));
  wait_for_job(c, id);
  const json doc = body_of(c.Get("/openapi.json"));
  EXPECT_EQ(doc["openapi"], "3.0.3");
  std::size_t operations = 0;
  for (const auto& [path, methods] : doc["paths"].items())
    for (const auto& [method, _] : methods.items()) {
      ++operations;
      if (method != "get") continue;
      // Every documented GET answers (not "no route"), with placeholders filled in.
      std::string url = std::regex_replace(path, std::regex(R"(\{id\})"), id);
      url = std::regex_replace(url, std::regex(R"(\{name\})"), "ritter");
      url = std::regex_replace(url, std::regex(R"(\{k\})"), "0");
      url = std::regex_replace(url, std::regex(R"(\{plot\})"), "energy");
      if (url == "/compare") url += "?a=" + id + "&b=" + id;
      auto r = c.Get(url.c_str());
      ASSERT_TRUE(r);
      EXPECT_TRUE(r->status == 200 || body_of(r)["title"] != "Not found") << url << " -> " << r->status;
    }
  EXPECT_EQ(operations, server.api().routes().size());
}

}  // namespace
}  // namespace dambreak::test
