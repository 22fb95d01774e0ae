#pragma once
// Post-processing of a uniformly sampled pressure-sensor series: the low-pass filter served
// beside the raw series, and the noise figure reported beside its peak.
#include <optional>
#include <vector>

namespace dambreak {

// Second-order Butterworth low-pass at cutoff_hz (bilinear transform with pre-warping), run
// forward then backward (zero phase, fourth-order magnitude: -6 dB at the cut-off). Dry samples
// (nullopt) count as zero load while filtering and stay dry in the output. Needs cutoff_hz below
// the Nyquist frequency 0.5 / dt.
std::vector<std::optional<double>> low_pass(const std::vector<std::optional<double>>& series, double dt, double cutoff_hz);

// Centred running mean over `window` seconds (dry samples as zero).
std::vector<double> running_mean(const std::vector<std::optional<double>>& series, double dt, double window);

struct SensorFigures {
  std::optional<double> impact_t;  // first sample whose pressure reaches `impact_level`
  double peak = 0;                  // highest sample
  double noise_rms = 0;             // RMS of the series minus its 10 ms running mean, after the impact;
                                    // NaN unless the samples are evenly spaced
};
SensorFigures sensor_figures(const std::vector<double>& t, const std::vector<std::optional<double>>& series, double impact_level);

}  // namespace dambreak
