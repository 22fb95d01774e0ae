// Studies over real HTTP: rungs run as jobs, a limit refuses the whole study, cancelling and
// resuming after a restart.
#include "service_suite.hpp"

namespace dambreak::test {
namespace {

INSTANTIATE_TEST_SUITE_P(Store, Service, ::testing::Values("files", "postgresql"), [](const auto& info) { return info.param; });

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

// A rung's job cannot be deleted while its study still needs it (its table not yet built); once
// the study has its table, or is cancelled, the job can go, and a built table stays.
TEST_P(Service, ARungIsKeptUntilItsStudyHasItsTable) {
  TestServer server(store("study-delete"), 16, 1);  // one worker: the fine rung runs after the coarse one ends
  auto c = server.client();
  // The fine rung runs for seconds (10,000 particles), long after the coarse one has ended.
  const json slow{{"preset", "ritter"}, {"set", {{"time.end", 0.3}, {"validation.times", {0.3}}}}, {"dx", {0.08, 0.01}}};
  auto r = c.Post("/studies", slow.dump(), "application/json");
  ASSERT_EQ(r->status, 201) << r->body;
  const json pending = body_of(r);
  const std::string study = pending["studyID"], rung = pending["rungs"][0]["jobID"];
  ASSERT_EQ(wait_for_job(c, rung)["status"], "successful");
  auto refused = c.Delete(("/jobs/" + rung).c_str());
  EXPECT_EQ(refused->status, 409);
  EXPECT_NE(refused->body.find(study), std::string::npos) << refused->body;
  ASSERT_EQ(c.Delete(("/studies/" + study).c_str())->status, 200);  // cancelled: it needs its rungs no more
  EXPECT_EQ(c.Delete(("/jobs/" + rung).c_str())->status, 204);

  const json quick{{"preset", "ritter"}, {"set", {{"time.end", 0.3}, {"validation.times", {0.3}}}}, {"dx", {0.08, 0.04}}};
  const json accepted = body_of(c.Post("/studies", quick.dump(), "application/json"));
  const std::string built = accepted["studyID"], first = accepted["rungs"][0]["jobID"];
  ASSERT_EQ(wait_for_study(c, built)["status"], "successful");
  EXPECT_EQ(c.Delete(("/jobs/" + first).c_str())->status, 204);
  EXPECT_EQ(c.Get(("/jobs/" + first).c_str())->status, 404);
  EXPECT_EQ(body_of(c.Get(("/studies/" + built).c_str()))["result"]["runs"].size(), 2u);
}

}  // namespace
}  // namespace dambreak::test
