#pragma once
// SPHERIC benchmark test 2 (Kleefsman et al. 2005, J. Comput. Phys. 206:363; MARIN): a 3D dam
// break in a 3.22 x 1.0 x 1.0 m tank, 0.55 m of water 1.228 m long against the wall at x = 0,
// released onto a dry floor and a box 0.161 x 0.161 m, 0.403 m across, at x = 2.3955 m. The water
// heights H1-H4 measured on vertical lines across the tank's middle, and the pressures P1-P8 on
// the box, from the SPHERIC sheet's records (../shared/reference/spheric_test2_kleefsman2005.csv):
// the heights every 10th record to 6 s, the pressures every record to 4 s.
// In this engine's axes (y up, z across) the experiment's y is z and its z is y.
#include <cmath>
#include <span>

#include "engine/geometry/point.hpp"
#include "engine/reference/gauge_fit.hpp"

namespace dambreak {

std::span<const DepthGauge> spheric_test2_gauges();  // H1 (behind the box), H2, H3, H4 (in the reservoir)
inline constexpr double kSphericTest2Until = 6.0;    // [s]: the comparison's span

// A pressure sensor: its point on the box and the measured gauge pressure [Pa] at each of
// spheric_test2_pressure_times().
struct PressureRecord {
  const char* name;
  Point3 at;
  std::span<const double> p;
};
std::span<const PressureRecord> spheric_test2_pressure_sensors();  // P1-P4 up the front face, P5-P8 along the top
std::span<const double> spheric_test2_pressure_times();            // [s], about 1 kHz to 4 s

// A sensor's first load, by one rule on the simulated and the measured series: the rise is the
// first sample at or above kLoadRise, the first peak the highest sample within kFirstPeakWithin
// after it, and the mean the mean of the samples over kLoadMeanOver from the rise (NaN where the
// series ends before that span does). The rise level is the lowest that dates P5-P8's first load
// at 1.44-1.49 s, as Kleefsman's figures show it: at 300-540 Pa their records carry isolated
// spikes 0.2-0.4 s before the water reaches the top.
inline constexpr double kLoadRise = 1000;         // [Pa]
inline constexpr double kFirstPeakWithin = 0.1;   // [s]
inline constexpr double kLoadMeanOver = 2.0;      // [s]
struct LoadFigures {
  double rise_t = NAN, peak = NAN, peak_t = NAN, mean = NAN;
};
LoadFigures load_figures(std::span<const double> t, std::span<const double> p);
struct LoadFit {
  LoadFigures sim, exp;
};

// The experiment's geometry, which a case compared with it must keep.
struct SphericTest2Geometry {
  static constexpr double tank_length = 3.22, tank_width = 1.0, water_length = 1.228, water_depth = 0.55;
  static constexpr double box_x = 2.3955, box_length = 0.161, box_height = 0.161, box_z_min = 0.2985, box_z_max = 0.7015;
};

}  // namespace dambreak
