#include "engine/observe/series_recorders.hpp"

#include <functional>

#include "engine/observe/field_samplers.hpp"
#include "engine/observe/sensor_signal.hpp"
#include "engine/scene/box_faces.hpp"
#include "engine/scene/scene_geometry.hpp"

namespace dambreak {

namespace {

class FrontRecorder final : public Recorder {
 public:
  explicit FrontRecorder(const RecorderSetup& s)
      : Recorder(s.config.outputs.front->when), from_(s.x_dam - 0.5 * s.config.resolution.dx) {}
  bool reads_surface() const override { return true; }
  void fill(RunResult& out) const override { out.front = series_; }

 private:
  void sample(const StateView& v, const FreeSurface& surface) override {
    series_.t.push_back(v.t);
    series_.x.push_back(surface.front(from_));
  }
  double from_;  // where the walk downstream starts: half a particle behind the dam
  FrontSeries series_;
};

class GaugeRecorder final : public Recorder {
 public:
  explicit GaugeRecorder(const RecorderSetup& s)
      : Recorder(s.config.outputs.gauges->when), series_{s.config.outputs.gauges->x, {}, {}, s.config.outputs.gauges->z} {}
  bool reads_surface() const override { return true; }
  void fill(RunResult& out) const override { out.gauges = series_; }

 private:
  void sample(const StateView& v, const FreeSurface& surface) override {
    series_.t.push_back(v.t);
    auto& row = series_.depth.emplace_back();
    const std::vector<double>& z = series_.z;  // 3D
    for (std::size_t k = 0; k < series_.x.size(); ++k) row.push_back(z.empty() ? surface.depth(series_.x[k]) : surface.depth(series_.x[k], z[k]));
  }
  GaugeSeries series_;
};

class ProbeRecorder final : public Recorder {
 public:
  explicit ProbeRecorder(const RecorderSetup& s) : Recorder(s.config.outputs.probes->when), series_{s.config.outputs.probes->points, {}, {}} {}
  void fill(RunResult& out) const override { out.probes = series_; }

 private:
  void sample(const StateView& v, const FreeSurface&) override {
    v.cells.rebuild(v.fluid, {}, v.team);  // exact cell order for the interpolation
    series_.t.push_back(v.t);
    auto& row = series_.pressure.emplace_back();
    for (const ProbePoint& pt : series_.points) row.push_back(probe_pressure(v.rates.kernel(), v.rates.h(), v.fluid, v.cells, {pt.x, pt.y}));
  }
  ProbeSeries series_;
};

// The top of the highest particle in a window of x, 0 if none: splash height and run-up.
class HeightRecorder final : public Recorder {
 public:
  using Window = std::function<bool(double x)>;
  HeightRecorder(Schedule when, double dx, Window window, std::optional<HeightSeries> RunResult::*part)
      : Recorder(std::move(when)), dx_(dx), window_(std::move(window)), part_(part) {}
  void fill(RunResult& out) const override { out.*part_ = series_; }

