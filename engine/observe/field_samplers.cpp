#include "engine/observe/field_samplers.hpp"

#include <algorithm>
#include <cmath>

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
WeightedSum pressure_sum(KernelKind kernel, double h, const ParticleStore& s, const CellList& cells, double x, double y) {
  WeightedSum sum;
  with_kernel(kernel, h, [&](const auto& k) {
    cells.for_each_neighbour_range(x, y, [&](IndexRange r) {
      for (std::int32_t j = r.begin; j < r.end; ++j) {
        const double wv = k.w(std::hypot(x - s.x[j], y - s.y[j])) * s.mass[j] / s.rho[j];
        sum.num += s.p[j] * wv;
        sum.den += wv;
      }
    });
  });
  return sum;
}
}  // namespace

std::optional<double> probe_pressure(KernelKind kernel, double h, const ParticleStore& fluid, const CellList& cells,
                                     double x, double y, double min_coverage) {
  const WeightedSum f = pressure_sum(kernel, h, fluid, cells, x, y);
  if (f.den < min_coverage) return std::nullopt;
  return f.num / f.den;
}

std::optional<double> sensor_pressure(KernelKind kernel, double h, double gravity, const ParticleStore& fluid, const CellList& cells,
                                      const SensorSite& site, double min_coverage) {
  // A point every h/4 across the face, 3 to 64 of them (a wide face at a fine dx costs no more).
  const double diameter = site.diameter;
  const int points = diameter > 0 ? std::clamp(static_cast<int>(std::ceil(std::min(diameter / (0.25 * h), 64.0))), 3, 64) : 1;
  double load = 0;
  bool wet = false;
  for (int k = 0; k < points; ++k) {
    // Along (0, 1) these are the side wall's points to the last bit: x - 0 + 0 is x.
    const double s0 = 0.5 * diameter, sk = diameter * (k + 0.5) / points;
    const double xk = diameter > 0 ? site.x - s0 * site.along_x + sk * site.along_x : site.x;
    const double yk = diameter > 0 ? site.y - s0 * site.along_y + sk * site.along_y : site.y;
    std::optional<double> p;
    if (site.placement == SensorPlacement::Face) {
      const ExtrapolatedPressure e = extrapolated_pressure(kernel, h, gravity, fluid, cells, xk, yk);
      if (e.coverage >= kFaceCoverageShare * min_coverage) p = e.p;
    } else {
      p = probe_pressure(kernel, h, fluid, cells, xk, yk, min_coverage);
    }
    if (!p) continue;  // this part of the sensor is dry: no load
    load += *p;
    wet = true;
  }
  if (!wet) return std::nullopt;
  return load / points;
}

EnergySample fluid_energy(const ParticleStore& f, const TaitEos& eos, double gravity, double t) {
  EnergySample e;
  e.t = t;
  for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(f.size()); ++i) {
    e.kinetic += 0.5 * f.mass[i] * (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]);
    if (f.three_d()) e.kinetic += 0.5 * f.mass[i] * f.vz[i] * f.vz[i];
    e.potential += f.mass[i] * gravity * f.y[i];
    e.internal += f.mass[i] * eos.internal_energy(f.rho[i]);
  }
  return e;
}

Frame capture_frame(const ParticleStore& f, const std::vector<std::string>& fields, double t) {
  Frame frame{t, fields, {}};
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
    for (std::size_t i = 0; i < f.size(); ++i) column[static_cast<std::size_t>(f.id[i])] = src[static_cast<Eigen::Index>(i)];
    frame.values.push_back(std::move(column));
  }
  return frame;
}

}  // namespace dambreak
