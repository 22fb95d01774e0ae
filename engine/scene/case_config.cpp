#include "engine/scene/case_config.hpp"
#include "engine/geometry/bed_profile.hpp"
#include "engine/geometry/polygon.hpp"
#include "engine/reference/spheric_test2.hpp"
#include "engine/scene/box_faces.hpp"
#include "engine/scene/scene_geometry.hpp"
#include "engine/text/printf_string.hpp"

#include <algorithm>
#include <span>
#include <cmath>
#include <cstdio>
#include <string>

namespace dambreak {

namespace {
std::string idx(const char* list, std::size_t i) { return std::string("/") + list + "/" + std::to_string(i); }
void require(bool ok, const std::string& field, const std::string& message) {
  if (!ok) throw CaseError(field, message);
}
void require_count(std::size_t count, std::size_t limit, const std::string& field, const char* limit_name) {
  require(count <= limit, field, "has " + std::to_string(count) + " entries; at most " + std::to_string(limit) +
                                     " are allowed (" + limit_name + ")");
}
std::string seconds(double s) {
  return printf_string("%.3g s", s);
}
// Samples are taken at step ends, steps shortened to land on them; a step cannot exceed the
// acoustic one, so samples closer than it would force ever shorter steps until the guard's
// floor stops the run and blames the physics. Refused here instead.
void check_schedule(const Schedule& s, const std::string& at, const CaseConfig& c) {
  const double dt = acoustic_time_step(c);
  require(std::isfinite(s.every) && s.every >= 0, at + "/every", "sampling interval must be >= 0");
  require(s.every == 0 || s.every >= dt, at + "/every",
          "sampling every " + seconds(s.every) + " is faster than the time step (at most " + seconds(dt) +
              " here, CFL h / c0) can follow: give every >= " + seconds(dt));
  require(s.every > 0 || !s.times.empty(), at, "give either 'every' > 0 or a list of 'times'");
  require_count(s.times.size(), CountLimits::max_sample_times, at + "/times", "max_sample_times");
  for (std::size_t i = 0; i < s.times.size(); ++i)
    require(std::isfinite(s.times[i]) && s.times[i] >= 0 && s.times[i] <= c.time.end,
            at + "/times/" + std::to_string(i), "sample time must lie in [0, time.end]");
  std::vector<double> sorted = s.times;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    require(sorted[i] - sorted[i - 1] >= dt, at + "/times",
            "sample times " + seconds(sorted[i - 1]) + " and " + seconds(sorted[i]) + " lie closer together than the time step (at most " +
                seconds(dt) + " here) can follow");
}
}  // namespace

double smoothing_length(const CaseConfig& c) { return c.resolution.h_over_dx * c.resolution.dx; }

double fluid_particle_count(const CaseConfig& c) {
  const double dx = c.resolution.dx;
  double fluid = 0;
  double columns = 0;
  for (const auto& w : c.water) columns += std::round((w.x_max - w.x_min) / dx);
  // Column by column over a bed; on a flat floor, or past 10 million columns (the cost limit
  // refuses such a case anyway), the blocks' rectangles, an upper bound.
  if (c.dimension == 3) {  // boxes across the width (obstacles not subtracted: an upper bound)
    for (const auto& w : c.water) {
      const double width = w.z_min == 0 && w.z_max == 0 ? c.tank.width : w.z_max - w.z_min;
      fluid += std::round((w.x_max - w.x_min) / dx) * std::round(w.depth / dx) * std::max(1.0, std::round(width / dx));
    }
    return fluid;
  }
  const bool any_polygon = std::any_of(c.water.begin(), c.water.end(), [](const WaterBlock& w) { return !w.outline.empty(); });
  if (c.tank.bed.empty() || !(columns <= 1e7) || any_polygon) {
    for (const auto& w : c.water)
      fluid += w.outline.empty() ? std::round((w.x_max - w.x_min) / dx) * std::round(w.depth / dx) : std::abs(signed_area(w.outline)) / (dx * dx);
    return fluid;
  }
  const BedProfile bed(c.tank.bed);  // each column from the bed up (obstacles not subtracted: an upper bound)
  for (const auto& w : c.water) {
    const long columns = std::lround((w.x_max - w.x_min) / dx);
    for (long i = 0; i < columns; ++i)
      fluid += std::max(0.0, std::round((w.depth - bed.height(w.x_min + (static_cast<double>(i) + 0.5) * dx)) / dx));
  }
  return fluid;
}

bool shaped_geometry(const CaseConfig& c) {
  return !c.tank.bed.empty() || std::any_of(c.obstacles.begin(), c.obstacles.end(), [](const Obstacle& o) { return o.polygon(); });
}

double acoustic_time_step(const CaseConfig& c) { return c.time.cfl * smoothing_length(c) / sound_speed(c); }

double wall_sensor_x(const CaseConfig& c, WallSide wall, SensorPlacement placement) {
  const double inset = placement == SensorPlacement::Face ? 0.0 : 2 * smoothing_length(c);
  return wall == WallSide::Left ? inset : c.tank.length - inset;
}

SensorPlacement default_sensor_placement(BoundaryKind walls) {
  return walls_from_fluid(walls) ? SensorPlacement::Face : SensorPlacement::Inside;
}

double highest_water_level(const CaseConfig& c) {
  double h = 0;
  for (const auto& w : c.water) h = std::max(h, w.depth);
  return h;
}

double sound_speed(const CaseConfig& c) {
  return c.physics.c0 ? *c.physics.c0 : std::sqrt(200.0 * c.physics.gravity * highest_water_level(c));
}

const WaterBlock& reservoir(const CaseConfig& c) {
  if (c.water.empty()) throw CaseError("/water", "the case has no water");
  return *std::max_element(c.water.begin(), c.water.end(),
                           [](const WaterBlock& a, const WaterBlock& b) { return a.depth < b.depth; });
}

namespace {
// The JSON field an obstacle's outline came from: "/polygon", or "/polyline" for a plate.
std::string outline_field(const Obstacle& o) { return o.polyline.empty() ? "/polygon" : "/polyline"; }

// Counts first: the checks below visit every entry (water blocks pairwise).
void check_counts(const CaseConfig& c) {
  using L = CountLimits;
  require_count(c.water.size(), L::max_water_blocks, "/water", "max_water_blocks");
  require_count(c.obstacles.size(), L::max_obstacles, "/obstacles", "max_obstacles");
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    require_count(c.obstacles[i].slots.size(), L::max_slots, idx("obstacles", i) + "/slots", "max_slots");
    require_count(c.obstacles[i].outline.size(), L::max_outline_points, idx("obstacles", i) + outline_field(c.obstacles[i]),
                  "max_outline_points (a plate's outline has two points a point of its polyline)");
  }
  require_count(c.tank.bed.size(), L::max_outline_points, "/tank/bed", "max_outline_points");
  std::size_t scene_points = c.tank.bed.size();
  for (const auto& o : c.obstacles) scene_points += o.outline.size();
  for (const auto& w : c.water) scene_points += w.outline.size();
  require_count(scene_points, L::max_scene_points, "/obstacles", "max_scene_points: the bed's and the polygons' points together");
  const auto& o = c.outputs;
  if (o.gauges) require_count(o.gauges->x.size(), L::max_gauges, "/outputs/gauges/x", "max_gauges");
  if (o.probes) require_count(o.probes->points.size(), L::max_probe_points, "/outputs/probes/points", "max_probe_points");
  if (o.wall_pressure) require_count(o.wall_pressure->y.size(), L::max_wall_pressure_heights, "/outputs/wall_pressure/y", "max_wall_pressure_heights");
  if (o.face_pressure) require_count(o.face_pressure->sensors.size(), L::max_face_sensors, "/outputs/face_pressure/sensors", "max_face_sensors");
  if (o.frames) require_count(o.frames->fields.size(), L::max_frame_fields, "/outputs/frames/fields", "max_frame_fields");
  if (c.validation) require_count(c.validation->times.size(), L::max_validation_times, "/validation/times", "max_validation_times");
}
}  // namespace

