// Retention: ended jobs and studies expire by age and by the store's bytes, on both stores; a job
// queued or running, or one a study still needs, is never deleted.
#include "server/service/retention.hpp"
#include "service_suite.hpp"

namespace dambreak::test {
namespace {

using namespace std::chrono_literals;
using service::EndedJob;
using service::RetentionPolicy;
using service::StoreUse;

INSTANTIATE_TEST_SUITE_P(Store, Service, ::testing::Values("files", "postgresql"), [](const auto& info) { return info.param; });

TEST(UtcTimes, ReadBackWhatUtcNowWrites) {
  const auto before = std::chrono::system_clock::now() - 1ms;
  const auto t = service::parse_utc(service::utc_now());
  ASSERT_TRUE(t);
  EXPECT_GE(*t, std::chrono::time_point_cast<std::chrono::milliseconds>(before));
  EXPECT_LE(*t, std::chrono::system_clock::now());
  EXPECT_EQ(service::parse_utc("1970-01-01T00:01:40Z"), std::chrono::system_clock::from_time_t(100));
  EXPECT_EQ(service::parse_utc("1970-01-01T00:01:40.250Z"), std::chrono::system_clock::from_time_t(100) + 250ms);
  for (const char* bad : {"", "yesterday", "1970-01-01T00:01:40", "1970-01-01T00:01:40.2Z", "1970-01-01T00:01:40Zjunk"})
    EXPECT_FALSE(service::parse_utc(bad)) << bad;
}

std::string at(long seconds) { return seconds < 10 ? "1970-01-01T00:00:0" + std::to_string(seconds) + "Z" : "1970-01-01T00:00:" + std::to_string(seconds) + "Z"; }

TEST(JobsToExpire, TheOldEndedOnesThenTheOldestWhileOverTheBytes) {
  // Four ended jobs of 100 bytes, ended at 10, 20, 30 and 40 s, and 150 bytes of running ones.
  const StoreUse use{550, {{"a", at(10), 100}, {"b", at(20), 100}, {"c", at(30), 100}, {"d", at(40), 100}}};
  const auto now = std::chrono::system_clock::from_time_t(50);
  EXPECT_TRUE(service::jobs_to_expire({}, use, now, {}).empty());                                // no policy, nothing goes
  EXPECT_EQ(service::jobs_to_expire({25, 0}, use, now, {}), (std::vector<std::string>{"a", "b"}));  // ended more than 25 s ago
  EXPECT_EQ(service::jobs_to_expire({0, 350}, use, now, {}), (std::vector<std::string>{"a", "b"}));  // 550 -> 350
  EXPECT_EQ(service::jobs_to_expire({0, 349}, use, now, {}), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(service::jobs_to_expire({0, 100}, use, now, {}), (std::vector<std::string>{"a", "b", "c", "d"}));  // the running ones stay
  EXPECT_EQ(service::jobs_to_expire({0, 350}, use, now, {"a"}), (std::vector<std::string>{"b", "c"}));  // a study needs a
  EXPECT_EQ(service::jobs_to_expire({25, 450}, use, now, {"b"}), (std::vector<std::string>{"a"}));
}

// Bytes: the oldest ended jobs go until the jobs fit, and every route of a deleted one answers 404.
TEST_P(Service, RetentionKeepsTheJobsWithinTheirBytes) {
  TestServer server(store("retain-bytes"), 16, 1);
  auto c = server.client();
  std::vector<std::string> ids;
  for (int k = 0; k < 5; ++k) {
    ids.push_back(submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.02}}}}));
    ASSERT_EQ(wait_for_job(c, ids.back())["status"], "successful");
  }
  const StoreUse use = server.jobs().store_use();
  ASSERT_EQ(use.ended.size(), 5u);
  EXPECT_EQ(use.ended.front().id, ids.front());  // oldest first
  const double each = use.bytes / 5;
  for (const EndedJob& j : use.ended) EXPECT_NEAR(j.bytes, each, 0.2 * each) << j.id;  // the same case, about the same bytes
  service::Retention retention({0, 2.5 * each}, server.jobs(), server.studies(), service::console_logger("retention"), 1h);
  const auto swept = retention.sweep();
  EXPECT_EQ(swept.jobs, 3u);
  EXPECT_LE(swept.bytes_after, 2.5 * each);
  EXPECT_NEAR(server.jobs().store_use().bytes, swept.bytes_after, 1.0);
  for (int k = 0; k < 5; ++k) {
    const int expected = k < 3 ? 404 : 200;
    EXPECT_EQ(c.Get(("/jobs/" + ids[k]).c_str())->status, expected) << k;
    EXPECT_EQ(c.Get(("/jobs/" + ids[k] + "/results/front").c_str())->status, expected) << k;
  }
  EXPECT_EQ(retention.sweep().jobs, 0u);  // within its bytes now
}

