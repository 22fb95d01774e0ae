#include "engine/observe/validation_recorder.hpp"

#include <algorithm>
#include <cmath>

#include "engine/observe/field_samplers.hpp"
#include "engine/reference/shallow_water.hpp"
#include "engine/reference/spheric_test2.hpp"
#include "engine/scene/box_faces.hpp"

namespace dambreak {

namespace {

// The sampling interval of the experiments' comparisons, in their own time scales.
Schedule validation_schedule(const CaseConfig& cfg, const Validation& v, const WaterBlock& res) {
  if (v.reference == ReferenceKind::MartinMoyce) return Schedule{0.02 / std::sqrt(2 * cfg.physics.gravity / (res.x_max - res.x_min)), {}};  // dT = 0.02
  if (v.reference == ReferenceKind::Buchner) return Schedule{0.01 / std::sqrt(cfg.physics.gravity / res.depth), {}};  // dT = 0.01
  if (v.reference == ReferenceKind::HiverSill) return Schedule{0.05, {}};  // finer than the digitised curves' points
  if (v.reference == ReferenceKind::SphericTest2) return Schedule{0.001, {}};  // the pressure records': about 1 kHz
  return Schedule{0, v.times};
}

class ValidationRecorder final : public Recorder {
 public:
  explicit ValidationRecorder(const RecorderSetup& s)
      : Recorder(validation_schedule(s.config, *s.config.validation, reservoir(s.config))), cfg_(s.config), x_dam_(s.x_dam) {
    const CaseConfig& cfg = s.config;
    const Validation& v = *cfg.validation;
    const WaterBlock& res = reservoir(cfg);
    validation_.reference = v.reference;
    if (v.reference == ReferenceKind::MartinMoyce) {
      validation_.h0 = res.x_max - res.x_min;
    } else if (v.reference == ReferenceKind::HiverSill || v.reference == ReferenceKind::SphericTest2) {
      validation_.h0 = res.depth;
      validation_.gauge_series.resize(gauges().size());
      if (v.reference == ReferenceKind::SphericTest2) place_load_sensors();
    } else if (v.reference == ReferenceKind::Buchner) {
      validation_.h0 = res.depth;
      validation_.sensor_y = v.sensor_y;
      validation_.wall_load_series.resize(decourcy_wall_load().size());
    } else {
      validation_.h0 = res.depth;
      const double h1 = cfg.water.size() > 1 ? std::min_element(cfg.water.begin(), cfg.water.end(), [](auto& a, auto& b) { return a.depth < b.depth; })->depth : 0.0;
      exact_.emplace(res.depth, h1, x_dam_, cfg.physics.gravity);
    }
  }
  // SPHERIC test 2 reads its pressures every sample and its gauges every tenth (the 100 Hz of the
  // height records kept): only those samples need the free surface.
  bool reads_surface() const override { return validation_.reference != ReferenceKind::SphericTest2 || samples_ % kGaugeEvery == 0; }
  // SPHERIC test 2 samples every 1 ms, where the time step is about 0.15 ms at dx 0.02 m: landing on
  // each sample would shorten a step every 1 ms. It takes the first step's end at or past each.
  bool pins_time_step() const override { return validation_.reference != ReferenceKind::SphericTest2; }
  void fill(RunResult& out) const override;
  // The measured gauges of a reference that has them (none for the others).
  std::span<const DepthGauge> gauges() const {
    if (cfg_.validation->reference == ReferenceKind::HiverSill) return hiver_sill_gauges();
    if (cfg_.validation->reference == ReferenceKind::SphericTest2) return spheric_test2_gauges();
    return {};
  }

 private:
  void sample(const StateView& v, const FreeSurface& surface) override;
  void buchner_loads(const StateView& v);
  void place_load_sensors();
  void test2_loads(const StateView& v);
  void test2_levels(const StateView& v, const FreeSurface& surface);
  // Depth profile against the closed form over the compared region; the front is the leading
  // edge on a dry bed, and on a wet bed the bore: the last x where the depth exceeds (hm + h1)/2.
  ProtocolComparison protocol_comparison(const FreeSurface& surface, double t) const {
    const Validation& spec = *cfg_.validation;
    const double h0 = validation_.h0, step = 0.05;
    const bool ritter = spec.reference == ReferenceKind::Ritter;
    const double reach = ritter ? exact_->front(t) : spec.x_max;
    ProtocolComparison p;
    double sum = 0;
    const double h1 = ritter ? 0.0 : exact_->depth(cfg_.tank.length, t), level = 0.5 * (exact_->middle_depth() + h1);
    double bore = x_dam_;
    for (int k = 0;; ++k) {
      const double x = spec.x_min + k * step;
      if (x > spec.x_max + 1e-9) break;
      const double hs = surface.top(x);
      if (!ritter && x >= x_dam_ && hs > level) bore = x;
      if (x > reach + 1e-9) continue;
      sum += std::abs(hs - exact_->depth(x, t));
      ++p.points;
    }
    p.l1 = p.points > 0 ? sum / p.points / h0 : 0.0;
    p.front_sim = ritter ? surface.supported_front() : bore;
    p.front_error = p.front_sim - exact_->front(t);
    return p;
  }

