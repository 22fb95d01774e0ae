#include "engine/observe/recorders.hpp"

#include <limits>

#include "engine/observe/output_table.hpp"

namespace dambreak {

ScheduleCursor::ScheduleCursor(Schedule s) : s_(std::move(s)) { std::sort(s_.times.begin(), s_.times.end()); }

double ScheduleCursor::next() const {
  if (s_.every > 0) return static_cast<double>(k_) * s_.every;
  return k_ < s_.times.size() ? s_.times[k_] : std::numeric_limits<double>::infinity();
}

Recorders::Recorders(const CaseConfig& cfg, const std::vector<Box>& obstacle_solids)
    : surface_(cfg.resolution.dx, smoothing_length(cfg), BedProfile(cfg.tank.bed)) {
  const RecorderSetup setup{cfg, obstacle_solids, reservoir(cfg).x_max};
  for (const OutputSpec& o : output_table())
    if (o.requested(cfg)) recorders_.push_back(o.recorder(setup));
}

double Recorders::next_due() const {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& r : recorders_) t = std::min(t, r->next_due());
  return t;
}

double Recorders::next_pinned() const {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& r : recorders_)
    if (r->pins_time_step()) t = std::min(t, r->next_due());
  return t;
}

bool Recorders::any_due(double t) const { return t >= next_due() - 1e-9 * std::max(1.0, t); }

void Recorders::record_due(const StateView& v) {
  bool need_surface = false;
  for (const auto& r : recorders_) need_surface = need_surface || (r->reads_surface() && r->due(v.t));
  if (need_surface) surface_.index(v.fluid);
  for (const auto& r : recorders_)
    if (r->due(v.t)) r->record(v, surface_);
}

void Recorders::fill(RunResult& out) const {
  for (const auto& r : recorders_) r->fill(out);
}

RunResult initial_result(const CaseConfig& config) {
  RunResult r;
  r.stats.dx = config.resolution.dx, r.stats.h = smoothing_length(config);
  Recorders(config, {}).fill(r);
  return r;
}

}  // namespace dambreak
