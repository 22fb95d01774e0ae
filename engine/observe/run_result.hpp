#pragma once
// What a run produced. Every optional part is present only if the case asked for it.
#include <optional>
#include <string>
#include <vector>

#include "engine/observe/cavities.hpp"
#include "engine/observe/field_samplers.hpp"
#include "engine/observe/run_stats.hpp"
#include "engine/observe/sensor_signal.hpp"
#include "engine/reference/buchner.hpp"
#include "engine/reference/hiver_sill.hpp"
#include "engine/reference/martin_moyce.hpp"
#include "engine/reference/spheric_test2.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

enum class RunStatus { Running, Completed, Failed, Cancelled };

struct FrontSeries { std::vector<double> t, x; };
struct GaugeSeries {
  std::vector<double> x, t;
  std::vector<std::vector<double>> depth;  // depth[sample][gauge]
  std::vector<double> z = {};              // 3D: each gauge's z
};
struct ProbeSeries {
  std::vector<ProbePoint> points;
  std::vector<double> t;
  std::vector<std::vector<std::optional<double>>> pressure;  // [sample][probe]; nullopt: dry
};
struct HeightSeries {  // splash height or run-up: the highest water [m] against time
  std::vector<double> t, height;
};
struct WallPressureSeries {
  SensorPlacement placement = SensorPlacement::Face;
  double x = 0;             // where the sensors sit
  std::vector<double> y, t;
  double diameter = 0;      // sensor face [m]
  std::vector<std::vector<std::optional<double>>> pressure;  // [sample][height], raw
  double cutoff_hz = 0;     // > 0: `filtered` holds the series low-passed (zero-phase Butterworth, 2nd order each way)
  std::vector<std::vector<std::optional<double>>> filtered;  // [sample][height]
  std::vector<SensorFigures> summary;  // [height], of the raw series: impact at 0.1 rho0 g H (H: highest water), Pa
  double reference_pressure = 0;                             // rho0 g H [Pa], for normalising
};
struct FacePressureSeries {  // sensors on any face (FacePressureOutput)
  SensorPlacement placement = SensorPlacement::Face;
  bool three_d = false;
  std::vector<Point3> at, normal;  // each sensor's point on the face and the face's normal into the water (z = 0 in 2D)
  std::vector<Point3> read_at;     // where it reads: on the face, or 2h along the normal
  double diameter = 0;
  std::vector<double> t;
  std::vector<std::vector<std::optional<double>>> pressure;  // [sample][sensor]; nullopt: dry
};
struct CavitySeries {
  std::vector<CavitySample> samples;
};
struct EnergySeries {
  std::vector<EnergySample> samples;
  double initial_total = 0;
};

// The same comparison on the DualSPHysics validation protocol, so that it can be set beside a
// published figure: depth = the highest fluid particle within dx of x plus dx/2, on x = x_min,
// x_min + 0.05 m, ..., x_max (Ritter: only up to the exact front, 2 c0 t ahead of the dam);
// front (Ritter) = the farthest fluid particle with two others within 2 dx, plus dx/2; bore
// (Stoker) = the farthest of those points deeper than (hm + h1) / 2.
struct ProtocolComparison {
  double l1 = 0;             // mean |h - h_exact| / h0 over the points
  int points = 0;
  double front_sim = 0;      // [m]
  double front_error = 0;    // front_sim - front_exact [m]
};
struct ProfileComparison {  // one time of a closed-form comparison
  double t = 0;
  ProtocolComparison protocol;
  double l1 = 0, linf = 0;           // depth errors over the compared region, / h0
  double front_sim = 0, front_exact = 0;
  double front_error = 0;            // (front_sim - front_exact) / h0
  std::vector<double> x, depth_sim, depth_exact;
};
struct ValidationResult {
  ReferenceKind reference = ReferenceKind::Ritter;
  double h0 = 0;                           // reservoir depth (closed forms) or column width a (Martin & Moyce)
  std::vector<ProfileComparison> profiles;  // closed forms
  std::vector<FrontPoint> front;            // Martin & Moyce: simulated Z(T)
  std::optional<ClockFit> clock_fit;        // Martin & Moyce: best clock shift and RMS dZ
  double sensor_y = 0;                      // Buchner: the height compared with the data [m]
  std::vector<FrontPoint> pressure;         // Buchner: simulated P(T) at sensor_y
  std::optional<PressureFit> pressure_fit;  // Buchner: errors against the data
  std::vector<FrontPoint> pressure_p2;      // Buchner: simulated P(T) at P2's 0.584 m (none in a tank too low for it)
  std::optional<PressureFit> p2_fit;        // Buchner: P2's errors against its data
  // Buchner: simulated P(T) at the heights of the fine published solution, and the comparison.
  std::vector<std::vector<FrontPoint>> wall_load_series;
  std::vector<WallLoadComparison> wall_load;
  std::vector<ImpactLoadFit> impact_load;  // the same series on the impact's measures
  // The triangular sill: depth (t, h) at each of hiver_sill_gauges(), and the comparison.
  std::vector<std::vector<FrontPoint>> gauge_series;
  std::vector<GaugeFit> gauge_fits;
  // SPHERIC test 2: pressure (t [s], p [Pa]) at each of spheric_test2_pressure_sensors(), read
  // where read_at says, and each sensor's first load against the records.
  // SPHERIC test 2 compares the kernel water level (kernel_water_level, DualSPHysics' measure) in
  // gauge_series; the column depth of the gauges output is scored beside it.
  std::vector<std::vector<FrontPoint>> column_series;
  std::vector<GaugeFit> column_fits;
  std::vector<std::vector<FrontPoint>> load_series;
  std::vector<Point3> load_read_at;
  std::vector<LoadFit> load_fits;
};

struct RunResult {
  RunStatus status = RunStatus::Running;
  std::string message;
  RunStats stats;
  std::optional<FrontSeries> front;
  std::optional<GaugeSeries> gauges;
  std::optional<ProbeSeries> probes;
  std::vector<Frame> frames;
  std::optional<EnergySeries> energy;
  std::optional<HeightSeries> splash, runup;
  std::optional<WallPressureSeries> wall_pressure;
  std::optional<CavitySeries> cavities;
  std::optional<FacePressureSeries> face_pressure;
  std::optional<ValidationResult> validation;
};

constexpr const char* status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Running: return "running";
    case RunStatus::Completed: return "completed";
    case RunStatus::Failed: return "failed";
    case RunStatus::Cancelled: return "cancelled";
  }
  return "unknown";
}

}  // namespace dambreak