  void compare_profile(const StateView& v, const FreeSurface& surface) {
    const Validation& spec = *cfg_.validation;
    const double dx = cfg_.resolution.dx, h0 = validation_.h0;
    ProfileComparison c;
    c.t = v.t;
    double sum = 0;
    for (double x = spec.x_min; x <= spec.x_max + 1e-9; x += dx) {
      const double hs = surface.depth(x), he = exact_->depth(x, v.t);
      c.x.push_back(x), c.depth_sim.push_back(hs), c.depth_exact.push_back(he);
      sum += std::abs(hs - he);
      c.linf = std::max(c.linf, std::abs(hs - he) / h0);
    }
    c.l1 = sum / static_cast<double>(c.x.size()) / h0;
    c.front_exact = exact_->front(v.t);
    if (spec.reference == ReferenceKind::Ritter) {
      c.front_sim = surface.front(x_dam_ - 0.5 * dx);
    } else {
      const double h1 = exact_->depth(cfg_.tank.length, v.t), level = 0.5 * (exact_->middle_depth() + h1);
      c.front_sim = x_dam_;
      for (double x = x_dam_; x <= cfg_.tank.length; x += dx)
        if (surface.depth(x) > level) c.front_sim = x;
    }
    c.front_error = (c.front_sim - c.front_exact) / h0;
    c.protocol = protocol_comparison(surface, v.t);
    validation_.profiles.push_back(std::move(c));
  }

