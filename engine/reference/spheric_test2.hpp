#pragma once
// SPHERIC benchmark test 2 (Kleefsman et al. 2005, J. Comput. Phys. 206:363; MARIN): a 3D dam
// break in a 3.22 x 1.0 x 1.0 m tank, 0.55 m of water 1.228 m long against the wall at x = 0,
// released onto a dry floor and a box 0.161 x 0.161 m, 0.403 m across, at x = 2.3955 m. The water
// heights H1-H4 measured on vertical lines across the tank's middle, from the SPHERIC sheet's
// records (../shared/reference/spheric_test2_kleefsman2005.csv), every 10th record to 6 s.
// In this engine's axes (y up, z across) the experiment's y is z and its z is y.
#include <span>

#include "engine/reference/gauge_fit.hpp"

namespace dambreak {

std::span<const DepthGauge> spheric_test2_gauges();  // H1 (behind the box), H2, H3, H4 (in the reservoir)
inline constexpr double kSphericTest2Until = 6.0;    // [s]: the comparison's span

// The experiment's geometry, which a case compared with it must keep.
struct SphericTest2Geometry {
  static constexpr double tank_length = 3.22, tank_width = 1.0, water_length = 1.228, water_depth = 0.55;
  static constexpr double box_x = 2.3955, box_length = 0.161, box_height = 0.161, box_z_min = 0.2985, box_z_max = 0.7015;
};

}  // namespace dambreak
