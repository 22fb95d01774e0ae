// Jobs over real HTTP on loopback: submit, poll, read every result, bad and hostile input,
// tokens, the memory budget, cancellation, a full queue, restart persistence, concurrent clients.
#include "service_suite.hpp"

namespace dambreak::test {
namespace {

INSTANTIATE_TEST_SUITE_P(Store, Service, ::testing::Values("files", "postgresql"), [](const auto& info) { return info.param; });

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

// A 3D case over HTTP, unchanged: the preset at a coarse spacing, its particles in 3D, frames with
// z, the gauges' comparison in the validation and as CSV.
TEST_P(Service, ThreeDimensionalCaseRunsOverHttp) {
  TestServer server(store("three_d"));
  auto c = server.client();
  const std::string id = submit(c, {{"preset", "spheric-test2"}, {"set", {{"resolution.dx", 0.1}, {"time.end", 0.5}}}});
  const json doc = wait_for_job(c, id, 120);
  ASSERT_EQ(doc["status"], "successful") << doc.dump();
  const json frame = body_of(c.Get(("/jobs/" + id + "/results/frames/0").c_str()));
  ASSERT_TRUE(frame["fields"].contains("z")) << frame.dump().substr(0, 200);
  EXPECT_EQ(frame["fields"]["z"].size(), frame["fields"]["x"].size());
  auto png = c.Get(("/jobs/" + id + "/results/frames/0.png").c_str());  // a side view
  ASSERT_EQ(png->status, 200) << png->body.substr(0, 200);
  EXPECT_EQ(png->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(png->body.substr(1, 3), "PNG");
  const json v = body_of(c.Get(("/jobs/" + id + "/results/validation").c_str()));
  EXPECT_EQ(v["reference"], "spheric-test2");
  ASSERT_EQ(v["gauges"].size(), 4u);
  EXPECT_EQ(v["gauges"][0]["name"], "H1");
  EXPECT_EQ(v["gauges"][0]["z"], 0.5);
  const std::string csv = c.Get("/jobs/" + id + "/results/validation?format=csv")->body;
  EXPECT_EQ(csv.rfind("series,t [s],value_sim,unit\nH1,0,", 0), 0u) << csv.substr(0, 80);
  EXPECT_NE(csv.find("\nH4,0.5,"), std::string::npos);
  EXPECT_NE(csv.find("\nP8,0.5,"), std::string::npos);  // the pressures, every 1 ms
  EXPECT_NE(csv.find("\nP1,0.001"), std::string::npos);  // the first step past 1 ms
  ASSERT_EQ(v["pressure_sensors"]["sensors"].size(), 8u);
  EXPECT_EQ(v["pressure_sensors"]["sensors"][0]["t_p"].size(), 501u);
  EXPECT_NEAR(v["pressure_sensors"]["sensors"][0]["first_peak_exp"].get<double>(), 11239, 1);  // the records' P1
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
  EXPECT_EQ(c.Delete(("/jobs/" + id).c_str())->status, 204);  // ended: now deleted with its results
  EXPECT_EQ(c.Get(("/jobs/" + id).c_str())->status, 404);
}

// DELETE of an ended job removes it and its results from the store: every route of it answers
// 404, the list leaves it out, and a server started again on the same store does not bring it back.
TEST_P(Service, DeleteAnEndedJobRemovesItAndItsResults) {
  const TestStore where = store("delete");
  std::string id, kept;
  {
    TestServer server(where);
    auto c = server.client();
    id = submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.05}}}});
    kept = submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.05}}}});
    EXPECT_EQ(wait_for_job(c, id)["status"], "successful");
    EXPECT_EQ(wait_for_job(c, kept)["status"], "successful");
    EXPECT_EQ(c.Delete(("/jobs/" + id).c_str())->status, 204);
    for (const std::string part : {"", "/results", "/results/front", "/results/validation", "/results/front.svg", "/results/stats"})
      EXPECT_EQ(c.Get(("/jobs/" + id + part).c_str())->status, 404) << part;
    EXPECT_EQ(c.Delete(("/jobs/" + id).c_str())->status, 404);
    const json list = body_of(c.Get("/jobs"));
    ASSERT_EQ(list["jobs"].size(), 1u) << list;
    EXPECT_EQ(list["jobs"][0]["jobID"], kept);
  }
  TestServer again(where);
  auto c = again.client();
  EXPECT_EQ(c.Get(("/jobs/" + id).c_str())->status, 404);
  EXPECT_EQ(c.Get(("/jobs/" + kept + "/results/validation").c_str())->status, 200);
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

// GET /metrics on each store: the job gauges read the store, the counters and the run histogram
// this server's (tests/process/metrics_scrape.py reads the same text with Prometheus' parser).
TEST_P(Service, MetricsCountJobsRequestsAndRuns) {
  TestServer server(store("metrics"));
  auto c = server.client();
  auto scrape = [&] {
    auto r = c.Get("/metrics");
    EXPECT_EQ(r->status, 200);
    EXPECT_EQ(r->get_header_value("Content-Type").rfind("text/plain; version=0.0.4", 0), 0u);
    return r->body;
  };
  const std::string before = scrape();
  EXPECT_NE(before.find("dambreak_jobs{status=\"successful\"} 0\n"), std::string::npos) << before;
  EXPECT_NE(before.find("dambreak_job_run_seconds_count 0\n"), std::string::npos) << before;
  const std::string id = submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.05}}}});
  EXPECT_EQ(wait_for_job(c, id)["status"], "successful");
  const std::string after = scrape();
  for (const char* line : {"dambreak_jobs{status=\"successful\"} 1\n", "dambreak_queue_length 0\n", "dambreak_job_run_seconds_count 1\n",
                           "dambreak_job_particle_steps_per_second_count 1\n",
                           "dambreak_http_requests_total{method=\"POST\",route=\"/jobs\",status=\"201\"} 1\n",
                           "dambreak_http_requests_total{method=\"GET\",route=\"/metrics\",status=\"200\"} 1\n"})
    EXPECT_NE(after.find(line), std::string::npos) << line << " not in\n" << after;
}

}  // namespace
}  // namespace dambreak::test
