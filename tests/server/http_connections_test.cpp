// The HTTP server's connections: a request waits for a thread only once it has arrived whole;
// the caps per client and in all, the deadlines for the first byte and for the whole head, and
// keep-alive, pipelining and long bodies still served as before.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "server/service/http_server.hpp"
#include "server/service/request_arrival.hpp"

namespace dambreak::test {
namespace {

using namespace std::chrono_literals;
using service::Arrival;
using service::arrival;

TEST(RequestArrival, WaitsForTheBlankLineAndASmallBody) {
  EXPECT_EQ(arrival("", 1024, 100), Arrival::Partial);
  EXPECT_EQ(arrival("GET /health HTTP/1.1\r\nHost: a\r\n", 1024, 100), Arrival::Partial);
  EXPECT_EQ(arrival("GET /health HTTP/1.1\r\nHost: a\r\n\r\n", 1024, 100), Arrival::Complete);
  const std::string post = "POST /jobs HTTP/1.1\r\ncontent-LENGTH:  5 \r\n\r\n";
  EXPECT_EQ(arrival(post + "{\"a\"", 1024, 100), Arrival::Partial);
  EXPECT_EQ(arrival(post + "{\"a\"}", 1024, 100), Arrival::Complete);
  EXPECT_EQ(arrival(post + "{\"a\"}GET /next", 1024, 100), Arrival::Complete);  // a pipelined one behind it
  EXPECT_EQ(arrival("POST /jobs HTTP/1.1\r\nContent-Length: 101\r\n\r\n", 1024, 100), Arrival::Head);  // read on a thread
  EXPECT_EQ(arrival("POST /jobs HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n5\r\n", 1024, 100), Arrival::Head);
  EXPECT_EQ(arrival("POST /jobs HTTP/1.1\r\nContent-Length: five\r\n\r\n", 1024, 100), Arrival::Complete);  // for the parser's 400
  EXPECT_EQ(arrival(std::string(1025, 'a'), 1024, 100), Arrival::Complete);  // for the parser's 431
}

sockaddr_in loopback(int port, const char* address = "127.0.0.1") {
  sockaddr_in at{};
  at.sin_family = AF_INET;
  at.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, address, &at.sin_addr);
  return at;
}

// A raw client socket, from `source` (another loopback address stands for another client).
int connect_to(int port, const char* source = "127.0.0.1") {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  const sockaddr_in from = loopback(0, source), to = loopback(port);
  EXPECT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&from), sizeof from), 0) << std::strerror(errno);
  EXPECT_EQ(::connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof to), 0) << std::strerror(errno);
  return fd;
}

void send_all(int fd, const std::string& text) {
  ASSERT_EQ(::send(fd, text.data(), text.size(), MSG_NOSIGNAL), static_cast<ssize_t>(text.size()));
}

// What the server sends until it closes the connection or falls silent for `quiet`.
std::string read_until_quiet(int fd, std::chrono::milliseconds quiet = 2000ms) {
  std::string got;
  char buf[4096];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(quiet.count())) != 1) return got;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return got;
    got.append(buf, static_cast<std::size_t>(n));
  }
}

// Whether the server closes the connection within `within` (what it sends before is read and dropped).
bool closed_by_server(int fd, std::chrono::milliseconds within) {
  const auto until = std::chrono::steady_clock::now() + within;
  char buf[512];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&p, 1, static_cast<int>(left.count())) != 1) return false;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return true;
  }
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class Front : public ::testing::Test {
 protected:
  void start(service::ConnectionLimits limits) {
    server_ = std::make_unique<service::HttpServer>(8, limits);
    server_->Get("/ping", [](const httplib::Request&, httplib::Response& res) { res.set_content("pong", "text/plain"); });
    server_->Post("/echo", [](const httplib::Request& req, httplib::Response& res) { res.set_content(std::to_string(req.body.size()), "text/plain"); });
    port_ = server_->bind("127.0.0.1", 0);
    ASSERT_GT(port_, 0);
    listener_ = std::thread([this] { server_->listen_after_bind(); });
    while (!server_->is_running()) std::this_thread::sleep_for(1ms);
  }
  void TearDown() override {
    if (server_) server_->stop();
    if (listener_.joinable()) listener_.join();
  }
  std::unique_ptr<service::HttpServer> server_;
  int port_ = 0;
  std::thread listener_;
};

const std::string kPing = "GET /ping HTTP/1.1\r\nHost: t\r\n\r\n";

TEST_F(Front, KeepAliveAndPipelinedRequestsAreAllAnswered) {
  start({});
  const int fd = connect_to(port_);
  send_all(fd, kPing);
  EXPECT_EQ(count(read_until_quiet(fd, 300ms), "pong"), 1u);
  send_all(fd, kPing + kPing + kPing);  // three at once: the two behind the first wait in the stream's buffer
  EXPECT_EQ(count(read_until_quiet(fd, 300ms), "pong"), 3u);
  send_all(fd, "GET /ping HTTP/1.1\r\nHost: t\r\nConnection: close\r\n\r\n");
  const std::string last = read_until_quiet(fd);
  EXPECT_EQ(count(last, "pong"), 1u);
  EXPECT_NE(last.find("Connection: close"), std::string::npos) << last;
  ::close(fd);
  EXPECT_EQ(server_->connections().open, 0u);
}

