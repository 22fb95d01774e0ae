#pragma once
// Thread count and index of the OpenMP team, or 1 and 0 in a build without OpenMP (the
// ThreadSanitizer and fuzzing builds, where libgomp's uninstrumented runtime would mislead).
#include <algorithm>
#include <cstdint>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace dambreak {

// Below this many particles an O(N) pass (sorting, the equation of state, the integrator's
// update, the guard) runs on one thread: starting a team costs more than it saves (measured:
// Martin & Moyce's 1,868 particles ran 1.8x slower with those passes parallel).
inline constexpr long kParallelMin = 4096;

inline int max_threads() {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

// Sets the calling thread's team for the parallel regions it starts (each thread keeps its own).
inline void set_max_threads(int n) {
#ifdef _OPENMP
  omp_set_num_threads(n);
#else
  (void)n;
#endif
}

// The threads each of `workers` jobs running at once gets, so that together they do not
// outnumber this process's threads (at least one each): two paper-case jobs at once on two cores
// took 16.0-16.9 s as a batch on one thread each, 19.2-20.9 s on two threads each.
inline int threads_per_worker(int workers) { return workers > 1 ? std::max(1, max_threads() / workers) : max_threads(); }

inline int team_size() {  // threads of the current parallel region (1 outside one)
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

inline int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

struct Stretch {
  std::int64_t begin, end;
};
// The calling thread's share of [0, n) in a team (all of it outside one): the same on every
// pass, so a pass may read, without a barrier, what an earlier one wrote on this thread's stretch.
inline Stretch own_stretch(std::int64_t n) {
  const std::int64_t threads = team_size(), t = thread_index();
  return {n * t / threads, n * (t + 1) / threads};
}

// Calls f(begin, end) on stretches that cover [0, n): one per thread of a team when n >= parallel_min,
// else the whole of it on this thread. f's own loop is then a plain function loop, which GCC
// vectorises (a 'parallel for simd' loop with an if clause ran unvectorised on one thread).
template <class F>
void for_each_stretch(std::int64_t n, F&& f, std::int64_t parallel_min = kParallelMin) {
#pragma omp parallel if (n >= parallel_min)
  {
    const Stretch s = own_stretch(n);
    f(s.begin, s.end);
  }
}

}  // namespace dambreak
