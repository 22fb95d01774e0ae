#pragma once
// Water depth at a gauge, simulated against measured: the RMS of the difference at the measured
// points the run covers, and when the front arrives in each (the same rule on both). Used for
// the triangular sill's gauges (hiver_sill.hpp) and SPHERIC test 2's (spheric_test2.hpp).
#include <cmath>
#include <span>
#include <vector>

#include "engine/reference/martin_moyce.hpp"

namespace dambreak {

struct DepthGauge {
  const char* name;
  double x, z;  // [m] along the tank; across it (3D; 0 in 2D)
  std::span<const FrontPoint> data;  // (t [s], depth [m])
};

// The front has reached a gauge when its depth first stands this far above the depth it started at.
inline constexpr double kArrivalRise = 0.02;  // [m]

struct GaugeFit {
  double rms_depth = NAN;  // RMS of depth_sim - depth_exp at the measured points up to `until` that the run covers [m]
  int points = 0;
  double arrival_sim = NAN, arrival_exp = NAN;  // [s]; NaN where the depth never rises so far
};
// The simulated series is (t, depth) in time order; initial_depth is the gauge's depth at t = 0.
GaugeFit compare_gauge(const DepthGauge& gauge, const std::vector<FrontPoint>& simulated, double initial_depth, double until);

}  // namespace dambreak