namespace {

// The tank and the spacing.
void validate_tank_and_resolution(const CaseConfig& c) {
  const double dx = c.resolution.dx;
  require(std::isfinite(c.tank.length) && c.tank.length > 0, "/tank/length", "must be > 0");
  require(std::isfinite(c.tank.height) && c.tank.height > 0, "/tank/height", "must be > 0");
  require(std::isfinite(dx) && dx > 0, "/resolution/dx", "particle spacing must be > 0");
  require(dx <= c.tank.length / 4, "/resolution/dx", "spacing must resolve the tank (dx <= length / 4)");
  require(std::isfinite(c.resolution.h_over_dx) && c.resolution.h_over_dx >= 1.0 && c.resolution.h_over_dx <= 3.0,
          "/resolution/h_over_dx", "must lie in [1, 3]");
}

// The water blocks: inside the tank, resolved, apart.
void validate_water(const CaseConfig& c) {
  const double dx = c.resolution.dx;
  require(!c.water.empty(), "/water", "the case needs at least one water block");
  for (std::size_t i = 0; i < c.water.size(); ++i) {
    const auto& w = c.water[i];
    const auto at = idx("water", i);
    if (!w.outline.empty()) {  // a polygon: simple, inside the tank; its box is checked below
      const auto& p = w.outline;
      require(p.size() >= 3 && p.size() <= CountLimits::max_outline_points, at + "/polygon", "a polygon needs 3 to max_outline_points vertices");
      for (std::size_t k = 0; k < p.size(); ++k)
        require(std::isfinite(p[k].x) && std::isfinite(p[k].y) && p[k].x >= 0 && p[k].x <= c.tank.length && p[k].y >= 0 &&
                    p[k].y <= c.tank.height,
                at + "/polygon/" + std::to_string(k), "water must lie inside the tank");
      if (const auto crossing = first_crossing(p, true))
        throw CaseError(at + "/polygon/" + std::to_string(crossing->first), "the polygon intersects itself");
      require(std::abs(signed_area(p)) >= dx * dx, at + "/polygon", "the polygon must hold at least one cell of dx^2");
    }
    require(std::isfinite(w.x_min) && w.x_min >= 0, at + "/x_min", "water must lie inside the tank (x_min >= 0)");
    require(std::isfinite(w.x_max) && w.x_max <= c.tank.length, at + "/x_max", "water must lie inside the tank (x_max <= tank.length)");
    require(w.x_max - w.x_min >= dx, at + "/x_max", "block must be at least one spacing wide");
    require(std::isfinite(w.depth) && w.depth >= dx, at + "/depth", "depth must be at least one spacing");
    require(w.depth <= c.tank.height, at + "/depth", "water must not stand above the tank walls");
    require(std::isfinite(w.vx) && std::isfinite(w.vy), at + "/velocity", "must be finite");
    for (std::size_t j = 0; j < i; ++j)
      require(w.x_min >= c.water[j].x_max - 1e-12 || w.x_max <= c.water[j].x_min + 1e-12, at,
              "water blocks must not overlap (block " + std::to_string(j) + ")");
  }
}

// The obstacles and their slots.
void validate_obstacles(const CaseConfig& c) {
  const double dx = c.resolution.dx;
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const auto& o = c.obstacles[i];
    const auto at = idx("obstacles", i);
    require(o.name.size() <= 64, at + "/name", "at most 64 characters");
    for (std::size_t j = 0; j < i && !o.name.empty(); ++j)
      require(c.obstacles[j].name != o.name, at + "/name", "obstacle " + std::to_string(j) + " has this name already");
    if (o.polygon()) continue;  // validate_polygons
    require(std::isfinite(o.width) && o.width >= dx, at + "/width", "obstacle must be at least one spacing wide");
    require(std::isfinite(o.height) && o.height >= dx, at + "/height", "obstacle must be at least one spacing high");
    require(o.height <= c.tank.height, at + "/height", "obstacle must not stand above the tank walls");
    require(std::isfinite(o.x_min) && o.x_min >= 2 * dx && o.x_min + o.width <= c.tank.length - 2 * dx, at + "/x_min",
            "obstacle must stand inside the tank, clear of the walls by two spacings");
    double below = 0;
    for (std::size_t k = 0; k < o.slots.size(); ++k) {
      const auto& s = o.slots[k];
      const auto sat = at + "/slots/" + std::to_string(k);
      require(std::isfinite(s.y_min) && s.y_min >= below, sat + "/y_min", "slots must be sorted, apart, and above the floor");
      require(std::isfinite(s.y_max) && s.y_max - s.y_min >= dx, sat + "/y_max", "slot must be at least one spacing high");
      require(s.y_max <= o.height, sat + "/y_max", "slot must lie inside the obstacle");
      // mDBC mirrors wall particles up to 2h across the face: in a narrower slot the ghost nodes
      // of one side land in the solid of the other and the wall leaks (measured: a 2 dx slot).
      // Adami's walls leak there too (the paper's perforated obstacle at dx 0.01 m: fluid inside
      // the bar above the lowest slot at t = 0.165 s, with either pressure term).
      require(!walls_from_fluid(c.schemes.boundary) || s.y_max - s.y_min >= 4 * smoothing_length(c), sat + "/y_max",
              "with mdbc or adami walls a slot must be at least 4 h = " + std::to_string(4 * smoothing_length(c)) +
                  " m high (use a finer dx, or dynamic or repulsive walls)");
      below = s.y_max;
    }
  }
}

