#pragma once
// The engine's parallel regions: run on a ThreadTeam (thread_team.hpp) whose size is the OpenMP
// setting of the thread that built it (OMP_NUM_THREADS, omp_set_num_threads), or 1 in a build
// without OpenMP (the ThreadSanitizer and fuzzing builds).
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/parallel/thread_team.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dambreak {

// Below this many particles an O(N) pass (sorting, the equation of state, the integrator's
// update, the guard) runs on one thread: starting a team costs more than it saves (measured on
// Martin & Moyce's 1,868 particles: docs/performance.md).
inline constexpr long kParallelMin = 4096;

inline int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Sets the size of the teams the calling thread's simulations are built with (each thread keeps its own).
inline void set_max_threads(int n) {
#ifdef _OPENMP
  omp_set_num_threads(n);
#else
  (void)n;
#endif
}

// The threads each of `workers` jobs running at once gets, so that together they do not
// outnumber this process's threads (at least one each): two paper-case jobs at once on two cores
// finish sooner as a batch on one thread each than on two threads each (measured: docs/service.md).
inline int threads_per_worker(int workers) { return workers > 1 ? std::max(1, max_threads() / workers) : max_threads(); }

// Which thread of a parallel region this is (index, of size) and the barrier the region's
// threads share; the default one is a thread alone (index 0 of 1).
class TeamMember {
 public:
  TeamMember() = default;
  TeamMember(ThreadTeam& team, int index) : team_(&team), index_(index), size_(team.size()) {}
  int index() const { return index_; }
  int size() const { return size_; }
  void barrier() const {  // every thread of the region waits here for the others
    if (team_) team_->barrier();
  }

 private:
  ThreadTeam* team_ = nullptr;
  int index_ = 0, size_ = 1;
};

// The threads a region on `team` has (1 without a team): the size of per-thread buffers.
inline int team_size(const ThreadTeam* team) { return team ? team->size() : 1; }

// Runs body(member) on every thread of `team` when `parallel`, else once on this thread (and
// always so without a team: a component built without one runs serially).
template <class F>
void parallel_region(ThreadTeam* team, bool parallel, F&& body) {
  if (!parallel || !team || team->size() == 1) return body(TeamMember{});
  team->run([&](int index) { body(TeamMember(*team, index)); });
}

// One value per thread of a region, each on a cache line of its own (the threads write theirs at
// once), folded in member order after the region: the region's reductions.
template <class T>
class PerThread {
 public:
  void reset(const ThreadTeam* team, const T& start) { slots_.assign(static_cast<std::size_t>(team_size(team)), Slot{start}); }
  T& operator[](const TeamMember& m) { return slots_[static_cast<std::size_t>(m.index())].value; }
  template <class Merge>
  T fold(T sum, Merge&& merge) const {
    for (const Slot& s : slots_) sum = merge(sum, s.value);
    return sum;
  }

 private:
  struct alignas(64) Slot {
    T value;
  };
  std::vector<Slot> slots_;
};

struct Stretch {
  std::int64_t begin, end;
};
// A member's share of [0, n) (all of it for a thread alone): the same on every pass, so a pass
// may read, without a barrier, what an earlier one wrote on this thread's stretch.
inline Stretch own_stretch(std::int64_t n, const TeamMember& m) {
  const std::int64_t threads = m.size(), t = m.index();
  return {n * t / threads, n * (t + 1) / threads};
}

// Calls f(begin, end) on stretches that cover [0, n): one per thread of the team when n >= parallel_min,
// else the whole of it on this thread. f's own loop is then a plain function loop, which GCC
// vectorises.
template <class F>
void for_each_stretch(ThreadTeam* team, std::int64_t n, F&& f, std::int64_t parallel_min = kParallelMin) {
  parallel_region(team, n >= parallel_min, [&](const TeamMember& m) {
    const Stretch s = own_stretch(n, m);
    f(s.begin, s.end);
  });
}

// Calls f(i) for every i in [0, n) on the team's threads, chunks of `chunk` dealt round robin
// (OpenMP's schedule(static, chunk)): for neighbour sums whose cost varies along the store, at
// any size.
template <class F>
void for_each_dealt(ThreadTeam* team, std::int64_t n, std::int64_t chunk, F&& f) {
  parallel_region(team, true, [&](const TeamMember& m) {
    for (std::int64_t lo = chunk * m.index(); lo < n; lo += chunk * m.size())
      for (std::int64_t i = lo, hi = std::min(n, lo + chunk); i < hi; ++i) f(i);
  });
}

}  // namespace dambreak