// Age: an ended job older than the limit goes; a running and a queued one stay, however old.
TEST_P(Service, RetentionNeverDeletesAQueuedOrRunningJob) {
  TestServer server(store("retain-running"), 16, 1);
  auto c = server.client();
  const std::string ended = submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.02}}}});
  ASSERT_EQ(wait_for_job(c, ended)["status"], "successful");
  const std::string running = submit(c, {{"preset", "ritter"}, {"set", {{"resolution.dx", 0.01}, {"time.end", 2.0}, {"validation.times", {1.0}}}}});
  const std::string queued = submit(c, {{"preset", "martin-moyce"}, {"set", {{"time.end", 0.02}}}});
  for (int k = 0; k < 1000 && body_of(c.Get(("/jobs/" + running).c_str()))["status"] != "running"; ++k) std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(20ms);  // older than the limit below, all three
  {
    service::Retention retention({0.01, 1}, server.jobs(), server.studies(), service::console_logger("retention"), 1h);  // 10 ms, 1 byte
    EXPECT_EQ(retention.sweep().jobs, 1u);
  }  // gone before the two jobs end, which it would expire as they do
  EXPECT_EQ(c.Get(("/jobs/" + ended).c_str())->status, 404);
  EXPECT_EQ(body_of(c.Get(("/jobs/" + running).c_str()))["status"], "running");
  EXPECT_EQ(body_of(c.Get(("/jobs/" + queued).c_str()))["status"], "accepted");
  EXPECT_EQ(c.Delete(("/jobs/" + running).c_str())->status, 200);  // stopped, it ends now
  EXPECT_EQ(wait_for_job(c, queued)["status"], "successful");
}

// A study's rung stays while the study needs it; a study goes by age once it has ended.
TEST_P(Service, RetentionKeepsARungUntilItsStudyEndsThenExpiresTheStudy) {
  TestServer server(store("retain-study"), 16, 1);
  auto c = server.client();
  const json slow{{"preset", "ritter"}, {"set", {{"time.end", 0.3}, {"validation.times", {0.3}}}}, {"dx", {0.08, 0.01}}};
  const json pending = body_of(c.Post("/studies", slow.dump(), "application/json"));
  const std::string study = pending["studyID"], rung = pending["rungs"][0]["jobID"];
  ASSERT_EQ(wait_for_job(c, rung)["status"], "successful");
  std::this_thread::sleep_for(20ms);
  service::Retention retention({0.01, 0}, server.jobs(), server.studies(), service::console_logger("retention"), 1h);
  EXPECT_EQ(retention.sweep().jobs, 0u);  // the fine rung still runs: the study needs the coarse one
  EXPECT_EQ(c.Get(("/jobs/" + rung).c_str())->status, 200);
  ASSERT_EQ(c.Delete(("/studies/" + study).c_str())->status, 200);  // cancelled: it has ended
  for (int k = 0; k < 1000 && body_of(c.Get(("/jobs/" + pending["rungs"][1]["jobID"].get<std::string>()).c_str()))["status"] != "dismissed"; ++k)
    std::this_thread::sleep_for(10ms);
  std::this_thread::sleep_for(20ms);
  const auto swept = retention.sweep();
  EXPECT_EQ(swept.studies, 1u);
  EXPECT_EQ(swept.jobs, 2u);
  EXPECT_EQ(c.Get(("/studies/" + study).c_str())->status, 404);
  EXPECT_EQ(c.Get(("/jobs/" + rung).c_str())->status, 404);
}

}  // namespace
}  // namespace dambreak::test
