// The service over real HTTP on loopback: submit, poll, every result kind, frames with field
// selection, cancellation, bad input, limits, restart persistence, concurrent clients, OpenAPI.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <tuple>

#include "api/json/case_json.hpp"
#include "api/presets/presets.hpp"
#include "api/render/gif_animation.hpp"
#include "api/render/png_image.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/scene/case_cost.hpp"
#include "postgres_cluster.hpp"
#include "server/service/elastic_thread_pool.hpp"
#include "service_fixture.hpp"

namespace dambreak::test {
namespace {

using nlohmann::json;

// The API suite runs once on each store: the file store, and PostgreSQL shared by servers
// (skipped, saying why, where PostgreSQL's server is not installed).
class Service : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    if (GetParam() != "postgresql" || test_cluster().available()) return;
    if (test_cluster().not_installed()) GTEST_SKIP() << "PostgreSQL store not tested: " << test_cluster().why_not();
    FAIL() << test_cluster().why_not();
  }
  TestStore store(const std::string& name) const {
    const auto dir = fresh_dir(name + "-" + GetParam());
    if (GetParam() == "files") return dir;
    return {dir, test_cluster().database(name)};
  }
};
INSTANTIATE_TEST_SUITE_P(Store, Service, ::testing::Values("files", "postgresql"), [](const auto& info) { return info.param; });

// A small paper case with every output, about 1 s of work.
json small_paper_case(double end = 0.3) {
  return {{"preset", "paper-obstacle-solid"}, {"set", {{"resolution.dx", 0.02}, {"time.end", end}, {"outputs.frames.times", {0.1, 0.2}}}}};
}

std::string submit(httplib::Client& c, const json& body) {
  auto r = c.Post("/jobs", body.dump(), "application/json");
  EXPECT_EQ(r->status, 201) << r->body;
  EXPECT_EQ(r->get_header_value("Location"), "/jobs/" + body_of(r)["jobID"].get<std::string>());
  return body_of(r)["jobID"];
}

TEST_P(Service, SubmitPollAndReadEveryResult) {
  TestServer server(store("results"));
  auto c = server.client();
  const std::string id = submit(c, small_paper_case());
  const json doc = wait_for_job(c, id);
  ASSERT_EQ(doc["status"], "successful") << doc.dump();
  EXPECT_DOUBLE_EQ(doc["progress"].get<double>(), 100.0);
  EXPECT_FALSE(doc["started"].is_null());
  EXPECT_FALSE(doc["finished"].is_null());

  const json index = body_of(c.Get(("/jobs/" + id + "/results").c_str()));
  std::set<std::string> names;
  for (const auto& o : index["outputs"]) names.insert(o["name"]);
  EXPECT_EQ(names, (std::set<std::string>{"front", "splash", "runup", "wall_pressure", "cavities", "energy", "frames", "stats"}));

  const json front = body_of(c.Get(("/jobs/" + id + "/results/front").c_str()));
  EXPECT_EQ(front["t"].size(), front["x"].size());
  EXPECT_GT(front["x"].back().get<double>(), 0.4);  // the water moved off the dam
  const json pressure = body_of(c.Get(("/jobs/" + id + "/results/wall_pressure").c_str()));
  EXPECT_EQ(pressure["y"].size(), 9u);
  EXPECT_EQ(pressure["pressure"].size(), pressure["t"].size());
  EXPECT_TRUE(pressure["pressure"][0][0].is_null());  // the right wall is dry at t = 0: null, not 0
  const json splash = body_of(c.Get(("/jobs/" + id + "/results/splash").c_str()));
  EXPECT_EQ(splash["t"].size(), splash["height"].size());
  const json cavities = body_of(c.Get(("/jobs/" + id + "/results/cavities").c_str()));
  EXPECT_EQ(cavities["t"].size(), cavities["area"].size());
  const json energy = body_of(c.Get(("/jobs/" + id + "/results/energy").c_str()));
  EXPECT_LT(energy["total"].back().get<double>(), energy["initial_total"].get<double>());
  const json stats = body_of(c.Get(("/jobs/" + id + "/results/stats").c_str()));
  EXPECT_EQ(stats["particles_lost"], 0);
  EXPECT_GT(stats["steps"].get<long>(), 100);

  const json frames = body_of(c.Get(("/jobs/" + id + "/results/frames").c_str()));
  ASSERT_EQ(frames["times"].size(), 2u);
  const json frame = body_of(c.Get(("/jobs/" + id + "/results/frames/1?fields=x,p").c_str()));
  EXPECT_DOUBLE_EQ(frame["t"].get<double>(), 0.2);
  EXPECT_TRUE(frame["fields"].contains("x") && frame["fields"].contains("p"));
  EXPECT_FALSE(frame["fields"].contains("y"));
  EXPECT_EQ(frame["fields"]["x"].size(), frame["particles"].get<std::size_t>());

  // Outputs the case did not ask for are not served.
  EXPECT_EQ(c.Get(("/jobs/" + id + "/results/gauges").c_str())->status, 404);
  EXPECT_EQ(c.Get(("/jobs/" + id + "/results/pressure").c_str())->status, 404);
  EXPECT_EQ(c.Get(("/jobs/" + id + "/results/validation").c_str())->status, 404);
  auto bad_field = c.Get(("/jobs/" + id + "/results/frames/0?fields=x,temperature").c_str());
  EXPECT_EQ(bad_field->status, 400);
  EXPECT_EQ(body_of(bad_field)["parameter"], "fields");
  EXPECT_EQ(c.Get(("/jobs/" + id + "/results/frames/7").c_str())->status, 404);
}

