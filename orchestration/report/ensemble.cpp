#include "orchestration/report/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dambreak::orchestration {

std::vector<double> ensemble_spacings(double dx, int members) {
  if (members < 1) throw std::invalid_argument("an ensemble has at least one member");
  std::vector<double> out;
  for (int k = 0; k < members; ++k) out.push_back(dx * (1 + 1e-7 * k));
  return out;
}

Spread spread_of(const std::vector<double>& values) {
  Spread s{NAN, NAN, NAN, 0};
  double sum = 0;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    sum += v;
    s.low = s.count == 0 ? v : std::min(s.low, v);
    s.high = s.count == 0 ? v : std::max(s.high, v);
    ++s.count;
  }
  if (s.count > 0) s.mean = sum / s.count;
  return s;
}

}  // namespace dambreak::orchestration
