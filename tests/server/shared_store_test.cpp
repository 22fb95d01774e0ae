// The PostgreSQL store shared by several servers, in one process against a real throw-away
// cluster: schema migrations, jobs spread over two servers with any server answering, a dead
// server's job run again (or failed as interrupted after its last attempt), a stale holder's
// writes fenced off, cancellation reaching another server, and a database that goes away.
#include <gtest/gtest.h>

#include "support/postgres_cluster.hpp"
#include "server/postgres/migrations.hpp"
#include "support/service_fixture.hpp"

namespace dambreak::test {
namespace {

using nlohmann::json;

class SharedStore : public ::testing::Test {
 protected:
  void SetUp() override {
    if (test_cluster().available()) return;
    if (test_cluster().not_installed()) GTEST_SKIP() << "PostgreSQL store not tested: " << test_cluster().why_not();
    FAIL() << test_cluster().why_not();
  }
  TestStore store(const std::string& name) { return {fresh_dir(name + "-shared"), test_cluster().database(name)}; }
};

const json kSmallJob{{"preset", "martin-moyce"}, {"set", {{"time.end", 0.05}}}};
const json kLongJob{{"preset", "paper-obstacle-solid"}, {"set", {{"resolution.dx", 0.02}, {"time.end", 3.0}}}};

std::string submit(httplib::Client& c, const json& body) {
  auto r = c.Post("/jobs", body.dump(), "application/json");
  EXPECT_EQ(r->status, 201) << r->body;
  return body_of(r)["jobID"];
}

json wait_until(httplib::Client& c, const std::string& id, const std::function<bool(const json&)>& done, double seconds = 60) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  json doc;
  while (std::chrono::steady_clock::now() < deadline) {
    doc = body_of(c.Get("/jobs/" + id));
    if (done(doc)) return doc;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return doc;
}

TEST_F(SharedStore, MigrationsRunOnceInOrderAndANewerSchemaIsRefused) {
  const TestStore where = store("migrations");
  {
    pg::Connection c(where.database);
    EXPECT_EQ(pg::migrate(c, 1), 1);  // an old server's schema
    EXPECT_EQ(c.exec("SELECT count(*) FROM pg_indexes WHERE indexname = 'dambreak_jobs_queued'").integer(0, 0), 0);
  }
  {
    TestServer upgraded(where);  // upgrades it on start
    pg::Connection c(where.database);
    EXPECT_EQ(c.exec("SELECT string_agg(version::text, ',' ORDER BY version) FROM dambreak_schema").text(0, 0), "1,2,3,4");
    EXPECT_EQ(c.exec("SELECT count(*) FROM pg_indexes WHERE indexname = 'dambreak_jobs_queued'").integer(0, 0), 1);
    EXPECT_EQ(pg::migrate(c), 4);  // again: nothing to do
    c.exec("INSERT INTO dambreak_schema (version, description) VALUES (99, 'from a newer server')");
  }
  try {
    TestServer old(where);
    FAIL() << "a server started on a newer schema";
  } catch (const service::StoreUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("newer than this server's 4"), std::string::npos) << e.what();
  }
}

// A store that cannot serve is an outage (503, try again); a statement PostgreSQL rejects on a
// sound connection is a fault in this server, which no retry would mend (500).
TEST_F(SharedStore, ARejectedStatementIsAFaultAndALostConnectionAnOutage) {
  const TestStore where = store("rejected");
  pg::Connection c(where.database);
  EXPECT_THROW(c.exec("SELEC 1"), pg::QueryError);                            // 42601
  EXPECT_THROW(c.exec("SELECT no_such_column FROM pg_class"), pg::QueryError);  // 42703
  EXPECT_EQ(c.exec("SELECT 1").integer(0, 0), 1);                               // and the connection still serves
  for (const char* outage : {"08006", "40P01", "53100", "57P01", "57014", "58030"}) EXPECT_TRUE(pg::store_unavailable_state(outage)) << outage;
  for (const char* fault : {"42601", "42703", "23505", "22P02"}) EXPECT_FALSE(pg::store_unavailable_state(fault)) << fault;
  pg::Connection victim(where.database);
  const long pid = victim.exec("SELECT pg_backend_pid()").integer(0, 0);
  c.exec("SELECT pg_terminate_backend(" + std::to_string(pid) + ")");  // an administrator's shutdown, 57P01
  EXPECT_THROW(victim.exec("SELECT 1"), pg::Error);
}

TEST_F(SharedStore, AnUnreachableDatabaseIsAClearErrorAtStartAndA503Later) {
  try {
    TestServer nowhere(TestStore{fresh_dir("nowhere"), "postgresql://dambreak:secret@/none?host=/nonexistent-socket-dir"});
    FAIL() << "a server started without its database";
  } catch (const service::StoreUnavailable& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot connect to PostgreSQL at postgresql://dambreak:***@/none"), std::string::npos) << what;
    EXPECT_EQ(what.find("secret"), std::string::npos) << what;
  }
  const TestStore where = store("vanishing");
  TestServer server(where, 16, 0);
  auto c = server.client();
  const std::string id = submit(c, kSmallJob);
  pg::Connection(test_cluster().database("unrelated")).exec("DROP DATABASE vanishing WITH (FORCE)");
  auto r = c.Get("/jobs/" + id);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503) << r->body;
  EXPECT_EQ(r->get_header_value("Retry-After"), "5");
  EXPECT_NE(r->body.find("the job store cannot be reached"), std::string::npos) << r->body;
  EXPECT_EQ(c.Get("/health")->status, 503);  // it counts the jobs, so it says the store is down
}