TEST_F(Front, BodiesLongerThanTheRoomWaitsForAreReadOnAThread) {
  start({});
  httplib::Client c("127.0.0.1", port_);
  for (const std::size_t size : {std::size_t{0}, std::size_t{1000}, std::size_t{64 * 1024}, std::size_t{1 << 20}}) {
    auto r = c.Post("/echo", std::string(size, 'x'), "text/plain");
    ASSERT_TRUE(r) << size;
    EXPECT_EQ(r->body, std::to_string(size));
  }
  // Chunked: its length is not known from the head.
  const int fd = connect_to(port_);
  send_all(fd, "POST /echo HTTP/1.1\r\nHost: t\r\nTransfer-Encoding: chunked\r\nConnection: close\r\n\r\n3\r\nabc\r\n2\r\nde\r\n0\r\n\r\n");
  const std::string answer = read_until_quiet(fd);
  EXPECT_NE(answer.find("\r\n\r\n5"), std::string::npos) << answer;
  ::close(fd);
}

TEST_F(Front, ConnectionsPastTheCapOfOneAddressAreRefusedWith429) {
  service::ConnectionLimits limits;
  limits.per_client = 4;
  start(limits);
  std::vector<int> held;
  for (int k = 0; k < 4; ++k) held.push_back(connect_to(port_));
  std::this_thread::sleep_for(100ms);  // admitted, in the order opened
  const int fifth = connect_to(port_);
  const std::string refused = read_until_quiet(fifth);
  EXPECT_EQ(refused.rfind("HTTP/1.1 429 ", 0), 0u) << refused;
  EXPECT_NE(refused.find("application/problem+json"), std::string::npos);
  EXPECT_NE(refused.find("Retry-After: 1"), std::string::npos);
  ::close(fifth);
  // Another address is counted apart, and an admitted connection is served.
  const int other = connect_to(port_, "127.0.0.2");
  send_all(other, kPing);
  EXPECT_EQ(count(read_until_quiet(other, 300ms), "pong"), 1u);
  ::close(other);
  send_all(held[0], kPing);
  EXPECT_EQ(count(read_until_quiet(held[0], 300ms), "pong"), 1u);
  for (int fd : held) ::close(fd);
  EXPECT_EQ(server_->connections().refused_per_client, 1u);
}

TEST_F(Front, SilentAndTricklingConnectionsAreClosedAtTheirDeadlines) {
  service::ConnectionLimits limits;
  limits.first_byte = 200ms, limits.request = 400ms, limits.keep_alive = 300ms;
  start(limits);
  const auto t0 = std::chrono::steady_clock::now();
  const int silent = connect_to(port_);
  EXPECT_TRUE(closed_by_server(silent, 2000ms));
  const auto closed_after = std::chrono::steady_clock::now() - t0;
  EXPECT_GE(closed_after, 200ms);
  EXPECT_LT(closed_after, 1000ms);
  ::close(silent);

  const int trickling = connect_to(port_);
  std::string answer;
  for (char ch : kPing) {  // a byte every 50 ms: 31 bytes, past the 400 ms deadline
    if (::send(trickling, &ch, 1, MSG_NOSIGNAL) != 1) break;
    pollfd p{trickling, POLLIN, 0};
    if (::poll(&p, 1, 50) == 1) break;
  }
  answer = read_until_quiet(trickling);
  EXPECT_EQ(answer.rfind("HTTP/1.1 408 ", 0), 0u) << answer;
  ::close(trickling);

  const int kept = connect_to(port_);  // answered, then idle past the keep-alive deadline
  send_all(kept, kPing);
  EXPECT_TRUE(closed_by_server(kept, 2000ms));
  ::close(kept);
  EXPECT_EQ(server_->connections().timed_out, 2u);  // the silent and the trickling one; a keep-alive ending is no fault
}

// A client that sends part of a request and shuts its side is answered at once, not at the
// deadline: it will send nothing more.
TEST_F(Front, APartRequestFromAClientThatIsDoneIsAnsweredAtOnce) {
  start({});
  const int fd = connect_to(port_);
  send_all(fd, "GET /ping HTTP/1.1\r\nHost: t\r\n");  // no blank line
  ::shutdown(fd, SHUT_WR);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_TRUE(closed_by_server(fd, 3000ms));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1000ms);  // the request deadline is 5 s
  ::close(fd);
  const int whole = connect_to(port_);  // a whole one, then shut: answered
  send_all(whole, kPing);
  ::shutdown(whole, SHUT_WR);
  EXPECT_EQ(count(read_until_quiet(whole), "pong"), 1u);
  ::close(whole);
}

TEST_F(Front, AFullServerClosesTheLongestIdleConnectionForANewOne) {
  service::ConnectionLimits limits;
  limits.total = 3;
  start(limits);
  std::vector<int> idle;
  for (int k = 0; k < 3; ++k) {
    idle.push_back(connect_to(port_));
    std::this_thread::sleep_for(30ms);
  }
  const int fresh = connect_to(port_, "127.0.0.2");
  EXPECT_TRUE(closed_by_server(idle[0], 1000ms));  // the oldest idle one made room
  send_all(fresh, kPing);
  EXPECT_EQ(count(read_until_quiet(fresh, 300ms), "pong"), 1u);
  EXPECT_EQ(server_->connections().evicted, 1u);
  for (int fd : idle) ::close(fd);
  ::close(fresh);
}

}  // namespace
}  // namespace dambreak::test