// The bed: a function of x across the tank, inside it.
void validate_bed(const CaseConfig& c) {
  const auto& bed = c.tank.bed;
  if (bed.empty()) return;
  const double dx = c.resolution.dx, L = c.tank.length;
  require(bed.size() >= 2, "/tank/bed", "a bed needs at least two points, at x = 0 and x = tank.length");
  for (std::size_t i = 0; i < bed.size(); ++i) {
    const auto at = "/tank/bed/" + std::to_string(i);
    require(std::isfinite(bed[i].x) && std::isfinite(bed[i].y), at, "must be two finite numbers [x, y]");
    require(bed[i].y >= 0 && bed[i].y <= c.tank.height - 2 * dx, at, "the bed must lie in [0, tank.height - 2 dx]");
    if (i > 0)
      require(bed[i].x > bed[i - 1].x, at,
              "the bed must be a function of x: x must increase along it (point " + std::to_string(i - 1) + " is at x = " +
                  printf_string("%g", bed[i - 1].x) + ")");
  }
  require(std::abs(bed.front().x) <= 1e-9, "/tank/bed/0", "the bed must start at x = 0");
  require(std::abs(bed.back().x - L) <= 1e-9 * std::max(1.0, L), "/tank/bed/" + std::to_string(bed.size() - 1),
          "the bed must end at x = tank.length");
}

