#include "engine/observe/field_samplers.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/physics/extrapolated_boundary.hpp"

namespace dambreak {

namespace {
// A face point is wet from a quarter of the threshold inside the water: the water fills at most
// half the kernel there, and dynamic walls hold it off the face (Buchner's impact wall at dx
// 0.01 m: the nearest fluid 1.2-1.5 dx off, coverage 0.09-0.15 at t = 1 s with water against it).
constexpr double kFaceCoverageShare = 0.25;
struct WeightedSum {
  double num = 0, den = 0;
};
WeightedSum pressure_sum(KernelKind kernel, double h, const ParticleStore& s, const CellList& cells, Point3 at) {
  WeightedSum sum;
  const auto add = [&](std::int32_t j, double w) {
    const double wv = w * s.mass[j] / s.rho[j];
    sum.num += s.p[j] * wv;
    sum.den += wv;
  };
  if (s.three_d()) {
    with_kernel(kernel, 3, h, [&](const auto& k) {
      for_each_particle_near(s, cells, at.x, at.y, at.z, [&](std::int32_t j, double rx, double ry, double rz, double) { add(j, k.w(std::hypot(rx, ry, rz))); });
    });
    return sum;
  }
  // 2D: the plain loop over each range it has always been (through for_each_particle_near, some
  // samples of 2D runs came out a last bit apart).
  with_kernel(kernel, h, [&](const auto& k) {
    cells.for_each_neighbour_range(at.x, at.y, [&](IndexRange r) {
      for (std::int32_t j = r.begin; j < r.end; ++j) add(j, k.w(std::hypot(at.x - s.x[j], at.y - s.y[j])));
    });
  });
  return sum;
}

// The points a sensor's face is read at: its centre for a point sensor; along a 2D face, one
// every h/4 across the diameter, 3 to 64 of them; on a 3D face, the same spacing on a square
// grid (3 to 8 a side) clipped to the disc.
std::vector<Point3> sensor_points(const SensorSite& site, double h) {
  const double d = site.diameter;
  if (!(d > 0)) return {site.at};
  std::vector<Point3> points;
  const bool disc = dot(site.across, site.across) > 0;
  const int n = std::clamp(static_cast<int>(std::ceil(std::min(d / (0.25 * h), 64.0))), 3, disc ? 8 : 64);
  const double s0 = 0.5 * d;
  for (int k = 0; k < n; ++k) {
    const double sk = d * (k + 0.5) / n;
    if (!disc) {
      // Along (0, 1) these are the side wall's points to the last bit: x - 0 + 0 is x.
      const double x = site.at.x - s0 * site.along.x + sk * site.along.x, y = site.at.y - s0 * site.along.y + sk * site.along.y;
      points.push_back({x, y});
      continue;
    }
    for (int m = 0; m < n; ++m) {
      const double tm = d * (m + 0.5) / n;
      if ((sk - s0) * (sk - s0) + (tm - s0) * (tm - s0) <= s0 * s0) points.push_back(site.at + site.along * (sk - s0) + site.across * (tm - s0));
    }
  }
  return points;
}
}  // namespace

std::optional<double> probe_pressure(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& cells,
                                     Point3 at, double min_coverage) {
  const WeightedSum f = pressure_sum(kernel, h, fluid, cells, at);
  if (f.den < min_coverage) return std::nullopt;
  return f.num / f.den;
}

std::optional<double> sensor_pressure(KernelKind kernel, double h, double gravity, const ParticleStore& fluid, const CellList& cells,
                                      const SensorSite& site, double min_coverage) {
  const std::vector<Point3> points = sensor_points(site, h);
  double load = 0;
  bool wet = false;
  for (const Point3& at : points) {
    std::optional<double> p;
    if (site.placement == SensorPlacement::Face) {
      const ExtrapolatedPressure e = extrapolated_pressure(kernel, h, gravity, fluid, cells, at);
      if (e.coverage >= kFaceCoverageShare * min_coverage) p = e.p;
    } else {
      p = probe_pressure(kernel, h, fluid, cells, at, min_coverage);
    }
    if (!p) continue;  // this part of the sensor is dry: no load
    load += *p;
    wet = true;
  }
  if (!wet) return std::nullopt;
  return load / static_cast<double>(points.size());
}

double kernel_water_level(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& cells, double x, double z, double top,
                          double step, double level) {
  double above = 0;  // the coverage at the last point that stood above the level (0: none yet)
  for (int k = 0; k * step <= top + 1e-9 * top; ++k) {
    const double y = k * step, coverage = pressure_sum(kernel, h, fluid, cells, {x, y, z}).den;
    if (coverage > level) above = coverage;
    else if (above > 0) return y - step + step * (level - above) / (coverage - above);
  }
  return above > 0 ? top : 0.0;
}

EnergySample fluid_energy(const ParticleStore& f, const TaitEos& eos, double gravity, double t) {
  EnergySample e;
  e.t = t;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(f.size()); ++i) add_particle_energy(e, f, i, eos, gravity);
  return e;
}

void add_particle_energy(EnergySample& e, const ParticleStore& f, Eigen::Index i, const TaitEos& eos, double gravity) {
  e.kinetic += 0.5 * f.mass[i] * (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
  if (f.three_d()) e.kinetic += 0.5 * f.mass[i] * f.vz[i] * f.vz[i];
  e.potential += f.mass[i] * gravity * f.y[i];
  e.internal += f.mass[i] * eos.internal_energy(f.rho[i]);
}

Frame capture_frame(const ParticleStore& f, const std::vector<std::string>& fields, double t) {
  Frame frame{t, fields, {}};
  // Each particle's place in creation order: its id, unless some have left the run (overtopping),
  // when the ids left are ranked.
  std::vector<std::size_t> place(f.size());
  const bool all_there = std::all_of(f.id.begin(), f.id.end(), [n = f.size()](std::int32_t id) { return static_cast<std::size_t>(id) < n; });
  if (all_there) {
    for (std::size_t i = 0; i < f.size(); ++i) place[i] = static_cast<std::size_t>(f.id[i]);
  } else {
    std::vector<std::size_t> by_id(f.size());
    std::iota(by_id.begin(), by_id.end(), std::size_t{0});
    std::sort(by_id.begin(), by_id.end(), [&](std::size_t a, std::size_t b) { return f.id[a] < f.id[b]; });
    for (std::size_t k = 0; k < by_id.size(); ++k) place[by_id[k]] = k;
  }
  for (const std::string& name : fields) {
    const Field& src = name == "x"    ? f.x
                       : name == "y"  ? f.y
                       : name == "z"  ? f.z
                       : name == "vx" ? f.vx
                       : name == "vy" ? f.vy
                       : name == "vz" ? f.vz
                       : name == "p"  ? f.p
                                      : f.rho;
    std::vector<double> column(f.size());
    for (std::size_t i = 0; i < f.size(); ++i) column[place[i]] = src[static_cast<Eigen::Index>(i)];
    frame.values.push_back(std::move(column));
  }
  return frame;
}

}  // namespace dambreak