TEST_P(Service, ValidationResultsCarryTheirCost) {
  TestServer server(store("validation"));
  auto c = server.client();
  const std::string id = submit(c, {{"preset", "stoker"}, {"set", {{"resolution.dx", 0.04}}}});
  ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
  const json v = body_of(c.Get(("/jobs/" + id + "/results/validation").c_str()));
  EXPECT_EQ(v["reference"], "stoker");
  EXPECT_GT(v["cost"]["wall_seconds"].get<double>(), 0);
  ASSERT_EQ(v["profiles"].size(), 2u);
  EXPECT_LT(v["profiles"][1]["l1"].get<double>(), 0.05);
  // As CSV: both profiles in long form, one row per x, the JSON's depths.
  const std::string csv = c.Get("/jobs/" + id + "/results/validation?format=csv")->body;
  std::stringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "t [s],x [m],depth_sim [m],depth_exact [m]");
  std::size_t rows = 0;
  for (; std::getline(lines, line); ++rows) {
    const std::size_t p = rows < v["profiles"][0]["x"].size() ? 0 : 1, k = p == 0 ? rows : rows - v["profiles"][0]["x"].size();
    double t = 0, x = 0, sim = 0, exact = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &t, &x, &sim, &exact), 4) << line;
    EXPECT_EQ(t, v["profiles"][p]["t"].get<double>());
    EXPECT_EQ(sim, v["profiles"][p]["depth_sim"][k].get<double>());
    EXPECT_EQ(exact, v["profiles"][p]["depth_exact"][k].get<double>());
  }
  EXPECT_EQ(rows, v["profiles"][0]["x"].size() + v["profiles"][1]["x"].size());
}

struct BadInput {
  std::string what;
  json body;
  int status;
  std::string pointer;
};

TEST_P(Service, BadInputGetsProblemJsonNamingTheField) {
  service::ServiceLimits limits;
  limits.max_particles = 50000;
  limits.max_body_bytes = 4096;
  TestServer server(store("bad"), 16, 1, limits);
  auto c = server.client();
  json ritter = body_of(c.Get("/presets/ritter"));
  auto with = [&](const std::string& pointer, json value) {
    json b = ritter;
    b[json::json_pointer(pointer)] = std::move(value);
    return b;
  };
  json unknown = ritter;
  unknown["tank"]["colour"] = "red";
  json no_tank = ritter;
  no_tank.erase("tank");
  const std::vector<BadInput> cases = {
      {"wrong type", with("/resolution/dx", "fine"), 422, "/resolution/dx"},
      {"negative spacing", with("/resolution/dx", -0.01), 422, "/resolution/dx"},
      {"zero spacing", with("/resolution/dx", 0), 422, "/resolution/dx"},
      {"unknown field", unknown, 422, "/tank/colour"},
      {"missing tank", no_tank, 422, "/tank"},
      {"water outside the tank", with("/water/0/x_max", 9.0), 422, "/water/0/x_max"},
      {"obstacle through the wall", with("/obstacles", json::array({{{"x_min", 5.99}, {"width", 0.1}, {"height", 0.1}}})), 422, "/obstacles/0/x_min"},
      {"unknown kernel", with("/schemes/kernel", "gaussian"), 422, "/schemes/kernel"},
      {"too many particles", with("/resolution/dx", 0.002), 422, "/resolution/dx"},
      {"unknown preset", {{"preset", "atlantis"}}, 404, "/preset"},
      {"bad override", {{"preset", "ritter"}, {"set", {{"resolution.dx", -1}}}}, 422, "/resolution/dx"},
      {"field beside preset", {{"preset", "ritter"}, {"colour", 1}}, 422, "/colour"},
  };
  for (const auto& bad : cases) {
    auto r = c.Post("/jobs", bad.body.dump(), "application/json");
    EXPECT_EQ(r->status, bad.status) << bad.what << ": " << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json") << bad.what;
    const json p = body_of(r);
    EXPECT_EQ(p["pointer"], bad.pointer) << bad.what << ": " << r->body;
    EXPECT_EQ(p["status"], bad.status);
    EXPECT_FALSE(p["title"].get<std::string>().empty());
    EXPECT_FALSE(p["detail"].get<std::string>().empty());
  }
  auto too_many = c.Post("/jobs", with("/resolution/dx", 0.002).dump(), "application/json");
  EXPECT_NE(body_of(too_many)["detail"].get<std::string>().find("limit is 50000"), std::string::npos);

  auto malformed = c.Post("/jobs", "{\"tank\": ", "application/json");
  EXPECT_EQ(malformed->status, 400);
  EXPECT_EQ(malformed->get_header_value("Content-Type"), "application/problem+json");
  auto large = c.Post("/jobs", std::string(10000, ' ') + "{}", "application/json");
  EXPECT_EQ(large->status, 413);
  EXPECT_EQ(large->get_header_value("Content-Type"), "application/problem+json");
  EXPECT_EQ(c.Get("/jobs/job-999999")->status, 404);
  EXPECT_EQ(c.Get("/presets/atlantis")->status, 404);
  EXPECT_EQ(c.Get("/jobs?limit=0")->status, 400);
  EXPECT_EQ(c.Get("/jobs?status=sleeping")->status, 400);
  // Nothing was queued by any of it.
  EXPECT_EQ(body_of(c.Get("/jobs"))["jobs"].size(), 0u);
}