TEST_F(SharedStore, TwoServersShareTheQueueAndEitherAnswers) {
  const TestStore where = store("two-servers");
  TestServer a(where, 64, 1), b(TestStore{fresh_dir("two-servers-b"), where.database}, 64, 1);
  auto ca = a.client(), cb = b.client();
  std::vector<std::string> ids;
  for (int i = 0; i < 8; ++i) ids.push_back(submit(i % 2 ? cb : ca, kSmallJob));
  std::set<std::string> servers;
  for (const auto& id : ids) {
    const json doc = wait_for_job(ca, id);
    ASSERT_EQ(doc["status"], "successful") << doc.dump();
    EXPECT_EQ(doc["attempts"], 1);  // claimed once: SKIP LOCKED never hands one job to two workers
    servers.insert(doc["server"].get<std::string>());
    EXPECT_EQ(body_of(cb.Get("/jobs/" + id + "/results")), body_of(ca.Get("/jobs/" + id + "/results")));
  }
  EXPECT_EQ(servers.size(), 2u) << "one server ran every job";
  EXPECT_EQ(body_of(cb.Get("/jobs"))["jobs"].size(), 8u);
}

TEST_F(SharedStore, ADeadServersJobRunsAgainUntilItsLastAttempt) {
  const TestStore where = store("dead-server");
  pg::Connection db(where.database);
  std::string again, interrupted, cancelled;
  {
    TestServer submitter(where, 16, 0);  // no worker: the jobs stay queued
    auto c = submitter.client();
    again = submit(c, kSmallJob), interrupted = submit(c, kSmallJob), cancelled = submit(c, kSmallJob);
  }
  // As if a server had claimed them and died: running, their leases already expired.
  auto die_holding = [&](const std::string& id, int attempts, bool cancel) {
    db.exec("UPDATE dambreak_jobs SET status = 'running', server = 'dead/1', attempts = $2, lease_until = now() - interval '1 second', "
            "cancel_requested = $3 WHERE id = $1",
            {id, std::to_string(attempts), cancel ? "true" : "false"});
  };
  die_holding(again, 1, false), die_holding(interrupted, 3, false), die_holding(cancelled, 1, true);
  TestServer survivor(where, 16, 1);
  auto c = survivor.client();
  const json ran = wait_for_job(c, again);
  EXPECT_EQ(ran["status"], "successful") << ran.dump();
  EXPECT_EQ(ran["attempts"], 2);
  const json failed = wait_for_job(c, interrupted);
  EXPECT_EQ(failed["status"], "failed") << failed.dump();
  EXPECT_NE(failed["message"].get<std::string>().find("interrupted: server dead/1 stopped, or lost the database, while this job ran (attempt 3 of 3)"), std::string::npos)
      << failed.dump();
  EXPECT_EQ(wait_for_job(c, cancelled)["status"], "dismissed");
}