// A polygon obstacle: simple, inside the tank, and at least a spacing thick everywhere, so that
// its walls hold particles through it (a thinner part would let water through). A plate's outline
// is checked the same way, each fault named at the point of its polyline it comes from.
void validate_polygons(const CaseConfig& c) {
  const double dx = c.resolution.dx, L = c.tank.length;
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const auto& o = c.obstacles[i];
    if (!o.polygon()) continue;
    const auto at = idx("obstacles", i) + outline_field(o);
    const auto& p = o.outline;
    const std::size_t n = o.polyline.size();
    // Outline vertex k of a plate lies beside polyline point k, or (on the way back) 2n - 1 - k.
    auto vertex_at = [&](std::size_t k) { return at + "/" + std::to_string(n == 0 ? k : (k < n ? k : 2 * n - 1 - k)); };
    if (n > 0) require(o.thickness >= dx * (1 - 1e-9), idx("obstacles", i) + "/thickness",
                       "a plate must be at least one spacing thick (dx = " + printf_string("%g", dx) + " m) for its wall to hold particles");
    require(p.size() >= 3, at, "a polygon needs at least three vertices");
    for (std::size_t k = 0; k < p.size(); ++k) {
      require(std::isfinite(p[k].x) && std::isfinite(p[k].y), vertex_at(k), "must be two finite numbers [x, y]");
      require(p[k].x >= 2 * dx && p[k].x <= L - 2 * dx && p[k].y >= 0 && p[k].y <= c.tank.height, vertex_at(k),
              "the obstacle must stand inside the tank, clear of the walls by two spacings");
      require(norm(p[(k + 1) % p.size()] - p[k]) > 1e-9 * std::max(1.0, L), vertex_at(k), "repeats the next vertex");
    }
    if (const auto crossing = first_crossing(p, true))
      throw CaseError(vertex_at(crossing->first),
                      n > 0 ? "the plate's outline crosses itself here (a turn too sharp for its thickness)"
                            : "the polygon intersects itself: its edge from vertex " + std::to_string(crossing->first) + " meets the edge from vertex " +
                                  std::to_string(crossing->second));
    // Moved half a spacing inwards, every edge must keep its direction and the outline stay
    // simple: else some part is under a spacing thick.
    Path clockwise(p.begin(), p.end());
    if (signed_area(clockwise) > 0) std::reverse(clockwise.begin(), clockwise.end());
    const Path inner = offset_to_right(clockwise, true, 0.5 * dx);
    const auto inner_crossing = first_crossing(inner, true);
    for (std::size_t k = 0; k < p.size(); ++k) {
      const std::size_t n = (k + 1) % p.size();
      const bool folds = inner_crossing && inner_crossing->first == k;
      if (folds || dot(inner[n] - inner[k], clockwise[n] - clockwise[k]) <= 0) {
        const std::size_t original = signed_area(p) > 0 ? p.size() - 1 - k : k;
        throw CaseError(vertex_at(original),
                        "the polygon is thinner than one spacing (dx = " + printf_string("%g", dx) +
                            " m) near this vertex: its wall cannot hold a particle there (make it thicker or dx finer)");
      }
    }
  }
}