// Bodies that once killed the server or got a 500 or a misleading detail.
TEST_P(Service, HostileBodiesGetClearErrorsAndTheServerStaysUp) {
  TestServer server(store("hostile"));
  auto c = server.client();
  auto problem = [&](const httplib::Result& r, int status, const std::string& detail_part, const std::string& pointer) {
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, status) << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json");
    const json p = body_of(r);
    EXPECT_NE(p["detail"].get<std::string>().find(detail_part), std::string::npos) << r->body;
    EXPECT_EQ(p.value("pointer", ""), pointer) << r->body;
  };
  const std::string deep = std::string(150000, '[') + std::string(150000, ']');
  problem(c.Post("/jobs", deep, "application/json"), 400, "nested deeper than 64", "/");
  problem(c.Post("/jobs", R"({"preset": "ritter", "set": {"physics.c0": 1e400}})", "application/json"), 400, "overflow", "/");
  problem(c.Post("/jobs", json{{"preset", "ritter"}, {"set", {{"resolution.dx", 1e-308}}}}.dump(), "application/json"), 422,
          "unbounded", "/resolution/dx");
  problem(c.Post("/jobs", json{{"preset", "ritter"}, {"set", {{"time.end", 1e308}}}}.dump(), "application/json"), 422,
          "simulated time in seconds: 1e+308", "/time/end");
  problem(c.Post("/jobs", json{{"preset", "ritter"}, {"set", {{"outputs.front.every", 1e-9}}}}.dump(), "application/json"), 422,
          "faster than the time step", "/outputs/front/every");
  // curl -d sends application/x-www-form-urlencoded, which cpp-httplib caps at 8 KiB.
  json padded = body_of(c.Get("/presets/ritter"));
  padded["name"] = std::string(9000, 'x');
  problem(c.Post("/jobs", padded.dump(), "application/x-www-form-urlencoded"), 413, "Content-Type: application/json", "");
  padded["name"] = "small enough as a form";
  auto as_form = c.Post("/jobs", padded.dump(), "application/x-www-form-urlencoded");
  EXPECT_EQ(as_form->status, 201) << as_form->body;  // the body is read as JSON whatever its type
  problem(c.Get("/jobs/" + body_of(as_form)["jobID"].get<std::string>() + "/results/wall_pressure.svg?t=soon"), 400, "t must be", "");
  // Found by the request fuzzer: a path echoed in a problem held invalid UTF-8, the JSON dump
  // threw inside the exception handler and the process terminated.
  auto bad_utf8 = c.Get("/jobs/job-00%D0%C801/results/wall_pressure");
  ASSERT_TRUE(bad_utf8);
  EXPECT_EQ(bad_utf8->status, 404) << bad_utf8->body;
  EXPECT_EQ(c.Get("/health")->status, 200);
}

TEST_P(Service, BearerTokensGuardEveryRouteButHealth) {
  const std::string token = "s3cret-token-0123456789";
  TestServer server(store("tokens"), 16, 1, {}, service::BearerTokens({token, "another-token-abcdefgh"}));
  auto c = server.client();
  EXPECT_EQ(c.Get("/health")->status, 200);
  for (const char* path : {"/jobs", "/presets", "/openapi.json", "/no/such/route"}) {
    auto r = c.Get(path);
    EXPECT_EQ(r->status, 401) << path;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/problem+json") << path;
    EXPECT_EQ(r->get_header_value("WWW-Authenticate"), R"(Bearer realm="dambreak")") << path;
  }
  for (const std::string& wrong : {"Bearer " + token + "x", "Bearer " + token.substr(1), "Basic " + token, token, std::string("Bearer ")}) {
    auto r = c.Get("/jobs", {{"Authorization", wrong}});
    EXPECT_EQ(r->status, 401) << wrong;
    EXPECT_NE(r->get_header_value("WWW-Authenticate").find("invalid_token"), std::string::npos) << wrong;
  }
  EXPECT_EQ(c.Post("/jobs", {{"Authorization", "Bearer wrong-token-0123456789"}}, small_paper_case().dump(), "application/json")->status, 401);
  EXPECT_EQ(c.Get("/jobs", {{"Authorization", "Bearer " + token}})->status, 200);
  EXPECT_EQ(c.Get("/jobs", {{"Authorization", "bearer another-token-abcdefgh"}})->status, 200);
  c.set_bearer_token_auth(token);
  EXPECT_EQ(c.Post("/jobs", small_paper_case().dump(), "application/json")->status, 201);
}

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

