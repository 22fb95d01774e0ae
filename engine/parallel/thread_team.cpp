#include "engine/parallel/thread_team.hpp"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <stdexcept>
#include <string>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define DAMBREAK_PAUSE() _mm_pause()
#else
#define DAMBREAK_PAUSE() std::atomic_signal_fence(std::memory_order_seq_cst)
#endif

namespace dambreak {

namespace {

void futex_wait(std::atomic<std::uint32_t>& word, std::uint32_t value) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAIT_PRIVATE, value, nullptr, nullptr, 0);
}
void futex_wake_all(std::atomic<std::uint32_t>& word) {
  syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), FUTEX_WAKE_PRIVATE, INT_MAX, nullptr, nullptr, 0);
}
}  // namespace

void ThreadTeam::Signal::wait_past(std::uint32_t seen) {
  const auto until = std::chrono::steady_clock::now() + ThreadTeam::kSpin;
  for (int k = 1;; ++k) {
    if (generation.load(std::memory_order_acquire) != seen) return;
    DAMBREAK_PAUSE();
    if (k % 64 == 0 && std::chrono::steady_clock::now() > until) break;
  }
  // Dekker's pattern with bump(): either bump() sees this sleeper, or this load sees its bump.
  sleepers.fetch_add(1, std::memory_order_seq_cst);
  while (generation.load(std::memory_order_seq_cst) == seen) futex_wait(generation, seen);
  sleepers.fetch_sub(1, std::memory_order_relaxed);
}

void ThreadTeam::Signal::bump() {
  generation.fetch_add(1, std::memory_order_seq_cst);
  if (sleepers.load(std::memory_order_seq_cst) > 0) futex_wake_all(generation);
}

ThreadTeam::ThreadTeam(int threads) : size_(threads) {
  if (threads < 1) throw std::invalid_argument("a thread team needs at least one thread, not " + std::to_string(threads));
  helpers_.reserve(static_cast<std::size_t>(threads - 1));
  try {
    for (int m = 1; m < threads; ++m) helpers_.emplace_back([this, m] { helper(m); });
  } catch (...) {  // no thread to be had: stop those started, and say so to the caller
    stop_helpers();
    throw;
  }
}

ThreadTeam::~ThreadTeam() { stop_helpers(); }

void ThreadTeam::stop_helpers() {
  stopping_ = true;
  region_.bump();
  for (std::thread& t : helpers_) t.join();
}

void ThreadTeam::start_and_join() {
  const std::uint32_t joined = joined_.generation.load(std::memory_order_relaxed);
  running_.store(size_ - 1, std::memory_order_relaxed);
  region_.bump();  // releases body_, invoke_ and running_ to the helpers
  invoke_(body_, 0);
  joined_.wait_past(joined);
}

void ThreadTeam::helper(int member) {
  std::uint32_t seen = 0;
  for (;;) {
    region_.wait_past(seen);
    seen = region_.generation.load(std::memory_order_acquire);
    if (stopping_) return;
    invoke_(body_, member);
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) joined_.bump();
  }
}

void ThreadTeam::barrier() {
  const std::uint32_t seen = barrier_.generation.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
    arrived_.store(0, std::memory_order_relaxed);
    barrier_.bump();
  } else {
    barrier_.wait_past(seen);
  }
}

}  // namespace dambreak
