#pragma once
// A team of threads that starts parallel regions, joins them and holds barriers without a system
// call while its threads are awake: a waiting thread spins for kSpin before it sleeps on a futex,
// and a thread that releases others calls the kernel only when one of them sleeps. libgomp, which
// ran the engine's regions before, calls futex() at every fork, join and barrier, and a system
// call is dear in a virtual machine (docs/performance.md). The spin is short so that a thread whose
// partner was taken off its core soon gives its own up (libomp's spin, 200 ms by its KMP_BLOCKTIME
// default, did not).
#include <cassert>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <thread>
#include <type_traits>
#include <vector>

namespace dambreak {

class ThreadTeam {
 public:
  static constexpr std::chrono::microseconds kSpin{50};  // longer than the serial code between a step's regions

  explicit ThreadTeam(int threads);  // threads - 1 helpers; the caller of run() is member 0
  ~ThreadTeam();
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;
  int size() const { return size_; }

  // Calls body(member) once on every member, 0 on the calling thread, and returns when all have.
  // A body must not throw (an exception ends the process, as it did inside an OpenMP region:
  // the other members may still be running it) nor call run() on the same team.
  template <class F>
  void run(F&& body) {
    if (size_ == 1) return body(0);
    assert(body_ == nullptr && "ThreadTeam::run is not reentrant");
    body_ = &body;
    invoke_ = [](void* b, int member) noexcept { (*static_cast<std::remove_reference_t<F>*>(b))(member); };
    start_and_join();
    body_ = nullptr;
  }
  // Every member of the running region waits here until all have arrived.
  void barrier();

 private:
  // A generation counter threads wait on (spin, then futex); bump() calls the kernel only when
  // a waiter sleeps.
  struct Signal {
    alignas(64) std::atomic<std::uint32_t> generation{0};
    std::atomic<std::uint32_t> sleepers{0};
    void wait_past(std::uint32_t seen);
    void bump();
  };
  void start_and_join();
  void helper(int member);
  void stop_helpers();

  int size_;
  void* body_ = nullptr;
  void (*invoke_)(void*, int) = nullptr;
  bool stopping_ = false;
  Signal region_;                          // bumped to start a region
  Signal joined_;                          // bumped by the last helper to finish a region
  alignas(64) std::atomic<int> running_{0};  // helpers still in the region
  Signal barrier_;
  alignas(64) std::atomic<int> arrived_{0};
  std::vector<std::thread> helpers_;
};

}  // namespace dambreak