// Open jobs' estimated peak memory is summed against the budget at submission: one case over
// it alone is refused (422), one that would overfill it waits (503 with Retry-After).
TEST(FileStore, MemoryBudgetAcrossOpenJobs) {
  const json body{{"preset", "paper-obstacle-solid"}, {"set", {{"outputs.frames.times", {0.1, 0.2, 0.3, 0.4}}}}};
  json framed_case = api::preset("paper-obstacle-solid");
  api::set_by_dotted_path(framed_case, "outputs.frames.times", {0.1, 0.2, 0.3, 0.4});
  const double each = estimate_cost(api::parse_and_validate_case(framed_case)).memory_bytes;
  ASSERT_GT(each, 1e7);
  const double budget = 1.5 * each;  // room for one running job, not two
  {
    TestServer one_worker(fresh_dir("memory-queue"), 16, 0, {}, {}, budget);  // no worker: jobs stay queued
    auto c = one_worker.client();
    const json only_front{{"front", {{"every", 0.01}}}};
    auto alone = c.Post("/jobs", json{{"preset", "paper-obstacle-solid"}, {"set", {{"resolution.dx", 0.0009}, {"outputs", only_front}}}}.dump(), "application/json");
    EXPECT_EQ(alone->status, 422) << alone->body;
    EXPECT_NE(body_of(alone)["detail"].get<std::string>().find("--memory-budget"), std::string::npos) << alone->body;
    EXPECT_EQ(body_of(alone)["pointer"], "/resolution/dx");
    // Queued jobs run one a worker: three that fit one at a time are all admitted.
    for (int k = 0; k < 3; ++k) EXPECT_EQ(c.Post("/jobs", body.dump(), "application/json")->status, 201);
  }
  TestServer two_workers(fresh_dir("memory-parallel"), 16, 2, {}, {}, budget);
  auto c = two_workers.client();
  auto first = c.Post("/jobs", body.dump(), "application/json");
  ASSERT_EQ(first->status, 201) << first->body;
  auto second = c.Post("/jobs", body.dump(), "application/json");  // would run beside the first
  EXPECT_EQ(second->status, 503) << second->body;
  EXPECT_EQ(body_of(second)["title"], "Memory budget full");
  EXPECT_EQ(second->get_header_value("Retry-After"), "30");
  EXPECT_EQ(c.Delete("/jobs/" + body_of(first)["jobID"].get<std::string>())->status, 200);  // a cancelled job frees its share
  EXPECT_EQ(wait_for_job(c, body_of(first)["jobID"])["status"], "dismissed");
  auto again = c.Post("/jobs", body.dump(), "application/json");
  ASSERT_EQ(again->status, 201) << again->body;
  c.Delete("/jobs/" + body_of(again)["jobID"].get<std::string>());
}

// CSV of every time series: a header with units, and the JSON's numbers read back unchanged.
TEST_P(Service, TimeSeriesAsCsvCarryTheJsonNumbers) {
  TestServer server(store("csv"));
  auto c = server.client();
  json body = small_paper_case();
  body["set"]["outputs.gauges"] = {{"x", {0.2, 0.5}}, {"every", 0.01}};
  body["set"]["outputs.probes"] = {{"points", {{{"x", 0.1}, {"y", 0.05}}, {{"x", 1.1}, {"y", 0.3}}}}, {"every", 0.01}};
  const std::string id = submit(c, body);
  ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
  };
  // part -> (JSON key of one column's values, which CSV column, matrix entry or -1)
  const std::vector<std::tuple<std::string, std::string, int, int>> checks = {
      {"front", "x", 1, -1}, {"gauges", "depth", 2, 1}, {"pressure", "pressure", 2, 1}, {"energy", "kinetic", 1, -1},
      {"splash", "height", 1, -1}, {"runup", "height", 1, -1}, {"wall_pressure", "pressure", 3, 2}, {"cavities", "area", 1, -1}};
  for (const auto& [part, key, column, entry] : checks) {
    const json j = body_of(c.Get("/jobs/" + id + "/results/" + part));
    auto r = c.Get("/jobs/" + id + "/results/" + part + "?format=csv");
    ASSERT_EQ(r->status, 200) << part << ": " << r->body;
    EXPECT_EQ(r->get_header_value("Content-Type"), "text/csv; charset=utf-8");
    std::stringstream lines(r->body);
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header.rfind("t [s],", 0), 0u) << part << ": " << header;
    std::size_t row = 0, nulls = 0;
    for (std::string line; std::getline(lines, line); ++row) {
      const auto cells = split(line);
      ASSERT_EQ(cells.size(), split(header).size()) << part << " row " << row;
      EXPECT_EQ(std::strtod(cells[0].c_str(), nullptr), j["t"][row].get<double>()) << part;
      const json& v = entry < 0 ? j[key][row] : j[key][row][static_cast<std::size_t>(entry)];
      if (v.is_null()) {
        EXPECT_EQ(cells[static_cast<std::size_t>(column)], "") << part;
        ++nulls;
      } else {
        EXPECT_EQ(std::strtod(cells[static_cast<std::size_t>(column)].c_str(), nullptr), v.get<double>()) << part << " row " << row;
      }
    }
    EXPECT_EQ(row, j["t"].size()) << part;
    EXPECT_GT(row, 5u) << part;
  }
  auto header_of = [&](const std::string& part) {
    const std::string b = c.Get("/jobs/" + id + "/results/" + part, {{"Accept", "text/csv"}})->body;
    return b.substr(0, b.find('\n'));
  };
  EXPECT_EQ(header_of("gauges"), "t [s],depth at x=0.2 [m],depth at x=0.5 [m]");
  EXPECT_EQ(header_of("pressure"), "t [s],p at (x y)=(0.1 0.05) [Pa],p at (x y)=(1.1 0.3) [Pa]");
  EXPECT_EQ(header_of("wall_pressure").substr(0, 25), "t [s],p at y=0.01 [Pa],p ");
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/stats?format=csv")->status, 400);
  // The ParaView form of a frame (its contents are checked by meshio in vtk_read_back).
  auto vtu = c.Get("/jobs/" + id + "/results/frames/0.vtu");
  ASSERT_EQ(vtu->status, 200);
  const std::size_t particles = body_of(c.Get("/jobs/" + id + "/results/frames/0"))["particles"];
  EXPECT_EQ(vtu->body.rfind("<?xml", 0), 0u);
  EXPECT_NE(vtu->body.find("NumberOfPoints=\"" + std::to_string(particles) + "\""), std::string::npos);
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/frames/9.vtu")->status, 404);
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/front?format=xml")->status, 400);
}

