#pragma once
// Paces each client address to a steady request rate, so that clients polling without pause
// cannot take the cores from the running simulations: the rate is a generic cell rate
// algorithm's (ITU-T I.371, the "virtual scheduling" form), a burst passes at once, and a
// request past the rate is held (the thread sleeps, using no CPU) until its turn. A client that
// would wait longer than `longest_hold` is refused instead (429, Retry-After).
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>
#include <unordered_map>

namespace dambreak::service {

struct PacerSettings;
// Throws std::invalid_argument, naming --client-rate and --client-burst, unless the rate is 0 or
// in [0.001, 1e6] a second and the burst in [1, 1e6] (bounds that keep every time in the clock's
// range) and the hold is not negative.
void check_pacing(const PacerSettings& settings);

struct PacerSettings {
  double rate = 200;   // requests a second per client address; 0: no pacing
  double burst = 100;  // requests a client may make at once before the rate applies
  std::chrono::steady_clock::duration longest_hold = std::chrono::seconds(1);
};

class ClientPacer {
 public:
  using Clock = std::chrono::steady_clock;
  struct Turn {
    Clock::duration wait{};  // until the request's turn: held that long, or, refused, its Retry-After
    bool refused = false;    // the turn is further off than the longest hold: answer 429 now
  };
  static constexpr double kMinRate = 1e-3, kMaxRate = 1e6, kMaxBurst = 1e6;
  explicit ClientPacer(PacerSettings settings);  // check_pacing()'s exceptions
  bool paces() const { return settings_.rate > 0; }
  // The turn of a request from `client` arriving at `now`; a refused one does not count.
  Turn admit(const std::string& client, Clock::time_point now);
  std::size_t clients_tracked() const;
  std::size_t requests_held() const;  // so far

 private:
  void forget_idle(Clock::time_point now);  // clients whose burst is whole again

  PacerSettings settings_;
  Clock::duration interval_{};   // 1 / rate
  Clock::duration tolerance_{};  // (burst - 1) / rate: how far ahead of the rate a client may run
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Clock::time_point> due_;  // each client's theoretical arrival time
  std::size_t sweep_at_;
  std::size_t held_ = 0;
};

}  // namespace dambreak::service
