#pragma once
// Hot loops built for several vector ISAs and chosen by the CPU at load time (GCC's target_clones:
// an ifunc resolver picks the clone once). Only in a portable build (DAMBREAK_NATIVE=OFF, the
// Docker image's): a native build is already compiled for its CPU. The portable build otherwise
// runs SSE2's two doubles a vector where AVX2 has four and AVX-512 eight.
#if defined(DAMBREAK_VECTOR_DISPATCH) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define DAMBREAK_CLONES_BY_CPU 1
#define DAMBREAK_VECTOR_CLONES __attribute__((target_clones("default", "arch=x86-64-v3", "arch=x86-64-v4")))
#else
#define DAMBREAK_CLONES_BY_CPU 0
#define DAMBREAK_VECTOR_CLONES
#endif

namespace dambreak {

// The vector ISA the hot loops run on here: what the build targets, or in a dispatching build
// the clone this CPU gets.
inline const char* vector_isa() {
#if DAMBREAK_CLONES_BY_CPU
  __builtin_cpu_init();  // the resolver's choice: the best clone whose instruction set this CPU has
  if (__builtin_cpu_supports("x86-64-v4")) return "AVX-512 (x86-64-v4 clone, chosen at run time)";
  if (__builtin_cpu_supports("x86-64-v3")) return "AVX2 (x86-64-v3 clone, chosen at run time)";
  return "SSE2 (default clone, chosen at run time)";
#elif defined(__AVX512F__)
  return "AVX-512";
#elif defined(__AVX2__)
  return "AVX2";
#else
  return "SSE2";
#endif
}

}  // namespace dambreak