TEST_F(SharedStore, AStaleHolderCannotOverwriteTheJobsNextRun) {
  const TestStore where = store("fenced");
  TestServer server(where, 16, 1);
  auto c = server.client();
  const std::string id = submit(c, kLongJob);
  wait_until(c, id, [](const json& d) { return d["status"] == "running" && d["steps"].get<long>() > 0; });
  // Another server takes the job over (as after a network partition outlasting the lease).
  pg::Connection db(where.database);
  // The thief's lease outlasts two of our renewals (every second) with room to spare on a loaded
  // machine (with a 1 s lease the check below raced the reaper under ctest -j2).
  db.exec("UPDATE dambreak_jobs SET server = 'thief/1', attempts = attempts + 1, lease_until = now() + interval '4 seconds' WHERE id = $1", {id});
  // Our run notices within a lease renewal, stops, and writes nothing more: the row stays the thief's.
  std::this_thread::sleep_for(std::chrono::milliseconds(2200));
  const json taken = body_of(c.Get("/jobs/" + id));
  EXPECT_EQ(taken["server"], "thief/1") << taken.dump();
  EXPECT_EQ(taken["status"], "running") << taken.dump();
  // The thief never renews: its lease lapses, the job is queued again and runs to the end here.
  // Alone the run takes seconds; beside other tests under ctest -j2, whose OpenMP threads spin
  // on the same cores, it once took over 120 s (76 % done): the wait is for its end, not a timing.
  const json done = wait_for_job(c, id, 400);
  EXPECT_EQ(done["status"], "successful") << done.dump();
  EXPECT_EQ(done["attempts"], 3);
  EXPECT_NE(done["server"], "thief/1");
}

TEST_F(SharedStore, AStudyPlannedByOneServerIsAnsweredAndCancelledByAnother) {
  const TestStore where = store("studies");
  // No workers yet: the rungs stay queued until the cancellation has been checked.
  TestServer a(where, 16, 0), b(TestStore{fresh_dir("studies-b"), where.database}, 16, 0);
  auto ca = a.client(), cb = b.client();
  const json request{{"preset", "ritter"}, {"set", {{"time.end", 0.1}, {"validation.times", {0.1}}}}, {"dx", {0.08, 0.04}}};
  auto posted = ca.Post("/studies", request.dump(), "application/json");
  ASSERT_EQ(posted->status, 201) << posted->body;
  const std::string done_id = body_of(posted)["studyID"];
  const std::string cancelled_id = body_of(ca.Post("/studies", request.dump(), "application/json"))["studyID"];
  EXPECT_NE(done_id, cancelled_id);
  ASSERT_EQ(cb.Delete("/studies/" + cancelled_id)->status, 200);  // through the server that did not plan it
  EXPECT_EQ(body_of(ca.Get("/studies/" + cancelled_id))["status"], "dismissed");
  TestServer runner(TestStore{fresh_dir("studies-runner"), where.database}, 16, 1);  // now the rungs run, on a third server
  json doc;
  for (int i = 0; i < 600; ++i) {  // the rungs run on either server; the other server answers
    doc = body_of(cb.Get("/studies/" + done_id));
    if (doc["status"] == "successful" || doc["status"] == "failed") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(doc["status"], "successful") << doc.dump();
  EXPECT_EQ(doc["result"]["runs"].size(), 2u);
  EXPECT_EQ(body_of(ca.Get("/studies/" + done_id))["result"], doc["result"]);
  EXPECT_EQ(cb.Get("/studies/" + done_id + "/plot.svg")->status, 200);
  EXPECT_EQ(body_of(cb.Get("/studies"))["studies"].size(), 2u);
  EXPECT_EQ(cb.Get("/studies/study-00%D0%C801")->status, 404);
}

TEST_F(SharedStore, CancellingOnOneServerStopsTheRunOnAnother) {
  const TestStore where = store("cancel-across");
  TestServer runner(where, 16, 1), other(TestStore{fresh_dir("cancel-across-b"), where.database}, 16, 0);
  auto cr = runner.client(), co = other.client();
  const std::string id = submit(co, kLongJob);
  wait_until(cr, id, [](const json& d) { return d["status"] == "running" && d["steps"].get<long>() > 0; });
  const auto asked = std::chrono::steady_clock::now();
  ASSERT_EQ(co.Delete("/jobs/" + id)->status, 200);
  const json doc = wait_until(co, id, [](const json& d) { return d["status"] == "dismissed"; }, 10);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  EXPECT_EQ(doc["status"], "dismissed") << doc.dump();
  EXPECT_LT(doc["simulated_time"].get<double>(), 3.0);
  std::printf("cancellation across servers took effect in %.3f s\n", seconds);  // a figure, not a bound: timings stay out of tests
}

}  // namespace
}  // namespace dambreak::test
