#include "server/service/client_pacer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace dambreak::service {

namespace {
constexpr std::size_t kFirstSweep = 4096;  // clients tracked before idle ones are forgotten

ClientPacer::Clock::duration seconds(double s) {
  return std::chrono::duration_cast<ClientPacer::Clock::duration>(std::chrono::duration<double>(s));
}
}  // namespace

void check_pacing(const PacerSettings& s) {
  using P = ClientPacer;
  if (!(s.rate == 0 || (s.rate >= P::kMinRate && s.rate <= P::kMaxRate)) || !(s.burst >= 1 && s.burst <= P::kMaxBurst) ||
      s.longest_hold < P::Clock::duration::zero())
    throw std::invalid_argument("client pacing needs a rate of 0 (off) or 0.001 to 1e6 requests a second (--client-rate), not " + std::to_string(s.rate) +
                                ", and a burst of 1 to 1e6 (--client-burst), not " + std::to_string(s.burst));
}

ClientPacer::ClientPacer(PacerSettings settings) : settings_(settings), sweep_at_(kFirstSweep) {
  check_pacing(settings_);
  if (paces()) interval_ = seconds(1 / settings_.rate), tolerance_ = seconds((settings_.burst - 1) / settings_.rate);
}

ClientPacer::Turn ClientPacer::admit(const std::string& client, Clock::time_point now) {
  if (!paces()) return {};
  std::lock_guard lock(mutex_);
  const auto it = due_.try_emplace(client, now).first;  // a new client is due now: never held
  const Clock::time_point due = std::max(it->second, now);
  const Clock::duration hold = std::max(due - tolerance_ - now, Clock::duration::zero());
  if (hold > settings_.longest_hold) return {hold, true};
  it->second = due + interval_;
  held_ += hold > Clock::duration::zero();
  if (due_.size() >= sweep_at_) forget_idle(now);
  return {hold, false};
}

void ClientPacer::forget_idle(Clock::time_point now) {
  // A client whose theoretical arrival time has passed has its whole burst again: forgetting it
  // changes nothing. Sweeping again only once the map has doubled keeps admit() O(1) amortised.
  std::erase_if(due_, [now](const auto& entry) { return entry.second <= now; });
  sweep_at_ = std::max(kFirstSweep, 2 * due_.size());
}

std::size_t ClientPacer::requests_held() const {
  std::lock_guard lock(mutex_);
  return held_;
}

std::size_t ClientPacer::clients_tracked() const {
  std::lock_guard lock(mutex_);
  return due_.size();
}

}  // namespace dambreak::service
