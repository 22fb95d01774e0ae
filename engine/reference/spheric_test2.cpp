#include "engine/reference/spheric_test2.hpp"

namespace dambreak {

namespace {
#include "engine/reference/spheric_test2_records.inc"
}  // namespace

std::span<const DepthGauge> spheric_test2_gauges() {
  // Kleefsman's positions: H1 x = 2.724, H2 2.228, H3 1.732, H4 0.582 m, all mid-width.
  static const DepthGauge gauges[] = {{"H1", 2.724, 0.5, kH1}, {"H2", 2.228, 0.5, kH2}, {"H3", 1.732, 0.5, kH3}, {"H4", 0.582, 0.5, kH4}};
  return gauges;
}

}  // namespace dambreak
