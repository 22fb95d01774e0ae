// The wall sensor's post-processing against closed forms: the Butterworth low-pass gain of a
// sine below, at and above the cut-off (zero phase: no lag), and the noise figure of a signal
// with a known ripple.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/observe/sensor_signal.hpp"

namespace dambreak {
namespace {

double filtered_amplitude(double f, double fc, double dt, double* lag = nullptr) {
  const int n = 20000;
  std::vector<std::optional<double>> s(n);
  for (int i = 0; i < n; ++i) s[i] = std::sin(2 * std::numbers::pi * f * i * dt);
  const auto out = low_pass(s, dt, fc);
  double amp = 0, corr_sin = 0, corr_cos = 0;
  for (int i = n / 4; i < 3 * n / 4; ++i) {  // away from the ends
    amp = std::max(amp, std::abs(*out[i]));
    corr_sin += *out[i] * std::sin(2 * std::numbers::pi * f * i * dt), corr_cos += *out[i] * std::cos(2 * std::numbers::pi * f * i * dt);
  }
  if (lag) *lag = std::atan2(corr_cos, corr_sin);  // phase of the output against the input [rad]
  return amp;
}

TEST(SensorSignal, ButterworthForwardBackwardHasTheClosedFormGainAndNoLag) {
  const double dt = 1e-4, fc = 100;
  // Forward and backward: |H|^2 = 1 / (1 + (f/fc)^4) with the pre-warped cut-off.
  auto expected = [&](double f) {
    const double r = std::tan(std::numbers::pi * f * dt) / std::tan(std::numbers::pi * fc * dt);
    return 1.0 / (1.0 + r * r * r * r);
  };
  for (double f : {10.0, 50.0, 100.0, 300.0}) {
    double lag = 0;
    EXPECT_NEAR(filtered_amplitude(f, fc, dt, &lag), expected(f), 0.01) << f << " Hz";
    EXPECT_NEAR(lag, 0.0, 0.01) << f << " Hz";
  }
  EXPECT_NEAR(filtered_amplitude(fc, fc, dt), 0.5, 0.01);  // -6 dB at the cut-off
}

TEST(SensorSignal, DrySamplesStayDryAndCountAsNoLoad) {
  std::vector<std::optional<double>> s = {std::nullopt, 1.0, 1.0, std::nullopt, 1.0};
  const auto out = low_pass(s, 0.001, 50);
  EXPECT_FALSE(out[0]);
  EXPECT_FALSE(out[3]);
  EXPECT_TRUE(out[1] && out[2] && out[4]);
}

TEST(SensorSignal, NoiseIsTheRippleAboutTheRunningMeanAfterTheImpact) {
  // Dry until 0.1 s, then 1000 Pa with a +-50 Pa ripple alternating every sample (0.5 ms).
  std::vector<double> t;
  std::vector<std::optional<double>> s;
  for (int i = 0; i < 1000; ++i) {
    t.push_back(i * 5e-4);
    if (t.back() < 0.1) s.push_back(std::nullopt);
    else s.push_back(1000.0 + (i % 2 ? 50.0 : -50.0));
  }
  const SensorFigures f = sensor_figures(t, s, 100.0);
  ASSERT_TRUE(f.impact_t);
  EXPECT_NEAR(*f.impact_t, 0.1, 1e-9);
  EXPECT_DOUBLE_EQ(f.peak, 1050.0);
  // The 10 ms window (21 samples) averages the ripple away but for one sample in 21, and the
  // first 5 ms after the dry spell see the step: a little above 50.
  EXPECT_GT(f.noise_rms, 49.0);
  EXPECT_LT(f.noise_rms, 80.0);
}

}  // namespace
}  // namespace dambreak
