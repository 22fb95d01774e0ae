#include "engine/observe/recorders.hpp"

#include <algorithm>
#include <cmath>

namespace dambreak {

ScheduleCursor::ScheduleCursor(Schedule s) : s_(std::move(s)) { std::sort(s_.times.begin(), s_.times.end()); }

double ScheduleCursor::next() const {
  if (s_.every > 0) return static_cast<double>(k_) * s_.every;
  return k_ < s_.times.size() ? s_.times[k_] : std::numeric_limits<double>::infinity();
}

Recorders::Recorders(const CaseConfig& cfg) : cfg_(cfg), surface_(cfg.resolution.dx, smoothing_length(cfg)) {
  const WaterBlock& res = reservoir(cfg);
  x_dam_ = res.x_max;
  const Outputs& o = cfg.outputs;
  if (o.front) front_at_.emplace(o.front->when), front_.emplace();
  if (o.gauges) gauges_at_.emplace(o.gauges->when), gauges_.emplace(GaugeSeries{o.gauges->x, {}, {}});
  if (o.probes) probes_at_.emplace(o.probes->when), probes_.emplace(ProbeSeries{o.probes->points, {}, {}});
  if (o.frames) frames_at_.emplace(o.frames->when);
  if (o.energy) energy_at_.emplace(o.energy->when), energy_.emplace();
  if (cfg.validation) {
    const Validation& v = *cfg.validation;
    validation_.emplace();
    validation_->reference = v.reference;
    if (v.reference == ReferenceKind::MartinMoyce) {
      const double a = res.x_max - res.x_min;
      validation_->h0 = a;
      validation_at_.emplace(Schedule{0.02 / std::sqrt(2 * cfg.physics.gravity / a), {}});  // dT = 0.02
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
  for (const auto* c : {&front_at_, &gauges_at_, &probes_at_, &frames_at_, &energy_at_, &validation_at_})
    if (*c) t = std::min(t, (*c)->next());
  return t;
}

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
    v.cells.rebuild(v.fluid);  // exact cell order for the interpolation
    probes_->t.push_back(v.t);
    auto& row = probes_->pressure.emplace_back();
    for (const ProbePoint& pt : probes_->points)
      row.push_back(probe_pressure(v.rates.kernel(), v.rates.h(), v.fluid, v.cells, pt.x, pt.y));
    probes_at_->advance();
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
    if (validation_->reference == ReferenceKind::MartinMoyce) {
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
  validation_->profiles.push_back(std::move(c));
}

void Recorders::fill(RunResult& out) const {
  out.front = front_;
  out.gauges = gauges_;
  out.probes = probes_;
  out.frames = frames_;
  out.energy = energy_;
  out.validation = validation_;
  if (out.validation && out.validation->reference == ReferenceKind::MartinMoyce && out.validation->front.size() >= 2)
    out.validation->clock_fit = fit_clock_shift(out.validation->front);
}

RunResult initial_result(const CaseConfig& config) {
  RunResult r;
  Recorders(config).fill(r);
  return r;
}

}  // namespace dambreak
