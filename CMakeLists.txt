cmake_minimum_required(VERSION 3.22)
project(dambreak LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(DAMBREAK_NATIVE "Tune for the build machine's CPU (-march=native)" ON)
if(DAMBREAK_NATIVE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  add_compile_options(-march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Masked AVX-512 epilogues: the neighbour loops are short (a few dozen particles per row of cells).
    add_compile_options(--param=vect-partial-vector-usage=2)
  endif()
elseif(CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  # Portable: the pair sums are built for SSE2, x86-64-v3 (AVX2) and x86-64-v4 (AVX-512), and the
  # CPU picks at load time (engine/parallel/vector_dispatch.hpp; `dambreak bench` says which).
  add_compile_definitions(DAMBREAK_VECTOR_DISPATCH)
  add_compile_options(--param=vect-partial-vector-usage=2)
endif()

# Sanitizer builds (see CMakePresets.json): e.g. -DDAMBREAK_SANITIZE=address,undefined or thread.
set(DAMBREAK_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list")
# -g1 (line tables: reports keep file and line) rather than -g: the full debug info makes the
# ASan + UBSan build of the largest files (sph_rates.cpp, http_api.cpp) markedly slower to compile
# (measured: docs/performance.md).
# ThreadSanitizer leaves the engine out (it is added after engine/ below) but for its thread team
# (engine/CMakeLists.txt): in that build without OpenMP each simulation's team is the one thread
# that owns it, so what TSan is for (the workers, queue, stores and HTTP threads, and the team in
# thread_team_test) is instrumented, and the service tests' simulations run at full speed.
set(sanitize_flags -fsanitize=${DAMBREAK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all -g1)
if(DAMBREAK_SANITIZE)
  add_link_options(-fsanitize=${DAMBREAK_SANITIZE})
  if(NOT DAMBREAK_SANITIZE STREQUAL "thread")
    add_compile_options(${sanitize_flags})
  endif()
endif()
# libFuzzer targets on the case parser and the whole request path (clang only): -DDAMBREAK_FUZZ=ON
# with clang++. Every library is built with coverage and ASan + UBSan, so that the fuzzers see
# and check the code they drive, not only their own file.
option(DAMBREAK_FUZZ "Build the fuzzers (needs clang)" OFF)
if(DAMBREAK_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)
# sqrt without errno: no hidden branch in the neighbour loops, which then vectorise. No trapping
# floating-point operations either (nothing here enables FP traps): a conditional multiply may
# then run on every lane, which is what lets the neighbour loops vectorise without AVX-512's masks
# (on x86-64-v3 and on SSE2; GCC's report on them said "tree could trap ... control flow in loop").
add_compile_options(-fno-math-errno -fno-trapping-math)

# The engine's parallel passes run on a thread team of its own (engine/parallel/thread_team.hpp);
# OpenMP gives its size (OMP_NUM_THREADS, and omp_set_num_threads for each job's share) and the
# simd pragmas. Off for the ThreadSanitizer and fuzz builds (one thread there); the simd pragmas
# still apply. The team replaced libgomp's regions, whose fork, join and barrier each make a futex
# system call, dear in a virtual machine; LLVM's libomp, the option before it, spins at a barrier
# for 200 ms (its KMP_BLOCKTIME default), which with 8 clients polling a running job back to back
# slowed the job several times over (measured: docs/performance.md).
find_package(Threads REQUIRED)
option(DAMBREAK_OPENMP "Take the thread count from OpenMP (OMP_NUM_THREADS); off: one thread" ON)
add_library(dambreak_openmp INTERFACE)
target_link_libraries(dambreak_openmp INTERFACE Threads::Threads)
if(DAMBREAK_OPENMP)
  find_package(OpenMP REQUIRED)
  target_link_libraries(dambreak_openmp INTERFACE OpenMP::OpenMP_CXX)
else()
  add_compile_options(-fopenmp-simd -Wno-unknown-pragmas)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
# PostgreSQL's C client (Debian libpq-dev): the job store several servers share (--store postgresql://...).
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)

add_subdirectory(engine)
# Sanitizer and fuzz builds: -O1 for everything but the engine. The engine keeps -O3, so the
# long physics tests run at the same speed under the sanitizers; the JSON, HTTP and test code
# compiles much faster (measured: docs/performance.md).
if(DAMBREAK_SANITIZE OR DAMBREAK_FUZZ)
  add_compile_options(-O1)
endif()
if(DAMBREAK_SANITIZE STREQUAL "thread")
  add_compile_options(${sanitize_flags})
endif()
add_subdirectory(api)
add_subdirectory(orchestration)
add_subdirectory(server)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
