// The per-client pacing of the HTTP service: the algorithm against its closed form (an explicit
// clock), then the 429 and the held request on a real server.
#include <gtest/gtest.h>

#include <cmath>

#include "server/service/client_pacer.hpp"
#include "support/service_fixture.hpp"

using namespace dambreak;
using namespace dambreak::test;
using Clock = service::ClientPacer::Clock;
using std::chrono::milliseconds;

namespace {
service::PacerSettings ten_a_second(double burst) { return {10, burst, std::chrono::seconds(1)}; }
double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }
}  // namespace

TEST(ClientPacer, ABurstPassesThenEachRequestWaitsOneIntervalMore) {
  service::ClientPacer pacer(ten_a_second(3));
  const Clock::time_point t0{};
  // Thirteen at one instant: three pass, the k-th after them waits k intervals of 100 ms, up to
  // the longest hold of 1 s (the 13th, held exactly 1 s).
  for (int k = 0; k < 13; ++k) {
    const auto turn = pacer.admit("10.0.0.1", t0);
    EXPECT_FALSE(turn.refused) << k;
    EXPECT_NEAR(ms(turn.wait), 100.0 * std::max(0, k - 2), 1e-6) << k;
  }
  EXPECT_EQ(pacer.requests_held(), 10u);
  // The 14th would wait 1.1 s: refused, and a refusal does not move its turn (nor counts as held).
  for (int repeat = 0; repeat < 2; ++repeat) {
    const auto turn = pacer.admit("10.0.0.1", t0);
    EXPECT_TRUE(turn.refused);
    EXPECT_NEAR(ms(turn.wait), 1100, 1e-6);
  }
  EXPECT_EQ(pacer.requests_held(), 10u);
  // Another address has a burst of its own.
  EXPECT_EQ(pacer.admit("10.0.0.2", t0).wait, Clock::duration::zero());
  // Once the thirteen are served (1.3 s), the client has its whole burst again.
  for (int k = 0; k < 3; ++k) EXPECT_EQ(pacer.admit("10.0.0.1", t0 + milliseconds(1300)).wait, Clock::duration::zero()) << k;
  EXPECT_NEAR(ms(pacer.admit("10.0.0.1", t0 + milliseconds(1300)).wait), 100, 1e-6);
}

TEST(ClientPacer, AClientAtTheRateIsNeverHeld) {
  service::ClientPacer pacer(ten_a_second(1));
  for (int k = 0; k < 50; ++k) EXPECT_EQ(pacer.admit("c", Clock::time_point{} + milliseconds(100 * k)).wait, Clock::duration::zero()) << k;
  // Twice the rate: each request waits 50 ms more than the one before it would have.
  service::ClientPacer twice(ten_a_second(1));
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(ms(twice.admit("c", Clock::time_point{} + milliseconds(50 * k)).wait), 50.0 * k, 1e-6) << k;
}

TEST(ClientPacer, OffAtRateZeroAndRefusesSettingsItCannotKeep) {
  service::ClientPacer off({0, 1, std::chrono::seconds(0)});
  EXPECT_FALSE(off.paces());
  for (int k = 0; k < 1000; ++k) EXPECT_FALSE(off.admit("c", Clock::time_point{}).refused);
  EXPECT_EQ(off.clients_tracked(), 0u);
  EXPECT_THROW(service::ClientPacer({-1, 1, std::chrono::seconds(1)}), std::invalid_argument);
  EXPECT_THROW(service::ClientPacer({10, 0.5, std::chrono::seconds(1)}), std::invalid_argument);
  EXPECT_THROW(service::ClientPacer({10, 1, -std::chrono::seconds(1)}), std::invalid_argument);
  EXPECT_THROW(service::ClientPacer({std::nan(""), 1, std::chrono::seconds(1)}), std::invalid_argument);
  // Past these the clock's nanoseconds would overflow (1 / rate or (burst - 1) / rate beyond 292 years).
  EXPECT_THROW(service::ClientPacer({1e-9, 1, std::chrono::seconds(1)}), std::invalid_argument);
  EXPECT_THROW(service::ClientPacer({0.1, 1e9, std::chrono::seconds(1)}), std::invalid_argument);
  EXPECT_THROW(service::ClientPacer({10, INFINITY, std::chrono::seconds(1)}), std::invalid_argument);
  EXPECT_NO_THROW(service::ClientPacer({service::ClientPacer::kMinRate, service::ClientPacer::kMaxBurst, std::chrono::seconds(1)}));
}

TEST(ClientPacer, ForgetsClientsWhoseBurstIsWholeAgain) {
  service::ClientPacer pacer(ten_a_second(1));
  const Clock::time_point t0{};
  for (int k = 0; k < 5000; ++k) pacer.admit("old-" + std::to_string(k), t0);
  EXPECT_EQ(pacer.clients_tracked(), 5000u);  // still owed their interval: none forgotten
  // An hour later: when the map reaches 8,192 entries the 5,000 idle ones are dropped.
  for (int k = 0; k < 4000; ++k) pacer.admit("new-" + std::to_string(k), t0 + std::chrono::hours(1));
  EXPECT_EQ(pacer.clients_tracked(), 4000u);
}

TEST(ClientPacer, TheServerHoldsThenRefusesAClientPastItsRate) {
  service::ServiceLimits limits;
  limits.pacing = {0.001, 2, std::chrono::seconds(0)};  // two requests, then one every 1000 s
  TestServer server(fresh_dir("pacing"), 16, 1, limits);
  auto c = server.client();
  EXPECT_EQ(c.Get("/health")->status, 200);
  EXPECT_EQ(c.Get("/jobs")->status, 200);
  const auto refused = c.Get("/jobs");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 429);
  EXPECT_EQ(refused->get_header_value("Content-Type"), "application/problem+json");
  const long retry = std::stol(refused->get_header_value("Retry-After"));
  EXPECT_GE(retry, 990);  // 1000 s less the moments between the requests
  EXPECT_LE(retry, 1000);
  const auto problem = nlohmann::json::parse(refused->body);
  EXPECT_EQ(problem["status"], 429);
  EXPECT_NE(problem["detail"].get<std::string>().find("--client-rate"), std::string::npos) << problem.dump();

  // Past the burst a request is held for its turn, then served, not refused: at 4 a second with
  // no burst, the second of two requests made one after the other is held (unless it came a
  // quarter of a second after the first was let in).
  limits.pacing = {4, 1, std::chrono::seconds(5)};
  TestServer held(fresh_dir("pacing-held"), 16, 1, limits);
  auto h = held.client();
  for (int k = 0; k < 2; ++k) EXPECT_EQ(h.Get("/health")->status, 200) << k;
  EXPECT_EQ(held.api().pacer().requests_held(), 1u);
}