// Pictures over HTTP: a frame as PNG and every frame as a GIF, both decoded; bad parameters name
// themselves; a job without frames has no animation.
TEST_P(Service, FramePicturesAndAnimation) {
  service::ServiceLimits limits;
  limits.max_animation_pixels = 2e6;
  TestServer server(store("pictures"), 16, 1, limits);
  auto c = server.client();
  const std::string id = submit(c, small_paper_case());
  ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
  auto png = c.Get("/jobs/" + id + "/results/frames/1.png?color=speed&scale=percentile&width=300");
  ASSERT_EQ(png->status, 200) << png->body;
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  const api::Image frame = api::decode_png(png->body);
  auto gif = c.Get("/jobs/" + id + "/results/animation.gif?color=speed&scale=percentile&width=300&fps=5");
  ASSERT_EQ(gif->status, 200) << gif->body;
  EXPECT_EQ(gif->get_header_value("Content-Type"), "image/gif");
  const api::DecodedGif anim = api::decode_gif(gif->body);
  ASSERT_EQ(anim.frames.size(), 2u);
  EXPECT_EQ(anim.delays_centiseconds[0], 20);
  EXPECT_EQ(anim.width, frame.width);  // both frames reach the same height here, so one layout
  for (const auto& [query, param] : std::vector<std::pair<std::string, std::string>>{
           {"scale=log", "scale"}, {"width=abc", "width"}, {"width=99999", "width"}, {"color=temperature", "color"}, {"fps=0", "fps"}}) {
    auto bad = c.Get("/jobs/" + id + "/results/animation.gif?" + query);
    EXPECT_EQ(bad->status, 400) << query;
    EXPECT_EQ(body_of(bad)["parameter"], param) << query << ": " << bad->body;
  }
  EXPECT_EQ(c.Get("/jobs/" + id + "/results/frames/0.png?scale=log")->status, 400);
  for (const std::string route : {"animation.gif", "frames/0.png"}) {  // 2 frames (or 1) of 4180 x 2076: over 2 M pixels
    auto huge = c.Get("/jobs/" + id + "/results/" + route + "?width=4000");
    EXPECT_EQ(huge->status, 400) << route;
    EXPECT_EQ(body_of(huge)["parameter"], "width");
    EXPECT_NE(body_of(huge)["detail"].get<std::string>().find("ask for width="), std::string::npos) << huge->body;
  }
  json no_frames = small_paper_case(0.05);
  no_frames["set"].erase("outputs.frames.times");
  no_frames["set"]["outputs"] = {{"front", {{"every", 0.01}}}};
  const std::string plain = submit(c, no_frames);
  wait_for_job(c, plain);
  EXPECT_EQ(c.Get("/jobs/" + plain + "/results/animation.gif")->status, 404);
}

// Polls a study until it ends (or the deadline passes); returns its document.
json wait_for_study(httplib::Client& c, const std::string& id, double seconds = 120) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  json doc;
  while (std::chrono::steady_clock::now() < deadline) {
    doc = body_of(c.Get("/studies/" + id));
    const std::string s = doc["status"];
    if (s == "successful" || s == "failed" || s == "dismissed") return doc;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return doc;
}