// The third axis: what a 2D case must not give, what a 3D case needs, and the parts of the engine
// that are 2D only so far, refused before the run rather than run wrong.
void validate_dimension(const CaseConfig& c) {
  require(c.dimension == 2 || c.dimension == 3, "/dimension", "must be 2 or 3");
  const double dx = c.resolution.dx, W = c.tank.width;
  auto across_ok = [&](double lo, double hi) { return (lo == 0 && hi == 0) || (std::isfinite(lo) && std::isfinite(hi) && lo >= 0 && hi <= W && hi - lo >= dx); };
  if (c.dimension == 2) {
    require(c.tank.width == 0, "/tank/width", "only a 3D case (dimension 3) has a width");
    for (std::size_t i = 0; i < c.water.size(); ++i)
      require(c.water[i].z_min == 0 && c.water[i].z_max == 0, idx("water", i) + "/z_range", "only a 3D case (dimension 3) has a z range");
    for (std::size_t i = 0; i < c.obstacles.size(); ++i)
      require(c.obstacles[i].z_min == 0 && c.obstacles[i].z_max == 0, idx("obstacles", i) + "/z_range", "only a 3D case (dimension 3) has a z range");
    return;
  }
  require(std::isfinite(W) && W >= 4 * dx, "/tank/width", "a 3D tank needs a width of at least 4 dx");
  require(c.tank.bed.empty(), "/tank/bed", "a 3D tank has a flat floor (beds are 2D only so far)");
  require(!c.gate, "/gate", "a 3D case has no gate yet (the water is released at t = 0)");
  for (std::size_t i = 0; i < c.water.size(); ++i) {
    require(c.water[i].outline.empty(), idx("water", i) + "/polygon", "3D water is a box (polygons are 2D only)");
    require(across_ok(c.water[i].z_min, c.water[i].z_max), idx("water", i) + "/z_range",
            "must lie across the tank, in [0, tank.width], at least one spacing wide");
  }
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    const Obstacle& o = c.obstacles[i];
    require(!o.polygon(), idx("obstacles", i) + outline_field(o), "a 3D obstacle is a box (polygons and plates are 2D only)");
    require(o.slots.empty(), idx("obstacles", i) + "/slots", "a 3D obstacle has no slots yet");
    require(across_ok(o.z_min, o.z_max), idx("obstacles", i) + "/z_range", "must lie across the tank, in [0, tank.width], at least one spacing wide");
  }
  require(c.schemes.boundary != BoundaryKind::Repulsive, "/schemes/boundary",
          "3D walls are dynamic, mdbc or adami (the repulsive line is 2D only)");
  // Measured on SPHERIC test 2 at dx 0.02 m: without shifting, the water turning round the box's
  // vertical edges was drawn in through its front face beside them (t = 0.48 s with the Riemann
  // term, 0.51 s with the central one); with Fickian shifting it ran to 0.6 s, none lost.
  require(!adami_walls(c.schemes.boundary) || c.obstacles.empty() || c.schemes.shifting == ShiftingKind::Fickian, "/schemes/shifting",
          "in 3D, adami walls round an obstacle need fickian shifting (without it water leaked into a box at its edges)");
  require(c.physics.manning_n == 0, "/physics/manning_n", "bed friction is a 2D (depth-averaged) term");
  require(c.resolution.packing == PackingKind::Lattice, "/resolution/packing", "a 3D box tank's faces follow the lattice: its packing is lattice");
  require(!c.validation || c.validation->reference == ReferenceKind::SphericTest2, "/validation/reference",
          "the 3D reference is spheric-test2 (the others are 2D)");
  const auto& o = c.outputs;
  const std::pair<bool, const char*> two_d_only[] = {{o.probes.has_value(), "/outputs/probes"},
                                                     {o.splash.has_value(), "/outputs/splash"},   {o.runup.has_value(), "/outputs/runup"},
                                                     {o.wall_pressure.has_value(), "/outputs/wall_pressure"},
                                                     {o.cavities.has_value(), "/outputs/cavities"}};
  for (const auto& [asked, at] : two_d_only)
    require(!asked, at, "this output samples a 2D slice and is not yet measured in 3D (3D: front, gauges, face_pressure, energy, frames)");
}

// The gate and the physical constants.
void validate_gate_and_physics(const CaseConfig& c) {
  if (c.gate) require(std::isfinite(c.gate->lift_speed) && c.gate->lift_speed > 0, "/gate/lift_speed", "must be > 0 (omit the gate to remove it at t = 0)");
  // mDBC walls are not yet right on shaped scenes: relaxed, they rest on a slope as Adami's do, but
  // past a thin plate and a 20-degree wedge at dx 0.01 m mdbc-slip let water into the wedge's tip
  // (t = 0.755 s) and mdbc-no-slip grew the energy past the guard's limit (0.32 s), and over the
  // CADAM sill at dx 0.04 m mdbc-no-slip left the density band at 14.25 s, where with a flat floor
  // it runs the 40 s; Adami's walls ran both cases (docs/geometry.md).
  require(!shaped_geometry(c) || !modified_walls(c.schemes.boundary), "/schemes/boundary",
          "mdbc walls are not yet right on a scene with a bed or polygons (they let water into a wedge's tip and failed over a sill): "
          "take dynamic, repulsive, or adami-slip or adami-no-slip with packing \"relaxed\"");
  // Adami's walls need the water relaxed there: at rest on a 1-in-2 slope at dx 0.01 m they read
  // 13 to 17 % over hydrostatic on the face from the lattice, within 1.1 % relaxed (docs/geometry.md).
  require(!shaped_geometry(c) || !adami_walls(c.schemes.boundary) || c.resolution.packing == PackingKind::Relaxed, "/resolution/packing",
          "adami walls on a scene with a bed or polygons need packing \"relaxed\" (from the lattice they read 13-17 % over "
          "hydrostatic on a slope at rest)");
  const auto& ph = c.physics;
  require(std::isfinite(ph.rho0) && ph.rho0 > 0, "/physics/rho0", "must be > 0");
  require(std::isfinite(ph.gravity) && ph.gravity > 0, "/physics/gravity", "must be > 0");
  if (ph.c0) require(std::isfinite(*ph.c0) && *ph.c0 > 0, "/physics/c0", "must be > 0");
  require(std::isfinite(ph.gamma) && ph.gamma >= 1, "/physics/gamma", "must be >= 1");
  require(std::isfinite(ph.alpha) && ph.alpha >= 0, "/physics/alpha", "must be >= 0");
  require(std::isfinite(ph.beta) && ph.beta >= 0, "/physics/beta", "must be >= 0");
  require(std::isfinite(ph.nu) && ph.nu > 0 && ph.nu <= 1.0, "/physics/nu", "kinematic viscosity must lie in (0, 1] m^2/s");
  // Natural channels reach n = 0.1 s m^-1/3 (Chow 1959, table 5-6); beyond, the law is no longer a bed's.
  require(std::isfinite(ph.manning_n) && ph.manning_n >= 0 && ph.manning_n <= 0.1, "/physics/manning_n",
          "Manning's n must lie in [0, 0.1] s m^-1/3 (0: no bed friction)");
}

