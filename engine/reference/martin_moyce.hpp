#pragma once
// Martin & Moyce (1952), Phil. Trans. R. Soc. A 244:312-324, Table 2: surge front of a 2D water
// column a wide and 2a high (a = 2.25 in = 0.05715 m) on a dry floor. T = t sqrt(2 g / a),
// Z = z / a from the back wall. Their clock is not the release instant (T = 1.19 at Z = 1.44 by
// construction), so a comparison fits a clock shift first. Data as in ../shared/reference/.
#include <span>
#include <vector>

namespace dambreak {

struct FrontPoint {
  double t_star, z_star;  // T, Z
};

std::span<const FrontPoint> martin_moyce_front();

struct ClockFit {
  double shift = 0;   // dT added to the simulation's T to match the experiment's clock
  double rms_dz = 0;  // RMS of Z_sim(T - dT) - Z_exp over the experimental points covered
  int points = 0;     // experimental points inside the simulated range
};

// Best clock shift (grid search in steps of 0.005 over [0, max_shift]) of a simulated front Z(T).
ClockFit fit_clock_shift(const std::vector<FrontPoint>& simulated, double max_shift = 0.6);

}  // namespace dambreak