// A study end to end over HTTP: its rungs are ordinary jobs, spread over the workers; once they
// end the study holds the table, orders, self-convergence and Richardson estimates, and its plot.
TEST_P(Service, StudyRunsItsRungsAsJobs) {
  TestServer server(store("study"), 16, 2);
  auto c = server.client();
  const json body{{"preset", "ritter"}, {"set", {{"time.end", 0.3}, {"validation.times", {0.3}}}}, {"dx", {0.08, 0.04, 0.02}}, {"variants", {{"integrator", {"beeman", "symplectic"}}}}};
  auto r = c.Post("/studies", body.dump(), "application/json");
  ASSERT_TRUE(r) << "no answer to POST /studies";
  ASSERT_EQ(r->status, 201) << r->body;
  const json accepted = body_of(r);
  const std::string id = accepted["studyID"];
  EXPECT_EQ(r->get_header_value("Location"), "/studies/" + id);
  ASSERT_EQ(accepted["rungs"].size(), 6u);
  const json jobs = body_of(c.Get("/jobs"))["jobs"];
  for (const auto& rung : accepted["rungs"]) {
    EXPECT_TRUE(std::any_of(jobs.begin(), jobs.end(), [&](const json& j) { return j["jobID"] == rung["jobID"]; })) << rung.dump();
    EXPECT_GT(rung["predicted_seconds"].get<double>(), 0);
  }
  EXPECT_EQ(c.Get("/studies/" + id + "/plot.svg")->status, accepted["status"] == "successful" ? 200 : 404);
  const json done = wait_for_study(c, id);
  ASSERT_EQ(done["status"], "successful") << done.dump();
  const json& table = done["result"];
  EXPECT_EQ(table["runs"].size(), 6u);
  EXPECT_EQ(table["orders"].size(), 4u);
  EXPECT_EQ(table["self_convergence"].size(), 4u);
  ASSERT_EQ(table["estimates"].size(), 2u);
  EXPECT_TRUE(table["estimates"][0]["quantities"].contains("l1")) << table["estimates"].dump();
  for (const auto& run : table["runs"]) {
    EXPECT_EQ(run["status"], "completed");
    EXPECT_TRUE(run["errors"].contains("l1"));
  }
  EXPECT_EQ(table["runs"][3]["variant"], (json{{"integrator", "symplectic"}}));
  auto plot = c.Get("/studies/" + id + "/plot.svg");
  ASSERT_EQ(plot->status, 200);
  EXPECT_NE(plot->body.find("<polyline"), std::string::npos);
  EXPECT_EQ(body_of(c.Get("/studies"))["studies"][0]["studyID"], id);
  // Bad requests name their field; nothing is queued for them.
  const std::size_t jobs_before = body_of(c.Get("/jobs"))["jobs"].size();
  for (const auto& [bad, pointer] : std::vector<std::pair<json, std::string>>{
           {{{"preset", "ritter"}}, "/dx"},
           {{{"preset", "ritter"}, {"dx", {0.04, 0.08}}}, "/dx/1"},
           {{{"preset", "ritter"}, {"budget_seconds", 1e-6}}, "/budget_seconds"},
           {{{"preset", "ritter"}, {"dx", {0.04, 0.02}}, {"variants", {{"kernel", {"no-such-kernel"}}}}}, "/variants"}}) {
    auto refused = c.Post("/studies", bad.dump(), "application/json");
    EXPECT_EQ(refused->status, 422) << bad.dump() << " " << refused->body;
    EXPECT_EQ(body_of(refused)["pointer"], pointer) << refused->body;
  }
  EXPECT_EQ(c.Post("/studies", "{\"preset\":", "application/json")->status, 400);
  EXPECT_EQ(c.Post("/studies", json{{"preset", "nowhere"}, {"dx", {0.04, 0.02}}}.dump(), "application/json")->status, 404);
  EXPECT_EQ(c.Get("/studies/study-999999")->status, 404);
  EXPECT_EQ(c.Get("/studies/study-999999/plot.svg")->status, 404);
  EXPECT_EQ(c.Delete("/studies/study-999999")->status, 404);
  EXPECT_EQ(body_of(c.Get("/jobs"))["jobs"].size(), jobs_before);
}

// A rung over this server's particle limit refuses the whole study before anything runs.
TEST_P(Service, StudyOverALimitIsRefusedWhole) {
  service::ServiceLimits limits;
  limits.max_particles = 5000;
  TestServer server(store("study-limit"), 16, 0, limits);
  auto c = server.client();
  auto r = c.Post("/studies", json{{"preset", "ritter"}, {"dx", {0.04, 0.01}}}.dump(), "application/json");
  EXPECT_EQ(r->status, 422) << r->body;
  EXPECT_EQ(body_of(r)["pointer"], "/dx/1");
  EXPECT_NE(body_of(r)["detail"].get<std::string>().find("--max-particles"), std::string::npos) << r->body;
  EXPECT_TRUE(body_of(c.Get("/jobs"))["jobs"].empty());
  // With a budget the ladder stops below the limit instead.
  auto b = c.Post("/studies", json{{"preset", "ritter"}, {"budget_seconds", 3600}}.dump(), "application/json");
  ASSERT_EQ(b->status, 201) << b->body;
  EXPECT_EQ(body_of(b)["plan"]["limited_by"], "max_particles");
}

