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

std::span<const PressureRecord> spheric_test2_pressure_sensors() {
  // P1-P4 on the face the flow meets (x = 2.3955 m) at heights 0.021-0.141 m, P5-P8 on the top
  // (0.161 m) from x = 2.4165 m, 0.529 and 0.471 m across (GPUSPH's Spheric2LJ places).
  static const PressureRecord sensors[] = {{"P1", {2.3955, 0.021, 0.529}, kP1}, {"P2", {2.3955, 0.061, 0.529}, kP2},
                                           {"P3", {2.3955, 0.101, 0.529}, kP3}, {"P4", {2.3955, 0.141, 0.529}, kP4},
                                           {"P5", {2.4165, 0.161, 0.471}, kP5}, {"P6", {2.4565, 0.161, 0.471}, kP6},
                                           {"P7", {2.4965, 0.161, 0.471}, kP7}, {"P8", {2.5365, 0.161, 0.471}, kP8}};
  return sensors;
}

std::span<const double> spheric_test2_pressure_times() { return kPressureT; }

LoadFigures load_figures(std::span<const double> t, std::span<const double> p) {
  LoadFigures f;
  std::size_t rise = 0;
  while (rise < p.size() && !(p[rise] >= kLoadRise)) ++rise;
  if (rise == p.size()) return f;
  f.rise_t = t[rise], f.peak = p[rise], f.peak_t = t[rise];
  double sum = 0;
  std::size_t n = 0, k = rise;
  for (; k < p.size() && t[k] <= f.rise_t + kLoadMeanOver + 1e-9; ++k) {
    if (t[k] <= f.rise_t + kFirstPeakWithin + 1e-9 && p[k] > f.peak) f.peak = p[k], f.peak_t = t[k];
    sum += p[k], ++n;
  }
  if (k < p.size()) f.mean = sum / static_cast<double>(n);  // the series outlasts the span
  return f;
}

}  // namespace dambreak