// The schemes, the combinations they refuse, and the time control.
void validate_schemes_and_time(const CaseConfig& c) {
  require(c.schemes.shepard_every >= 0, "/schemes/shepard_every", "must be >= 0 (0: never)");
  require(std::isfinite(c.schemes.delta) && c.schemes.delta >= 0 && c.schemes.delta <= 1, "/schemes/delta", "must lie in [0, 1]");
  require(c.schemes.pressure != PressureKind::Riemann || c.schemes.diffusion == DiffusionKind::None, "/schemes/diffusion",
          "the riemann pressure term dissipates density jumps itself: set diffusion to none with it");
  // Explicit in time, the Riemann term's dissipation has a step limit of its own, just above the
  // default: on the paper's obstacle at dx 0.01 m with Beeman, CFL 0.22 drove the density out of
  // the guard's band by t = 0.1 s and 0.25-0.4 grew the energy by 2.3-50 %, on Adami and dynamic
  // walls alike; 0.2 ran every case of the report.
  // In 3D, with about three times the neighbours, the limit is lower: a box tank at rest (dx 0.02 m)
  // ran at 0.17 and left the density band at 0.18.
  const double riemann_cfl = c.dimension == 3 ? 0.15 : 0.2;
  require(c.schemes.pressure != PressureKind::Riemann || c.schemes.integrator != IntegratorKind::Beeman || c.time.cfl <= riemann_cfl + 1e-12,
          "/time/cfl",
          c.dimension == 3 ? "in 3D, with the riemann pressure term and the beeman integrator the step must keep CFL <= 0.15 (measured unstable at 0.18)"
                           : "with the riemann pressure term and the beeman integrator the step must keep CFL <= 0.2 (measured unstable at 0.22)");
  require(c.schemes.pressure != PressureKind::Riemann || c.schemes.boundary != BoundaryKind::Repulsive, "/schemes/boundary",
          "the riemann pressure term needs layered walls (dynamic, mdbc-* or adami-*), not the repulsive line");
  // Relaxed against the repulsive line, which fills no kernel's depth, the water would be drawn into the wall.
  require(c.resolution.packing != PackingKind::Relaxed || layered_walls(c.schemes.boundary), "/resolution/packing",
          "relaxed packing needs layered walls (dynamic, mdbc-* or adami-*), not the repulsive line");
  require(std::isfinite(c.time.end) && c.time.end > 0, "/time/end", "must be > 0");
  require(std::isfinite(c.time.cfl) && c.time.cfl > 0 && c.time.cfl <= 1, "/time/cfl", "must lie in (0, 1]");
}