 private:
  void sample(const StateView& v, const FreeSurface&) override {
    double top = 0;
    for (Eigen::Index i = 0; i < v.fluid.x.size(); ++i)
      if (window_(v.fluid.x[i])) top = std::max(top, v.fluid.y[i] + 0.5 * dx_);
    series_.t.push_back(v.t);
    series_.height.push_back(top);
  }
  double dx_;
  Window window_;
  std::optional<HeightSeries> RunResult::*part_;
  HeightSeries series_;
};

// The filtered series and each sensor's impact, peak and noise, from the raw samples so far.
void summarise(WallPressureSeries& s) {
  const std::size_t n = s.t.size();
  s.summary.clear();
  if (s.cutoff_hz > 0) s.filtered.assign(n, std::vector<std::optional<double>>(s.y.size()));
  for (std::size_t k = 0; k < s.y.size(); ++k) {
    std::vector<std::optional<double>> column(n);
    for (std::size_t i = 0; i < n; ++i) column[i] = s.pressure[i][k];
    const SensorFigures f = sensor_figures(s.t, column, 0.1 * s.reference_pressure);
    s.summary.push_back(f);
    if (s.cutoff_hz > 0 && n >= 2) {
      const auto low = low_pass(column, s.t[1] - s.t[0], s.cutoff_hz);
      for (std::size_t i = 0; i < n; ++i) s.filtered[i][k] = low[i];
    }
  }
}

class WallPressureRecorder final : public Recorder {
 public:
  explicit WallPressureRecorder(const RecorderSetup& s) : Recorder(s.config.outputs.wall_pressure->when), gravity_(s.config.physics.gravity) {
    const CaseConfig& cfg = s.config;
    const WallPressureOutput& o = *cfg.outputs.wall_pressure;
    series_.placement = o.placement.value_or(default_sensor_placement(cfg.schemes.boundary));
    series_.x = wall_sensor_x(cfg, o.wall, series_.placement), series_.y = o.y;
    series_.diameter = o.diameter, series_.cutoff_hz = o.cutoff_hz;
    series_.reference_pressure = cfg.physics.rho0 * cfg.physics.gravity * highest_water_level(cfg);
  }
  void fill(RunResult& out) const override {
    out.wall_pressure = series_;
    summarise(*out.wall_pressure);
  }

 private:
  void sample(const StateView& v, const FreeSurface&) override {
    v.cells.rebuild(v.fluid, {}, v.team);
    series_.t.push_back(v.t);
    auto& row = series_.pressure.emplace_back();
    for (double y : series_.y)
      row.push_back(sensor_pressure(v.rates.kernel(), v.rates.h(), gravity_, v.fluid, v.cells, {series_.placement, {series_.x, y}, series_.diameter}));
  }
  double gravity_;
  WallPressureSeries series_;
};

class FacePressureRecorder final : public Recorder {
 public:
  explicit FacePressureRecorder(const RecorderSetup& s) : Recorder(s.config.outputs.face_pressure->when), gravity_(s.config.physics.gravity) {
    const CaseConfig& cfg = s.config;
    const FacePressureOutput& o = *cfg.outputs.face_pressure;
    series_.placement = o.placement.value_or(default_sensor_placement(cfg.schemes.boundary));
    series_.diameter = o.diameter;
    series_.three_d = cfg.dimension == 3;
    const double inset = series_.placement == SensorPlacement::Face ? 0.0 : 2 * smoothing_length(cfg);
    std::optional<SceneGeometry> plane;  // 2D: the faces of the scene's outlines
    if (!series_.three_d) plane.emplace(cfg);
    for (std::size_t k = 0; k < o.sensors.size(); ++k) {
      const FaceSite3 f = locate(cfg, plane, o.sensors[k], "/outputs/face_pressure/sensors/" + std::to_string(k));
      series_.at.push_back(f.at), series_.normal.push_back(f.normal), series_.read_at.push_back(f.at + f.normal * inset);
      sites_.push_back({series_.placement, f.at + f.normal * inset, series_.diameter, f.along, f.across});
    }
  }
  void fill(RunResult& out) const override { out.face_pressure = series_; }

 private:
  static FaceSite3 locate(const CaseConfig& cfg, const std::optional<SceneGeometry>& plane, const FaceSensorSpot& spot, const std::string& at) {
    if (!plane) return locate_box_face_sensor(cfg, {spot.point->x, spot.point->y, spot.z.value_or(0.0)}, at);
    const FaceSite f = locate_face_sensor(cfg, *plane, spot, at);
    return {f.at, f.along, {}, f.normal};
  }
  void sample(const StateView& v, const FreeSurface&) override {
    v.cells.rebuild(v.fluid, {}, v.team);
    series_.t.push_back(v.t);
    auto& row = series_.pressure.emplace_back();
    for (const SensorSite& site : sites_) row.push_back(sensor_pressure(v.rates.kernel(), v.rates.h(), gravity_, v.fluid, v.cells, site));
  }
  double gravity_;
  std::vector<SensorSite> sites_;
  FacePressureSeries series_;
};

class CavityRecorder final : public Recorder {
 public:
  explicit CavityRecorder(const RecorderSetup& s)
      : Recorder(s.config.outputs.cavities->when), finder_(s.config.tank.length, s.config.tank.height, s.config.resolution.dx, s.obstacle_solids) {}
  void fill(RunResult& out) const override { out.cavities = series_; }

