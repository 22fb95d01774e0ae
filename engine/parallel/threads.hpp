#pragma once
// Thread count and index of the OpenMP team, or 1 and 0 in a build without OpenMP (the
// ThreadSanitizer and fuzzing builds, where libgomp's uninstrumented runtime would mislead).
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

// Calls f(begin, end) on stretches that cover [0, n): one per thread of a team when n >= kParallelMin,
// else the whole of it on this thread. f's own loop is then a plain function loop, which GCC
// vectorises (a 'parallel for simd' loop with an if clause ran unvectorised on one thread).
template <class F>
void for_each_stretch(std::int64_t n, F&& f) {
#pragma omp parallel if (n >= kParallelMin)
  {
    const std::int64_t threads = team_size(), t = thread_index();
    f(n * t / threads, n * (t + 1) / threads);
  }
}

}  // namespace dambreak