// Each output: its schedule and where it samples.
void validate_outputs(const CaseConfig& c) {
  const auto& o = c.outputs;
  if (o.front) check_schedule(o.front->when, "/outputs/front", c);
  if (o.gauges) {
    check_schedule(o.gauges->when, "/outputs/gauges", c);
    require(!o.gauges->x.empty(), "/outputs/gauges/x", "give at least one gauge position");
    for (std::size_t i = 0; i < o.gauges->x.size(); ++i)
      require(o.gauges->x[i] >= 0 && o.gauges->x[i] <= c.tank.length, "/outputs/gauges/x/" + std::to_string(i), "gauge must lie inside the tank");
    const auto& z = o.gauges->z;
    if (c.dimension == 2) require(z.empty(), "/outputs/gauges/z", "only a 3D case (dimension 3) places gauges across the width");
    else require(z.size() == o.gauges->x.size(), "/outputs/gauges/z", "a 3D gauge stands at (x, z): give one z for each x");
    for (std::size_t i = 0; i < z.size(); ++i)
      require(z[i] >= 0 && z[i] <= c.tank.width, "/outputs/gauges/z/" + std::to_string(i), "gauge must lie inside the tank, in [0, tank.width]");
  }
  if (o.probes) {
    check_schedule(o.probes->when, "/outputs/probes", c);
    require(!o.probes->points.empty(), "/outputs/probes/points", "give at least one probe point");
    for (std::size_t i = 0; i < o.probes->points.size(); ++i) {
      const auto& pt = o.probes->points[i];
      require(pt.x >= 0 && pt.x <= c.tank.length && pt.y >= 0 && pt.y <= c.tank.height,
              "/outputs/probes/points/" + std::to_string(i), "probe must lie inside the tank");
    }
  }
  if (o.frames) {
    check_schedule(o.frames->when, "/outputs/frames", c);
    static const char* known[] = {"x", "y", "vx", "vy", "p", "rho", "z", "vz"};
    const auto known_here = std::span(known).first(c.dimension == 3 ? 8 : 6);  // z and vz in 3D only
    for (std::size_t i = 0; i < o.frames->fields.size(); ++i)
      require(std::find_if(known_here.begin(), known_here.end(), [&](const char* k) { return o.frames->fields[i] == k; }) != known_here.end(),
              "/outputs/frames/fields/" + std::to_string(i),
              "unknown field '" + o.frames->fields[i] + (c.dimension == 3 ? "' (x, y, z, vx, vy, vz, p, rho)" : "' (x, y, vx, vy, p, rho; z and vz in 3D)"));
    for (std::size_t i = 0; i < o.frames->fields.size(); ++i)
      require(std::count(o.frames->fields.begin(), o.frames->fields.begin() + static_cast<long>(i), o.frames->fields[i]) == 0,
              "/outputs/frames/fields/" + std::to_string(i), "field '" + o.frames->fields[i] + "' is listed twice");
  }
  if (o.energy) check_schedule(o.energy->when, "/outputs/energy", c);
  if (o.splash) {
    check_schedule(o.splash->when, "/outputs/splash", c);
    require(o.splash->x_min < o.splash->x_max && o.splash->x_min >= 0 && o.splash->x_max <= c.tank.length, "/outputs/splash/x_range",
            "must be an interval inside the tank");
  }
  if (o.runup) {
    check_schedule(o.runup->when, "/outputs/runup", c);
    require(o.runup->distance > 0 && o.runup->distance < c.tank.length / 2, "/outputs/runup/distance", "must lie in (0, length / 2)");
  }
  if (o.wall_pressure) {
    check_schedule(o.wall_pressure->when, "/outputs/wall_pressure", c);
    require(!o.wall_pressure->y.empty(), "/outputs/wall_pressure/y", "give at least one height");
    const double d = o.wall_pressure->diameter, fc = o.wall_pressure->cutoff_hz, every = o.wall_pressure->when.every;
    require(std::isfinite(d) && d >= 0 && d <= c.tank.height, "/outputs/wall_pressure/diameter", "sensor diameter must lie in [0, tank.height] m");
    require(std::isfinite(fc) && fc >= 0, "/outputs/wall_pressure/cutoff_hz", "cut-off frequency must be >= 0 Hz");
    require(fc == 0 || every > 0, "/outputs/wall_pressure/cutoff_hz", "a low-pass filter needs uniform sampling: give 'every'");
    require(fc == 0 || fc < 0.5 / every, "/outputs/wall_pressure/cutoff_hz",
            "cut-off must lie below the Nyquist frequency 0.5 / every = " + std::to_string(every > 0 ? 0.5 / every : 0.0) + " Hz");
    for (std::size_t i = 0; i < o.wall_pressure->y.size(); ++i)
      require(o.wall_pressure->y[i] >= 0 && o.wall_pressure->y[i] <= c.tank.height, "/outputs/wall_pressure/y/" + std::to_string(i),
              "must lie on the wall, in [0, tank.height]");
  }
  if (o.face_pressure) {
    const auto& f = *o.face_pressure;
    check_schedule(f.when, "/outputs/face_pressure", c);
    require(!f.sensors.empty(), "/outputs/face_pressure/sensors", "give at least one sensor");
    require(std::isfinite(f.diameter) && f.diameter >= 0 && f.diameter <= c.tank.height, "/outputs/face_pressure/diameter",
            "sensor diameter must lie in [0, tank.height] m");
    std::optional<SceneGeometry> plane;  // 2D: the faces of the scene's outlines
    if (c.dimension != 3) plane.emplace(c);
    for (std::size_t k = 0; k < f.sensors.size(); ++k) {
      const FaceSensorSpot& spot = f.sensors[k];
      const std::string at = "/outputs/face_pressure/sensors/" + std::to_string(k);
      if (c.dimension == 3) {
        require(spot.point && spot.z, at + "/point", "a 3D sensor is a point [x, y, z] on a face (edges and distances are 2D only)");
        locate_box_face_sensor(c, {spot.point->x, spot.point->y, *spot.z}, at);
      } else {
        require(!spot.z, at + "/point", "a 2D sensor's point is [x, y]");
        locate_face_sensor(c, *plane, spot, at);
      }
    }
  }
  if (o.cavities) {
    check_schedule(o.cavities->when, "/outputs/cavities", c);
    require(!shaped_geometry(c), "/outputs/cavities", "enclosed air is measured in scenes of rectangles on a flat floor only");
  }
}

// SPHERIC test 2: the gauges' depths hold for MARIN's tank, water and box only.
void validate_spheric_test2(const CaseConfig& c) {
  using G = SphericTest2Geometry;
  const auto near = [](double a, double b) { return std::abs(a - b) < 1e-9; };
  const bool box = c.obstacles.size() == 1 && !c.obstacles[0].polygon() && near(c.obstacles[0].x_min, G::box_x) &&
                   near(c.obstacles[0].width, G::box_length) && near(c.obstacles[0].height, G::box_height) &&
                   near(c.obstacles[0].z_min, G::box_z_min) && near(c.obstacles[0].z_max, G::box_z_max);
  require(c.dimension == 3 && near(c.tank.length, G::tank_length) && near(c.tank.width, G::tank_width) && c.water.size() == 1 &&
              c.water[0].x_min == 0 && near(c.water[0].x_max, G::water_length) && near(c.water[0].depth, G::water_depth) &&
              c.water[0].z_min == 0 && c.water[0].z_max == 0 && box,
          "/validation/reference",
          "spheric-test2 compares with MARIN's 3D tank: 3.22 x 1.0 m wide, 0.55 m of water 1.228 m long across the whole width, and the "
          "0.161 m box at x = 2.3955 m, z = 0.2985-0.7015 m (the preset)");
}