  static constexpr long kGaugeEvery = 10;
  const CaseConfig& cfg_;
  double x_dam_;
  long samples_ = 0;
  std::vector<SensorSite> load_sites_;
  ValidationResult validation_;
  std::optional<DamBreakSolution> exact_;
};

void ValidationRecorder::sample(const StateView& v, const FreeSurface& surface) {
  if (validation_.reference == ReferenceKind::HiverSill) {
    const auto on = gauges();
    for (std::size_t k = 0; k < on.size(); ++k) validation_.gauge_series[k].push_back({v.t, surface.depth(on[k].x)});
  } else if (validation_.reference == ReferenceKind::SphericTest2) {  // on vertical lines at (x, z)
    test2_loads(v);  // (re-sorts the fluid into cell order, which the water level reads too)
    if (samples_ % kGaugeEvery == 0) test2_levels(v, surface);
  } else if (validation_.reference == ReferenceKind::Buchner) {
    buchner_loads(v);
  } else if (validation_.reference == ReferenceKind::MartinMoyce) {
    const double a = validation_.h0;
    validation_.front.push_back({v.t * std::sqrt(2 * cfg_.physics.gravity / a), surface.front(x_dam_ - 0.5 * cfg_.resolution.dx) / a});
  } else {
    compare_profile(v, surface);
  }
  ++samples_;
}

// Each of MARIN's sensors where the case's walls read a face (default_sensor_placement): on it,
// or 2h into the water along its normal.
void ValidationRecorder::place_load_sensors() {
  const SensorPlacement placement = default_sensor_placement(cfg_.schemes.boundary);
  const double inset = placement == SensorPlacement::Face ? 0.0 : 2 * smoothing_length(cfg_);
  const auto sensors = spheric_test2_pressure_sensors();
  for (std::size_t k = 0; k < sensors.size(); ++k) {
    const FaceSite3 f = locate_box_face_sensor(cfg_, sensors[k].at, "/validation/sensors/" + std::to_string(k));
    load_sites_.push_back({placement, f.at + f.normal * inset, 0.0, f.along, f.across});
    validation_.load_read_at.push_back(f.at + f.normal * inset);
  }
  validation_.load_series.resize(sensors.size());
  validation_.column_series.resize(gauges().size());
}

// DualSPHysics' rule at its defaults for 3D: coverage 0.5, a point every dx/2 up the line.
void ValidationRecorder::test2_levels(const StateView& v, const FreeSurface& surface) {
  const auto on = gauges();
  const double dx = cfg_.resolution.dx;
  for (std::size_t k = 0; k < on.size(); ++k) {
    const double level = kernel_water_level(v.rates.kernel(), v.rates.h(), v.fluid, v.cells, on[k].x, on[k].z, cfg_.tank.height, 0.5 * dx, 0.5);
    validation_.gauge_series[k].push_back({v.t, level});
    validation_.column_series[k].push_back({v.t, surface.depth(on[k].x, on[k].z)});
  }
}

void ValidationRecorder::test2_loads(const StateView& v) {
  v.cells.rebuild(v.fluid, {}, v.team);
  for (std::size_t k = 0; k < load_sites_.size(); ++k) {  // dry: no load
    const double p = sensor_pressure(v.rates.kernel(), v.rates.h(), cfg_.physics.gravity, v.fluid, v.cells, load_sites_[k]).value_or(0.0);
    validation_.load_series[k].push_back({v.t, p});
  }
}

void ValidationRecorder::buchner_loads(const StateView& v) {
  const double H = validation_.h0, g = cfg_.physics.gravity;
  v.cells.rebuild(v.fluid, {}, v.team);
  // On the face, as the experiment's sensors and the reference's, where the walls let the water touch it.
  const double T = v.t * std::sqrt(g / H), rho_g_H = cfg_.physics.rho0 * g * H;
  const SensorPlacement placement = default_sensor_placement(cfg_.schemes.boundary);
  const double x = wall_sensor_x(cfg_, WallSide::Right, placement);
  const auto load = [&](double y, double diameter) {  // dry: no load
    return sensor_pressure(v.rates.kernel(), v.rates.h(), g, v.fluid, v.cells, {placement, {x, y}, diameter}).value_or(0.0) / rho_g_H;
  };
  validation_.pressure.push_back({T, load(validation_.sensor_y, 0.0)});
  if (buchner_sensor_p2().y < cfg_.tank.height) validation_.pressure_p2.push_back({T, load(buchner_sensor_p2().y, 0.0)});
  const auto reference = decourcy_wall_load();
  for (std::size_t k = 0; k < reference.size(); ++k)
    validation_.wall_load_series[k].push_back({T, load(reference[k].y, 0.0084)});  // their sensors' 8.4 mm face
}

void ValidationRecorder::fill(RunResult& out) const {
  out.validation = validation_;
  ValidationResult& v = *out.validation;
  if (v.reference == ReferenceKind::MartinMoyce && v.front.size() >= 2) v.clock_fit = fit_clock_shift(v.front);
  const auto measured = gauges();
  const double until = v.reference == ReferenceKind::HiverSill ? kHiverSillUntil : kSphericTest2Until;
  const auto score = [&](const std::vector<std::vector<FrontPoint>>& series, std::vector<GaugeFit>& fits) {
    for (std::size_t k = 0; k < series.size(); ++k)
      fits.push_back(compare_gauge(measured[k], series[k], series[k].empty() ? 0.0 : series[k].front().z_star, until));
  };
  score(v.gauge_series, v.gauge_fits);
  score(v.column_series, v.column_fits);  // test 2 only (empty otherwise)
  const auto records = spheric_test2_pressure_sensors();
  for (std::size_t k = 0; k < v.load_series.size(); ++k) {
    std::vector<double> t, p;
    for (const FrontPoint& s : v.load_series[k]) t.push_back(s.t_star), p.push_back(s.z_star);
    v.load_fits.push_back({load_figures(t, p), load_figures(spheric_test2_pressure_times(), records[k].p)});
  }
  if (v.reference == ReferenceKind::Buchner && v.pressure.size() >= 2) {
    v.pressure_fit = compare_pressure(buchner_sensor_p1(), v.pressure);
    if (v.pressure_p2.size() >= 2) v.p2_fit = compare_pressure(buchner_sensor_p2(), v.pressure_p2);
    const auto reference = decourcy_wall_load();
    for (std::size_t k = 0; k < reference.size(); ++k) v.wall_load.push_back(compare_wall_load(reference[k], v.wall_load_series[k]));
    for (std::size_t k = 0; k < reference.size(); ++k) v.impact_load.push_back(compare_impact_load(k, v.wall_load_series[k]));
  }
}

}  // namespace

std::unique_ptr<Recorder> validation_recorder(const RecorderSetup& s) { return std::make_unique<ValidationRecorder>(s); }

}  // namespace dambreak
