#pragma once
// Small ensembles of one case: the same run with dx moved by a few 1e-7 of itself, so that a
// chaotic measure (an impact peak, the lowest sample after it) is given with its spread, and no
// scheme is chosen on one lucky run.
#include <vector>

namespace dambreak::orchestration {

// The spacings of an ensemble of `members` runs about dx: dx (1 + k 1e-7), k = 0 .. members - 1.
// The first is dx itself.
std::vector<double> ensemble_spacings(double dx, int members);

// Mean, lowest and highest of the finite values (NaN where none is finite), and how many there were.
struct Spread {
  double mean, low, high;
  int count = 0;
};
Spread spread_of(const std::vector<double>& values);

}  // namespace dambreak::orchestration
