#pragma once
// A one-line progress bar on stderr: simulated time, steps, ETA.
#include <cstdio>

#include "engine/sim/simulation.hpp"

namespace dambreak::cli {

inline void print_progress(const Progress& p, std::FILE* out = stderr) {
  const double frac = p.t_end > 0 ? p.t / p.t_end : 1.0;
  const int width = 30, filled = static_cast<int>(frac * width + 0.5);
  char bar[width + 1];
  for (int i = 0; i < width; ++i) bar[i] = i < filled ? '#' : '.';
  bar[width] = '\0';
  const double eta = frac > 0 ? p.wall_seconds * (1 - frac) / frac : 0;
  std::fprintf(out, "\r[%s] t = %.4f / %.4f s  steps %ld  wall %.1f s  ETA %.1f s ", bar, p.t, p.t_end, p.steps, p.wall_seconds, eta);
  if (frac >= 1) std::fprintf(out, "\n");
  std::fflush(out);
}

}  // namespace dambreak::cli