// Cancelling a study dismisses its rungs; a restart resumes a study, submitting again a rung the
// stop interrupted, and leaves a cancelled one cancelled.
TEST(FileStore, StudiesCancelAndResumeAfterARestart) {
  const auto dir = fresh_dir("study-restart");
  const json body{{"preset", "ritter"}, {"set", {{"time.end", 0.3}, {"validation.times", {0.3}}}}, {"dx", {0.08, 0.04, 0.02}}};
  std::string resumed, cancelled, interrupted_job;
  {
    TestServer server(dir, 16, 0);  // no worker: every rung stays queued
    auto c = server.client();
    resumed = body_of(c.Post("/studies", body.dump(), "application/json"))["studyID"];
    cancelled = body_of(c.Post("/studies", body.dump(), "application/json"))["studyID"];
    auto d = c.Delete("/studies/" + cancelled);
    ASSERT_EQ(d->status, 200);
    const json dismissed = body_of(d);  // held: a range-for over a temporary's member would dangle
    EXPECT_EQ(dismissed["status"], "dismissed");
    for (const auto& rung : dismissed["rungs"]) EXPECT_EQ(body_of(c.Get("/jobs/" + rung["jobID"].get<std::string>()))["status"], "dismissed");
    interrupted_job = body_of(c.Get("/studies/" + resumed))["rungs"][1]["jobID"];
  }
  // As if the server had died while that rung ran: its record says running.
  const auto record_file = dir / "jobs" / interrupted_job / "job.json";
  json record = json::parse(std::ifstream(record_file));
  record["status"] = "running";
  std::ofstream(record_file) << record.dump();
  TestServer server(dir, 16, 2);
  auto c = server.client();
  const json done = wait_for_study(c, resumed);
  ASSERT_EQ(done["status"], "successful") << done.dump();
  EXPECT_EQ(done["rungs"][1]["attempts"], 2);
  EXPECT_NE(done["rungs"][1]["jobID"], interrupted_job);
  EXPECT_EQ(body_of(c.Get("/jobs/" + interrupted_job))["status"], "failed");
  EXPECT_EQ(done["result"]["runs"].size(), 3u);
  EXPECT_EQ(body_of(c.Get("/studies/" + cancelled))["status"], "dismissed");
}

// Found by the request fuzzer: wall_pressure.svg of a job with no sample yet read past the
// empty series and the server crashed. Every plot of a queued job answers, and the server stays up.
TEST_P(Service, PlotsOfJobsWithNoSampleYet) {
  TestServer server(store("no-sample"), 16, 0);  // no worker: the jobs stay queued
  auto c = server.client();
  for (const char* preset : {"buchner", "martin-moyce", "ritter", "paper-obstacle-solid"}) {
    const std::string id = submit(c, {{"preset", preset}});
    for (const char* plot : {"front", "energy", "wall_pressure", "pressure_history"}) {
      auto r = c.Get("/jobs/" + id + "/results/" + plot + ".svg?t=0.05");
      ASSERT_TRUE(r) << preset << " " << plot << ": no answer";
      EXPECT_TRUE(r->status == 200 || r->status == 404) << preset << " " << plot << ": " << r->status << " " << r->body;
      if (r->status == 200) {
        EXPECT_NE(r->body.find("<svg"), std::string::npos) << preset << " " << plot;
      }
    }
  }
  EXPECT_EQ(c.Get("/health")->status, 200);
}