 private:
  void sample(const StateView& v, const FreeSurface&) override { series_.samples.push_back(finder_.measure(v.fluid, v.t)); }
  CavityFinder finder_;
  CavitySeries series_;
};

class FrameRecorder final : public Recorder {
 public:
  explicit FrameRecorder(const RecorderSetup& s) : Recorder(s.config.outputs.frames->when), fields_(s.config.outputs.frames->fields) {}
  void fill(RunResult& out) const override { out.frames = frames_; }

 private:
  void sample(const StateView& v, const FreeSurface&) override { frames_.push_back(capture_frame(v.fluid, fields_, v.t)); }
  std::vector<std::string> fields_;
  std::vector<Frame> frames_;
};

class EnergyRecorder final : public Recorder {
 public:
  explicit EnergyRecorder(const RecorderSetup& s) : Recorder(s.config.outputs.energy->when), gravity_(s.config.physics.gravity) {}
  void fill(RunResult& out) const override { out.energy = series_; }

 private:
  void sample(const StateView& v, const FreeSurface&) override {
    EnergySample e = fluid_energy(v.fluid, v.rates.eos(), gravity_, v.t);
    e.wall_work = v.wall_work, e.outflow = v.outflow;
    if (series_.samples.empty()) series_.initial_total = e.total();
    series_.samples.push_back(e);
  }
  double gravity_;
  EnergySeries series_;
};

}  // namespace

std::unique_ptr<Recorder> front_recorder(const RecorderSetup& s) { return std::make_unique<FrontRecorder>(s); }
std::unique_ptr<Recorder> gauge_recorder(const RecorderSetup& s) { return std::make_unique<GaugeRecorder>(s); }
std::unique_ptr<Recorder> probe_recorder(const RecorderSetup& s) { return std::make_unique<ProbeRecorder>(s); }

std::unique_ptr<Recorder> splash_recorder(const RecorderSetup& s) {
  const SplashOutput& o = *s.config.outputs.splash;
  return std::make_unique<HeightRecorder>(o.when, s.config.resolution.dx, [o](double x) { return x >= o.x_min && x <= o.x_max; }, &RunResult::splash);
}

std::unique_ptr<Recorder> runup_recorder(const RecorderSetup& s) {
  const RunupOutput& o = *s.config.outputs.runup;
  const double L = s.config.tank.length;
  return std::make_unique<HeightRecorder>(o.when, s.config.resolution.dx,
                                          [o, L](double x) { return o.wall == WallSide::Left ? x <= o.distance : x >= L - o.distance; },
                                          &RunResult::runup);
}

std::unique_ptr<Recorder> wall_pressure_recorder(const RecorderSetup& s) { return std::make_unique<WallPressureRecorder>(s); }
std::unique_ptr<Recorder> face_pressure_recorder(const RecorderSetup& s) { return std::make_unique<FacePressureRecorder>(s); }
std::unique_ptr<Recorder> cavity_recorder(const RecorderSetup& s) { return std::make_unique<CavityRecorder>(s); }
std::unique_ptr<Recorder> frame_recorder(const RecorderSetup& s) { return std::make_unique<FrameRecorder>(s); }
std::unique_ptr<Recorder> energy_recorder(const RecorderSetup& s) { return std::make_unique<EnergyRecorder>(s); }

}  // namespace dambreak
