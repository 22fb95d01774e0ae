#include "engine/observe/recorders.hpp"

#include <algorithm>
#include <cmath>

#include "engine/observe/sensor_signal.hpp"

namespace dambreak {

namespace {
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
}  // namespace

ScheduleCursor::ScheduleCursor(Schedule s) : s_(std::move(s)) { std::sort(s_.times.begin(), s_.times.end()); }

double ScheduleCursor::next() const {
  if (s_.every > 0) return static_cast<double>(k_) * s_.every;
  return k_ < s_.times.size() ? s_.times[k_] : std::numeric_limits<double>::infinity();
}

Recorders::Recorders(const CaseConfig& cfg, const std::vector<Box>& obstacle_solids)
    : cfg_(cfg), surface_(cfg.resolution.dx, smoothing_length(cfg)) {
  const WaterBlock& res = reservoir(cfg);
  x_dam_ = res.x_max;
  const Outputs& o = cfg.outputs;
  if (o.front) front_at_.emplace(o.front->when), front_.emplace();
  if (o.gauges) gauges_at_.emplace(o.gauges->when), gauges_.emplace(GaugeSeries{o.gauges->x, {}, {}});
  if (o.probes) probes_at_.emplace(o.probes->when), probes_.emplace(ProbeSeries{o.probes->points, {}, {}});
  if (o.frames) frames_at_.emplace(o.frames->when);
  if (o.energy) energy_at_.emplace(o.energy->when), energy_.emplace();
  if (o.splash) splash_at_.emplace(o.splash->when), splash_.emplace();
  if (o.runup) runup_at_.emplace(o.runup->when), runup_.emplace();
  if (o.wall_pressure) {
    wall_pressure_at_.emplace(o.wall_pressure->when);
    WallPressureSeries& s = wall_pressure_.emplace();
    s.placement = o.wall_pressure->placement.value_or(default_sensor_placement(cfg.schemes.boundary));
    s.x = wall_sensor_x(cfg, o.wall_pressure->wall, s.placement), s.y = o.wall_pressure->y;
    s.diameter = o.wall_pressure->diameter, s.cutoff_hz = o.wall_pressure->cutoff_hz;
    s.reference_pressure = cfg.physics.rho0 * cfg.physics.gravity * highest_water_level(cfg);
  }
  if (o.cavities) cavities_at_.emplace(o.cavities->when), cavities_.emplace(), cavity_finder_.emplace(cfg.tank.length, cfg.tank.height, cfg.resolution.dx, obstacle_solids);
  if (cfg.validation) {
    const Validation& v = *cfg.validation;
    validation_.emplace();
    validation_->reference = v.reference;
    if (v.reference == ReferenceKind::MartinMoyce) {
      const double a = res.x_max - res.x_min;
      validation_->h0 = a;
      validation_at_.emplace(Schedule{0.02 / std::sqrt(2 * cfg.physics.gravity / a), {}});  // dT = 0.02
    } else if (v.reference == ReferenceKind::Buchner) {
      validation_->h0 = res.depth;
      validation_->sensor_y = v.sensor_y;
      validation_->wall_load_series.resize(decourcy_wall_load().size());
      validation_at_.emplace(Schedule{0.01 / std::sqrt(cfg.physics.gravity / res.depth), {}});  // dT = 0.01
    } else {
      validation_->h0 = res.depth;
      const double h1 = cfg.water.size() > 1 ? std::min_element(cfg.water.begin(), cfg.water.end(), [](auto& a, auto& b) { return a.depth < b.depth; })->depth : 0.0;
      exact_.emplace(res.depth, h1, x_dam_, cfg.physics.gravity);
      validation_at_.emplace(Schedule{0, v.times});
    }
  }
}

double Recorders::next_due() const {
  double t = std::numeric_limits<double>::infinity();
  for (const auto* c : {&front_at_, &gauges_at_, &probes_at_, &frames_at_, &energy_at_, &validation_at_, &splash_at_, &runup_at_,
                        &wall_pressure_at_, &cavities_at_})
    if (*c) t = std::min(t, (*c)->next());
  return t;
}

bool Recorders::any_due(double t) const { return t >= next_due() - 1e-9 * std::max(1.0, t); }

void Recorders::record_due(const StateView& v) {
  const bool need_surface = (front_at_ && front_at_->due(v.t)) || (gauges_at_ && gauges_at_->due(v.t)) ||
                            (validation_at_ && validation_at_->due(v.t));
  if (need_surface) surface_.index(v.fluid);
  if (front_at_ && front_at_->due(v.t)) {
    front_->t.push_back(v.t);
    front_->x.push_back(surface_.front(x_dam_ - 0.5 * cfg_.resolution.dx));
    front_at_->advance();
  }
  if (gauges_at_ && gauges_at_->due(v.t)) {
    gauges_->t.push_back(v.t);
    auto& row = gauges_->depth.emplace_back();
    for (double x : gauges_->x) row.push_back(surface_.depth(x));
    gauges_at_->advance();
  }
  if (probes_at_ && probes_at_->due(v.t)) {
    v.cells.rebuild(v.fluid, {}, v.team);  // exact cell order for the interpolation
    probes_->t.push_back(v.t);
    auto& row = probes_->pressure.emplace_back();
    for (const ProbePoint& pt : probes_->points)
      row.push_back(probe_pressure(v.rates.kernel(), v.rates.h(), v.fluid, v.cells, pt.x, pt.y));
    probes_at_->advance();
  }
  auto highest = [&](auto&& in_window) {  // top of the highest particle in a window, 0 if none
    double top = 0;
    for (Eigen::Index i = 0; i < v.fluid.x.size(); ++i)
      if (in_window(v.fluid.x[i])) top = std::max(top, v.fluid.y[i] + 0.5 * cfg_.resolution.dx);
    return top;
  };
  if (splash_at_ && splash_at_->due(v.t)) {
    const auto& s = *cfg_.outputs.splash;
    splash_->t.push_back(v.t);
    splash_->height.push_back(highest([&](double x) { return x >= s.x_min && x <= s.x_max; }));
    splash_at_->advance();
  }
  if (runup_at_ && runup_at_->due(v.t)) {
    const auto& s = *cfg_.outputs.runup;
    const double L = cfg_.tank.length;
    runup_->t.push_back(v.t);
    runup_->height.push_back(highest([&](double x) { return s.wall == WallSide::Left ? x <= s.distance : x >= L - s.distance; }));
    runup_at_->advance();
  }
  if (wall_pressure_at_ && wall_pressure_at_->due(v.t)) {
    v.cells.rebuild(v.fluid, {}, v.team);
    wall_pressure_->t.push_back(v.t);
    auto& row = wall_pressure_->pressure.emplace_back();
    for (double y : wall_pressure_->y)
      row.push_back(sensor_pressure(v.rates.kernel(), v.rates.h(), cfg_.physics.gravity, v.fluid, v.cells,
                                    {wall_pressure_->placement, wall_pressure_->x, y, wall_pressure_->diameter}));
    wall_pressure_at_->advance();
  }
  if (cavities_at_ && cavities_at_->due(v.t)) {
    cavities_->samples.push_back(cavity_finder_->measure(v.fluid, v.t));
    cavities_at_->advance();
  }
  if (frames_at_ && frames_at_->due(v.t)) {
    frames_.push_back(capture_frame(v.fluid, cfg_.outputs.frames->fields, v.t));
    frames_at_->advance();
  }
  if (energy_at_ && energy_at_->due(v.t)) {
    EnergySample e = fluid_energy(v.fluid, v.rates.eos(), cfg_.physics.gravity, v.t);
    e.wall_work = v.wall_work;
    if (energy_->samples.empty()) energy_->initial_total = e.total();
    energy_->samples.push_back(e);
    energy_at_->advance();
  }
  if (validation_at_ && validation_at_->due(v.t)) {
    if (validation_->reference == ReferenceKind::Buchner) {
      const double H = validation_->h0, g = cfg_.physics.gravity;
      v.cells.rebuild(v.fluid, {}, v.team);
      // On the face, as the experiment's sensors and the reference's, where the walls let the water touch it.
      const double T = v.t * std::sqrt(g / H), rho_g_H = cfg_.physics.rho0 * g * H;
      const SensorPlacement placement = default_sensor_placement(cfg_.schemes.boundary);
      const double x = wall_sensor_x(cfg_, WallSide::Right, placement);
      const auto load = [&](double y, double diameter) {  // dry: no load
        return sensor_pressure(v.rates.kernel(), v.rates.h(), g, v.fluid, v.cells, {placement, x, y, diameter}).value_or(0.0) / rho_g_H;
      };
      validation_->pressure.push_back({T, load(validation_->sensor_y, 0.0)});
      if (buchner_sensor_p2().y < cfg_.tank.height) validation_->pressure_p2.push_back({T, load(buchner_sensor_p2().y, 0.0)});
      const auto reference = decourcy_wall_load();
      for (std::size_t k = 0; k < reference.size(); ++k)
        validation_->wall_load_series[k].push_back({T, load(reference[k].y, 0.0084)});  // their sensors' 8.4 mm face
    } else if (validation_->reference == ReferenceKind::MartinMoyce) {
      const double a = validation_->h0;
      validation_->front.push_back({v.t * std::sqrt(2 * cfg_.physics.gravity / a), surface_.front(x_dam_ - 0.5 * cfg_.resolution.dx) / a});
    } else {
      compare_profile(v);
    }
    validation_at_->advance();
  }
}

// Depth profile against the closed form over the compared region; the front is the leading
// edge on a dry bed, and on a wet bed the bore: the last x where the depth exceeds (hm + h1)/2.
ProtocolComparison Recorders::protocol_comparison(double t) const {
  const Validation& spec = *cfg_.validation;
  const double h0 = validation_->h0, step = 0.05;
  const bool ritter = spec.reference == ReferenceKind::Ritter;
  const double reach = ritter ? exact_->front(t) : spec.x_max;
  ProtocolComparison p;
  double sum = 0;
  const double h1 = ritter ? 0.0 : exact_->depth(cfg_.tank.length, t), level = 0.5 * (exact_->middle_depth() + h1);
  double bore = x_dam_;
  for (int k = 0;; ++k) {
    const double x = spec.x_min + k * step;
    if (x > spec.x_max + 1e-9) break;
    const double hs = surface_.top(x);
    if (!ritter && x >= x_dam_ && hs > level) bore = x;
    if (x > reach + 1e-9) continue;
    sum += std::abs(hs - exact_->depth(x, t));
    ++p.points;
  }
  p.l1 = p.points > 0 ? sum / p.points / h0 : 0.0;
  p.front_sim = ritter ? surface_.supported_front() : bore;
  p.front_error = p.front_sim - exact_->front(t);
  return p;
}

void Recorders::compare_profile(const StateView& v) {
  const Validation& spec = *cfg_.validation;
  const double dx = cfg_.resolution.dx, h0 = validation_->h0;
  ProfileComparison c;
  c.t = v.t;
  double sum = 0;
  for (double x = spec.x_min; x <= spec.x_max + 1e-9; x += dx) {
    const double hs = surface_.depth(x), he = exact_->depth(x, v.t);
    c.x.push_back(x), c.depth_sim.push_back(hs), c.depth_exact.push_back(he);
    sum += std::abs(hs - he);
    c.linf = std::max(c.linf, std::abs(hs - he) / h0);
  }
  c.l1 = sum / static_cast<double>(c.x.size()) / h0;
  c.front_exact = exact_->front(v.t);
  if (spec.reference == ReferenceKind::Ritter) {
    c.front_sim = surface_.front(x_dam_ - 0.5 * dx);
  } else {
    const double h1 = exact_->depth(cfg_.tank.length, v.t), level = 0.5 * (exact_->middle_depth() + h1);
    c.front_sim = x_dam_;
    for (double x = x_dam_; x <= cfg_.tank.length; x += dx)
      if (surface_.depth(x) > level) c.front_sim = x;
  }
  c.front_error = (c.front_sim - c.front_exact) / h0;
  c.protocol = protocol_comparison(v.t);
  validation_->profiles.push_back(std::move(c));
}

void Recorders::fill(RunResult& out) const {
  out.front = front_;
  out.gauges = gauges_;
  out.probes = probes_;
  out.frames = frames_;
  out.energy = energy_;
  out.splash = splash_;
  out.runup = runup_;
  out.wall_pressure = wall_pressure_;
  if (out.wall_pressure) summarise(*out.wall_pressure);
  out.cavities = cavities_;
  out.validation = validation_;
  if (out.validation && out.validation->reference == ReferenceKind::MartinMoyce && out.validation->front.size() >= 2)
    out.validation->clock_fit = fit_clock_shift(out.validation->front);
  if (out.validation && out.validation->reference == ReferenceKind::Buchner && out.validation->pressure.size() >= 2) {
    out.validation->pressure_fit = compare_pressure(buchner_sensor_p1(), out.validation->pressure);
    if (out.validation->pressure_p2.size() >= 2) out.validation->p2_fit = compare_pressure(buchner_sensor_p2(), out.validation->pressure_p2);
    const auto reference = decourcy_wall_load();
    for (std::size_t k = 0; k < reference.size(); ++k)
      out.validation->wall_load.push_back(compare_wall_load(reference[k], out.validation->wall_load_series[k]));
    for (std::size_t k = 0; k < reference.size(); ++k)
      out.validation->impact_load.push_back(compare_impact_load(k, out.validation->wall_load_series[k]));
  }
}

RunResult initial_result(const CaseConfig& config) {
  RunResult r;
  r.stats.dx = config.resolution.dx, r.stats.h = smoothing_length(config);
  Recorders(config, {}).fill(r);
  return r;
}

}  // namespace dambreak