TEST_P(Service, CancelARunningJobKeepsItsResults) {
  TestServer server(store("cancel"));
  auto c = server.client();
  const std::string id = submit(c, small_paper_case(5.0));
  for (int i = 0; i < 200 && body_of(c.Get(("/jobs/" + id).c_str()))["status"] != "running"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  auto del = c.Delete(("/jobs/" + id).c_str());
  EXPECT_EQ(del->status, 200);
  const json doc = wait_for_job(c, id, 10);
  EXPECT_EQ(doc["status"], "dismissed");
  EXPECT_LT(doc["simulated_time"].get<double>(), 5.0);
  EXPECT_GT(doc["steps"].get<long>(), 0);
  const json front = body_of(c.Get(("/jobs/" + id + "/results/front").c_str()));
  EXPECT_FALSE(front["t"].empty());  // results so far stay readable
  EXPECT_EQ(c.Delete(("/jobs/" + id).c_str())->status, 409);  // already ended
}

TEST_P(Service, DismissAQueuedJobAndAFullQueue) {
  TestServer server(store("queue"), 1);
  auto c = server.client();
  const std::string running = submit(c, small_paper_case(5.0));
  for (int i = 0; i < 200 && body_of(c.Get(("/jobs/" + running).c_str()))["status"] != "running"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string queued = submit(c, small_paper_case());
  auto full = c.Post("/jobs", small_paper_case().dump(), "application/json");
  EXPECT_EQ(full->status, 503);
  EXPECT_EQ(full->get_header_value("Retry-After"), "30");
  EXPECT_EQ(c.Delete(("/jobs/" + queued).c_str())->status, 200);
  EXPECT_EQ(body_of(c.Get(("/jobs/" + queued).c_str()))["status"], "dismissed");
  c.Delete(("/jobs/" + running).c_str());
  EXPECT_EQ(wait_for_job(c, running, 10)["status"], "dismissed");
}

TEST_P(Service, ResultsSurviveARestart) {
  const TestStore where = store("restart");
  std::string id;
  json before;
  {
    TestServer server(where);
    auto c = server.client();
    id = submit(c, {{"preset", "stoker"}, {"set", {{"resolution.dx", 0.04}}}});
    ASSERT_EQ(wait_for_job(c, id)["status"], "successful");
    before = body_of(c.Get(("/jobs/" + id + "/results/validation").c_str()));
  }
  TestServer again(where);
  auto c = again.client();
  EXPECT_EQ(body_of(c.Get(("/jobs/" + id).c_str()))["status"], "successful");
  EXPECT_EQ(body_of(c.Get(("/jobs/" + id + "/results/validation").c_str())), before);
  const std::string next = submit(c, {{"preset", "stoker"}, {"set", {{"resolution.dx", 0.04}, {"time.end", 0.05}, {"validation.times", {0.05}}}}});
  EXPECT_GT(next, id);  // ids keep counting up
}

// Two workers: each job runs on its share of the threads (half of them, at least one), so that
// two jobs at once do not outnumber the cores.
TEST_P(Service, SeveralClientsAtOnce) {
  TestServer server(store("clients"), 64, 2);
  std::vector<std::thread> clients;
  std::atomic<int> ok{0}, on_their_share{0};
  for (int k = 0; k < 4; ++k)
    clients.emplace_back([&, k] {
      auto c = server.client();
      const std::string id = submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.05 + 0.01 * k}}}});
      const json doc = wait_for_job(c, id);
      if (doc["status"] == "successful" && doc["end_time"].get<double>() == 0.05 + 0.01 * k) ++ok;
      const json stats = body_of(c.Get(("/jobs/" + id + "/results/stats").c_str()));
      if (stats["threads"] == std::max(1, max_threads() / 2)) ++on_their_share;
    });
  for (auto& t : clients) t.join();
  EXPECT_EQ(ok, 4);
  EXPECT_EQ(on_their_share, 4) << max_threads() << " threads in this process";
  auto c = server.client();
  const json page = body_of(c.Get("/jobs?limit=3"));
  EXPECT_EQ(page["jobs"].size(), 3u);
  ASSERT_EQ(page["links"].size(), 2u);
  const std::string next = page["links"][1]["href"];
  EXPECT_EQ(body_of(c.Get(next.c_str()))["jobs"].size(), 1u);
  EXPECT_EQ(body_of(c.Get("/jobs?status=successful"))["jobs"].size(), 4u);
}

TEST_P(Service, ComparesTwoJobs) {
  TestServer server(store("compare"), 16, 2);
  auto c = server.client();
  const json set{{"resolution.dx", 0.02}, {"time.end", 1.0}};
  const std::string solid = submit(c, {{"preset", "paper-obstacle-solid"}, {"set", set}});
  const std::string holes = submit(c, {{"preset", "paper-obstacle-perforated"}, {"set", set}});
  ASSERT_EQ(wait_for_job(c, solid, 120)["status"], "successful");
  ASSERT_EQ(wait_for_job(c, holes, 120)["status"], "successful");
  const json cmp = body_of(c.Get(("/compare?a=" + solid + "&b=" + holes).c_str()));
  ASSERT_EQ(cmp["a"]["at"].size(), 3u);
  EXPECT_DOUBLE_EQ(cmp["a"]["at"][2]["t"].get<double>(), 0.9);
  EXPECT_TRUE(cmp["a"]["at"][0]["splash_height"].is_number());
  EXPECT_TRUE(cmp["b"]["at"][1]["cavity_area"].is_number());
  EXPECT_TRUE(cmp["difference_b_minus_a"]["dissipated_fraction"].is_number());
  EXPECT_EQ(c.Get(("/compare?a=" + solid).c_str())->status, 400);
  EXPECT_EQ(c.Get(("/compare?a=" + solid + "&b=job-424242").c_str())->status, 404);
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

// A result part's body is made once a snapshot and key: again for a new snapshot or key, and a
// snapshot that is gone is never matched, even by a new one at its address.
TEST(ResultBodies, OneBodyASnapshotAndKey) {
  service::ResultBodies bodies;
  int made = 0;
  auto make = [&] { return "body " + std::to_string(++made); };
  auto first = std::make_shared<const json>(json{{"t", 1}});
  EXPECT_EQ(*bodies.get(first, "energy json running", make), "body 1");
  EXPECT_EQ(*bodies.get(first, "energy json running", make), "body 1");
  EXPECT_EQ(*bodies.get(first, "energy json successful", make), "body 2");  // the status is part of the key
  EXPECT_EQ(*bodies.get(first, "front json running", make), "body 3");
  auto second = std::make_shared<const json>(json{{"t", 2}});
  EXPECT_EQ(*bodies.get(second, "energy json running", make), "body 4");
  first.reset();
  for (int k = 0; k < 100; ++k) {  // snapshots come and go, some at a freed one's address
    auto next = std::make_shared<const json>(json{{"t", 3 + k}});
    EXPECT_EQ(*bodies.get(next, "energy json running", make), "body " + std::to_string(5 + k));
  }
  EXPECT_EQ(*bodies.get(second, "energy json running", make), "body 4");  // still held: still kept
}

}  // namespace
}  // namespace dambreak::test