// The reference compared with, and the stability guard.
void validate_validation_and_guard(const CaseConfig& c) {
  if (c.validation && c.validation->reference == ReferenceKind::SphericTest2) {
    validate_spheric_test2(c);
  } else if (c.validation) {
    const auto& v = *c.validation;
    if (v.reference == ReferenceKind::HiverSill) {
      // The gauges' depths hold for that flume's water: a reservoir 0.75 m deep behind 15.5 m, a
      // sill from 25.5 to 31.5 m; a case that moves them compares with nothing.
      const auto& res = reservoir(c);
      const BedProfile bed(c.tank.bed);
      require(!c.tank.bed.empty() && std::abs(bed.highest() - 0.4) < 1e-9 && std::abs(bed.height(28.5) - 0.4) < 1e-9 &&
                  bed.height(25.5) < 1e-9 && bed.height(31.5) < 1e-9 && c.tank.length >= 35.5 + 2 * c.resolution.dx,
              "/validation/reference", "hiver-sill compares with the CADAM flume: a bed with the 0.4 m sill from x = 25.5 to 31.5 m (crest at 28.5 m), the tank past 35.5 m");
      require(res.x_min <= 1e-12 && std::abs(res.x_max - 15.5) < 1e-9 && std::abs(res.depth - 0.75) < 1e-9, "/validation/reference",
              "hiver-sill compares with the CADAM flume: its reservoir is 0.75 m deep from x = 0 to the gate at 15.5 m");
    } else {
      require(!shaped_geometry(c), "/validation/reference", "this reference is for a flat floor and rectangular obstacles, without a bed or polygons");
    }
    if (v.reference == ReferenceKind::HiverSill) {
      // checked above
    } else if (v.reference == ReferenceKind::Buchner) {
      require(c.water.size() == 1 && c.obstacles.empty() && c.water[0].x_min <= 1e-12 && 0.16 < c.tank.height, "/validation/reference",
              "Buchner's P1 is a single column against the left wall, sensor on the right wall at y = 0.16 m");
      require(v.sensor_y > 0 && v.sensor_y < c.tank.height, "/validation/sensor_y", "must lie on the right wall, in (0, tank.height)");
    } else if (v.reference != ReferenceKind::MartinMoyce) {
      require(!v.times.empty(), "/validation/times", "give the times at which to compare depth profiles");
      for (std::size_t i = 0; i < v.times.size(); ++i)
        require(v.times[i] > 0 && v.times[i] <= c.time.end, "/validation/times/" + std::to_string(i), "must lie in (0, time.end]");
      require(v.x_min < v.x_max && v.x_min >= 0 && v.x_max <= c.tank.length, "/validation/x_range", "must be an interval inside the tank");
      require(c.obstacles.empty() && !c.gate, "/validation/reference", "the shallow-water closed forms hold only without obstacles or gate");
      const auto& res = reservoir(c);
      require(res.x_min <= 1e-12, "/validation/reference", "the closed forms need the reservoir against the left wall");
      const bool wet = c.water.size() > 1;
      if (v.reference == ReferenceKind::Ritter)
        require(!wet, "/validation/reference", "Ritter's solution is for a dry bed; this case has tailwater (use 'stoker')");
      else
        require(wet && c.water.size() == 2, "/validation/reference", "Stoker's solution needs one tailwater block beside the reservoir");
    } else {
      require(c.water.size() == 1 && c.obstacles.empty() && c.water[0].x_min <= 1e-12, "/validation/reference",
              "Martin & Moyce is a single column against the left wall on a dry floor");
    }
  }
  require(c.guard.density_min > 0 && c.guard.density_min < 1 && c.guard.density_max > 1, "/guard", "density band must bracket 1");
  require(c.guard.dt_floor_ratio > 0 && c.guard.dt_floor_ratio < 1, "/guard/dt_floor_ratio", "must lie in (0, 1)");
  require(std::isfinite(c.guard.energy_growth) && c.guard.energy_growth > 0, "/guard/energy_growth", "must be > 0");
}

}  // namespace

void validate_case(const CaseConfig& c) {
  check_counts(c);
  validate_dimension(c);
  validate_tank_and_resolution(c);
  validate_water(c);
  validate_obstacles(c);
  validate_bed(c);
  validate_polygons(c);
  validate_gate_and_physics(c);
  validate_schemes_and_time(c);
  validate_outputs(c);
  validate_validation_and_guard(c);
}

}  // namespace dambreak
