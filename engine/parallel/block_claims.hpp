#pragma once
// Blocks of a parallel loop handed out own share first: thread t of a team of T runs the blocks
// [count t / T, count (t + 1) / T) in order, the stretch of particles that its O(N) passes
// (own_stretch, threads.hpp) wrote and whose data sit in its core's cache, then takes what is
// left of the other threads' shares from their far ends. A core slowed for a moment (by another
// job or an HTTP request) still does not hold the other at the barrier, as with a dynamic
// schedule, but each block runs where its data are: under a dynamic schedule half of each
// thread's blocks read particles the other core had written, and the two threads spent much
// longer in the blocks than one thread alone; own share first comes close to one thread alone
// (measured: docs/performance.md).
// Each block is claimed once (an atomic exchange): an owner stops at the first block a thief has
// claimed and a thief at the first one its owner (or an earlier thief) has, so an owner's blocks
// are a prefix of its share and the thieves' a suffix.
#include <atomic>
#include <cstdint>
#include <memory>

#include "engine/parallel/threads.hpp"

namespace dambreak {

class BlockClaims {
 public:
  // Outside the parallel region, before each run().
  void reset(std::size_t count) {
    if (count != count_) claimed_ = std::make_unique<std::atomic<bool>[]>(count), count_ = count;
    for (std::size_t b = 0; b < count; ++b) claimed_[b].store(false, std::memory_order_relaxed);
  }

  // By every member of a parallel region (or a thread alone): calls f(b) once for every block b,
  // on some thread of the team. The caller's barrier after it orders the blocks' writes.
  template <class F>
  void run(const TeamMember& member, F&& f) {
    const auto threads = static_cast<std::size_t>(member.size()), t = static_cast<std::size_t>(member.index());
    auto claim = [&](std::size_t b) { return !claimed_[b].exchange(true, std::memory_order_relaxed); };
    for (std::size_t b = begin(t, threads); b < begin(t + 1, threads) && claim(b); ++b) f(b);
    for (std::size_t k = 1; k < threads; ++k) {
      const std::size_t u = (t + k) % threads;
      for (std::size_t b = begin(u + 1, threads); b-- > begin(u, threads) && claim(b);) f(b);
    }
  }

 private:
  std::size_t begin(std::size_t t, std::size_t threads) const { return count_ * t / threads; }
  std::unique_ptr<std::atomic<bool>[]> claimed_;
  std::size_t count_ = 0;
};

}  // namespace dambreak
