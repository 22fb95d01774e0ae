#pragma once
// The dam break over a triangular bottom sill (Hiver 2000, EU CADAM; set up as in Zhou, Causon,
// Mingham & Ingram 2004, J. Hydraul. Eng. 130(4):332): a 38 m flume closed at both ends, 0.75 m of
// still water behind a gate at x = 15.5 m, a symmetric sill 0.4 m high from x = 25.5 to 31.5 m, a
// still pool beyond it with its surface at 0.15 m. Water depth above the local bed at four gauges,
// digitised from published plots (../shared/reference/, README there): not the original records.
#include <span>
#include <vector>

#include "engine/reference/martin_moyce.hpp"

namespace dambreak {

struct SillGauge {
  const char* name;
  double x;  // [m] along the flume
  std::span<const FrontPoint> data;  // (t [s], depth [m])
};
std::span<const SillGauge> hiver_sill_gauges();  // G4, G10, G13, G20

// The front has reached a gauge when its depth first stands this far above the depth it started at.
inline constexpr double kSillArrivalRise = 0.02;  // [m]

struct SillGaugeFit {
  double rms_depth = NAN;  // RMS of depth_sim - depth_exp at the digitised points up to `until` that the run covers [m]
  int points = 0;
  double arrival_sim = NAN, arrival_exp = NAN;  // [s]; NaN where the depth never rises so far
};
// The simulated series is (t, depth) in time order; initial_depth is the gauge's depth at t = 0.
SillGaugeFit compare_sill_gauge(const SillGauge& gauge, const std::vector<FrontPoint>& simulated, double initial_depth, double until = 40.0);

}  // namespace dambreak
