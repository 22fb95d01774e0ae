// libFuzzer target on the whole request path: arbitrary bytes are written, as they are, to a
// connection of the real server in this process (cpp-httplib's request parser, the token check,
// the route table and every handler, over loopback), then the write side is closed and the
// answer read to its end. Nothing may crash, trip a sanitizer, hang (no answer within 5 s) or
// answer 500: every refusal is a 4xx, or 503 when the queue or the memory budget is full.
//
// The server holds one finished job (job-000001, run before fuzzing with every output) so the
// result, frame, picture, plot and comparison routes have something to serve; it runs no
// worker while fuzzing, so accepted cases stay queued instead of simulating. An input whose
// first byte is odd goes to a second server that asks for a bearer token.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <spdlog/sinks/null_sink.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "server/service/http_api.hpp"
#include "server/service/http_server.hpp"
#include "server/service/local_job_manager.hpp"

namespace {

using namespace dambreak;

struct Server {
  Server(const std::filesystem::path& dir, service::BearerTokens tokens)
      : log(std::make_shared<spdlog::logger>("fuzz", std::make_shared<spdlog::sinks::null_sink_mt>())),
        store(dir, log),
        jobs(store, log, service::Admission{16, 2e9}, 0),
        study_store(dir, log),
        studies(jobs, study_store, log),
        // A fixed throughput: the study's calibration runs the engine for a moment, seconds in this
        // instrumented build (the first find of the study route); the request path is what is fuzzed.
        api(jobs, studies, limits(), log, std::move(tokens), [](const nlohmann::json&) { return orchestration::Throughput{5e6, 5000, 0.05}; }) {
    api.install(http);
    port = http.bind("127.0.0.1", 0);
    thread = std::thread([this] { http.listen_after_bind(); });
    while (!http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  static service::ServiceLimits limits() {
    service::ServiceLimits l;
    l.max_particles = 20000, l.http_nice = 0;
    return l;
  }
  service::Logger log;
  service::JobStore store;
  service::LocalJobManager jobs;
  service::FileStudyStore study_store;
  service::StudyManager studies;
  service::HttpApi api;
  service::HttpServer http{8};
  int port = 0;
  std::thread thread;
};

// One small job run to the end with every output, left in the store for the fuzzed servers.
void run_one_job(const std::filesystem::path& dir) {
  auto log = std::make_shared<spdlog::logger>("setup", std::make_shared<spdlog::sinks::null_sink_mt>());
  service::JobStore store(dir, log);
  service::LocalJobManager jobs(store, log, service::Admission{}, 1, 0.05);
  nlohmann::json c = api::preset("paper-obstacle-solid");
  api::set_by_dotted_path(c, "resolution.dx", 0.02);
  api::set_by_dotted_path(c, "time.end", 0.1);
  api::set_by_dotted_path(c, "outputs.frames.times", {0.05, 0.1});
  api::set_by_dotted_path(c, "outputs.gauges", {{"x", {0.2, 0.4}}, {"every", 0.01}});
  api::set_by_dotted_path(c, "outputs.probes", {{"points", {{{"x", 0.1}, {"y", 0.05}}}}, {"every", 0.01}});
  auto job = jobs.submit(service::accept_case(c));
  while (!service::is_terminal(job->record().status)) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  jobs.shutdown();
}

struct Harness {
  Harness() : dir(std::filesystem::temp_directory_path() / ("dambreak-http-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir);
    run_one_job(dir / "open");
    std::filesystem::copy(dir / "open", dir / "guarded", std::filesystem::copy_options::recursive);
    open = std::make_unique<Server>(dir / "open", service::BearerTokens{});
    guarded = std::make_unique<Server>(dir / "guarded", service::BearerTokens({"fuzz-token-0123456789"}));
  }
  std::filesystem::path dir;
  std::unique_ptr<Server> open, guarded;
};

Harness* harness = nullptr;  // built once by LLVMFuzzerInitialize; libFuzzer owns the process

[[noreturn]] void fail(const char* why, const std::string& answer = "") {
  std::fprintf(stderr, "http_request_fuzz: %s\n%.2000s\n", why, answer.c_str());
  __builtin_trap();
}

void remove_folder() {
  if (harness) std::filesystem::remove_all(harness->dir);
}

// A fresh connection to the server. Each closed one holds its address pair in TIME_WAIT for a
// minute, and thousands a second would use up one source address's ports: the source walks
// through 4096 addresses of 127.0.0.0/8. A refused attempt is retried from the next source
// (seen once in a replay of two inputs); only five refusals in a row fail the run.
int connect_to(int port) {
  static unsigned next_source = 0;  // the fuzz target's own state; libFuzzer runs it on one thread
  int error = 0;
  for (int attempt = 0; attempt < 5; ++attempt) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0) fail("no socket");
    const unsigned k = next_source++ % 4096;
    sockaddr_in source{};
    source.sin_family = AF_INET;
    source.sin_addr.s_addr = htonl((127u << 24) | ((1 + k / 256) << 16) | ((k % 256) << 8) | 1u);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (bind(fd, reinterpret_cast<sockaddr*>(&source), sizeof source) == 0 &&
        connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0)
      return fd;
    error = errno;
    close(fd);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  fail((std::string("cannot connect to the server: ") + std::strerror(error)).c_str());
}

// Sends the bytes on a fresh connection, closes the write side, returns everything answered.
std::string exchange(int port, const std::uint8_t* data, std::size_t size) {
  const int fd = connect_to(port);
  timeval timeout{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
  for (std::size_t sent = 0; sent < size;) {
    const ssize_t n = send(fd, data + sent, size - sent, MSG_NOSIGNAL);
    if (n <= 0) break;  // the server may answer (413, 400) and close before reading everything
    sent += static_cast<std::size_t>(n);
  }
  shutdown(fd, SHUT_WR);
  std::string answer;
  char buf[65536];
  for (;;) {
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) fail("no end of answer within 5 s", answer);
      break;  // reset by the server: it gave up on the bytes
    }
    answer.append(buf, static_cast<std::size_t>(n));
  }
  close(fd);
  return answer;
}

// Walks the answers on the connection (keep-alive and pipelining may carry several): each must be
// a status line and headers, none a 500.
void check_statuses(const std::string& answer) {
  std::size_t at = 0;
  while (at < answer.size()) {
    if (answer.compare(at, 9, "HTTP/1.1 ") != 0) fail("not an HTTP answer", answer.substr(at));
    if (answer.compare(at + 9, 3, "500") == 0) fail("answered 500", answer.substr(at));
    const std::size_t head_end = answer.find("\r\n\r\n", at);
    if (head_end == std::string::npos) fail("answer without an end of headers", answer.substr(at));
    std::string head = answer.substr(at, head_end - at);
    for (char& ch : head) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    const std::size_t length_at = head.find("\r\ncontent-length: ");
    const std::size_t length = length_at == std::string::npos ? 0 : std::strtoul(head.c_str() + length_at + 18, nullptr, 10);
    at = head_end + 4 + length;
    // An answer to HEAD gives the length of the body it leaves out: when an answer starts right
    // after its head and none where its body would end, it had no body.
    if (length > 0 && answer.compare(head_end + 4, 9, "HTTP/1.1 ") == 0 && (at >= answer.size() || answer.compare(at, 9, "HTTP/1.1 ") != 0))
      at = head_end + 4;
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  harness = new Harness();
  std::atexit(remove_folder);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const Server& server = (data[0] & 1) ? *harness->guarded : *harness->open;
  check_statuses(exchange(server.port, data + 1, size - 1));
  return 0;
}
