#pragma once
// Which OpenMP runtime this process loaded (GCC's libgomp by default, LLVM's libomp with
// -DDAMBREAK_OPENMP_RUNTIME=llvm; CMakeLists.txt says when each pays): LLVM's defines
// __kmpc_fork_call, libgomp does not. Asked of the loader, not of the build, so that it stays true
// under LD_PRELOAD.
#include <dlfcn.h>

namespace dambreak {

inline const char* openmp_runtime() {
#ifdef _OPENMP
  return dlsym(RTLD_DEFAULT, "__kmpc_fork_call") != nullptr ? "LLVM libomp" : "GNU libgomp";
#else
  return "none (built without OpenMP)";
#endif
}

}  // namespace dambreak
