#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "engine/scene/fill_relaxation.hpp"
#include "engine/scene/scene.hpp"
#include "engine/scene/scene_geometry.hpp"

namespace dambreak {

double hydrostatic_density(double depth, double rho0, double gravity, double tait_b, double gamma) {
  return rho0 * std::pow(1.0 + rho0 * gravity * depth / tait_b, 1.0 / gamma);
}

namespace {

int cells_along(double length, double dx) { return std::max(1, static_cast<int>(std::lround(length / dx))); }

// The water's surface over (x, y) inside a polygon of water: the lowest of its edges above the point.
double surface_above(const Path& outline, double x, double y) {
  double top = y;
  bool found = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++) {
    const Point a = outline[j], b = outline[i];
    if ((a.x > x) == (b.x > x)) continue;
    const double yc = a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
    if (yc >= y && (!found || yc < top)) top = yc, found = true;
  }
  return top;
}

// Points kept at least `apart` from each other, found by cells of side `cell`.
class SpacedPoints {
 public:
  SpacedPoints(double apart, double cell) : apart2_(apart * apart), cell_(cell) {}
  bool crowded(Point p) const {
    const long ci = cell_of(p.x), cj = cell_of(p.y);
    for (long i = ci - 1; i <= ci + 1; ++i)
      for (long j = cj - 1; j <= cj + 1; ++j) {
        const auto it = kept_.find(key(i, j));
        if (it == kept_.end()) continue;
        for (const Point& q : it->second)
          if (dot(q - p, q - p) < apart2_) return true;
      }
    return false;
  }
  void keep(Point p) { kept_[key(cell_of(p.x), cell_of(p.y))].push_back(p); }

 private:
  long cell_of(double v) const { return std::lround(std::floor(v / cell_)); }
  static long long key(long i, long j) { return i * 4000003LL + j; }
  double apart2_, cell_;
  std::unordered_map<long long, std::vector<Point>> kept_;
};

struct Builder {
  const CaseConfig& cfg;
  double dx, rho0, g, tait_b, gamma, water_top;
  std::vector<Box> solids;  // every solid box: tank walls, floor, obstacle parts, gate
  const SceneGeometry* shape = nullptr;  // a shaped scene: its solids, in place of the boxes (but the gate's)

  double density_at(double y, double surface) const {
    return hydrostatic_density(std::max(0.0, surface - y), rho0, g, tait_b, gamma);
  }
  bool inside_solid(double x, double y) const {
    if (shape && !shape->in_water_region({x, y})) return true;
    return std::any_of(solids.begin(), solids.end(), [&](const Box& b) { return b.contains(x, y); });
  }

  // Dynamic boundary particles (Crespo et al. 2007): a lattice filling each solid box,
  // hydrostatic density where water stands against it so the start is at rest.
  void fill_box(std::vector<NewParticle>& walls, const Box& b) const {
    const int ni = cells_along(b.x_max - b.x_min, dx), nj = cells_along(b.y_max - b.y_min, dx);
    const double sx = (b.x_max - b.x_min) / ni, sy = (b.y_max - b.y_min) / nj;
    for (int i = 0; i < ni; ++i)
      for (int j = 0; j < nj; ++j) {
        const double x = b.x_min + (i + 0.5) * sx, y = b.y_min + (j + 0.5) * sy;
        walls.push_back({x, y, density_at(y, surface_near(x)), rho0 * dx * dx});
      }
  }
  // Repulsive boundary particles (Monaghan & Kos 1999): one line along each face that water can
  // touch, half a spacing behind it (like the first layer of dynamic particles), with the face's
  // outward normal (corners get the diagonal).
  void outline_box(std::vector<NewParticle>& walls, const Box& b, bool on_floor) const {
    auto emit = [&](double x, double y, double nx, double ny) {
      if (!inside_solid(x + 0.5 * dx * nx, y + 0.5 * dx * ny)) add_oriented(walls, x, y, nx, ny);  // skip hidden faces
    };
    const int ni = cells_along(b.x_max - b.x_min, dx), nj = cells_along(b.y_max - b.y_min, dx);
    for (int i = 0; i <= ni; ++i) {
      const double x = b.x_min + (b.x_max - b.x_min) * i / ni;
      const double corner = (i == 0) ? -1 : (i == ni ? 1 : 0);
      emit(x, b.y_max, corner, 1);
      if (!on_floor) emit(x, b.y_min, corner, -1);
    }
    for (int j = 1; j < nj; ++j) {
      const double y = b.y_min + (b.y_max - b.y_min) * j / nj;
      emit(b.x_min, y, -1, 0);
      emit(b.x_max, y, 1, 0);
    }
  }
  void add_oriented(std::vector<NewParticle>& walls, double x, double y, double nx, double ny) const {
    const double px = x - 0.5 * dx * nx, py = y - 0.5 * dx * ny, len = std::hypot(nx, ny);
    walls.push_back({px, py, density_at(py, surface_near(px)), rho0 * dx * dx, 0, 0, nx / len, ny / len});
  }
  // Walls of any shape: `layers` rows behind every wet face, row k the solids' paths moved
  // (k + 1/2) dx into the solid and sampled every dx (on a rectangle, the lattice of fill_box).
  // A point is kept in the solid within the rows' depth of a wet face and at least 0.6 dx from
  // every point kept before it: rows moved past a concave corner, or into another solid, overlap.
  // One row (repulsive walls) carries the unit normal towards its face.
  std::vector<std::pair<Path, bool>> solid_paths() const {
    std::vector<std::pair<Path, bool>> paths{{shape->tank_outline(), false}};
    for (const Path& o : shape->obstacles()) paths.push_back({o, true});
    return paths;
  }
  // Returns the particles laid behind each path (the tank's, then each obstacle part's).
  std::vector<std::size_t> shape_walls(std::vector<NewParticle>& walls, int layers) const {
    const double depth = layers * dx;
    SpacedPoints kept(0.6 * dx, dx);
    const auto paths = solid_paths();
    std::vector<std::size_t> per_path(paths.size(), 0);
    for (int k = 0; k < layers; ++k)
      for (std::size_t q = 0; q < paths.size(); ++q)
        for (const Point& p : sample_path(offset_to_right(paths[q].first, paths[q].second, (k + 0.5) * dx), paths[q].second, dx)) {
          if (shape->in_water_region(p)) continue;
          const Point face = shape->nearest_wet_point(p), to_face = face - p;
          const double d = norm(to_face);
          if (d < 0.25 * dx || d > depth || kept.crowded(p)) continue;
          kept.keep(p);
          ++per_path[q];
          const double nx = layers == 1 ? to_face.x / d : 0, ny = layers == 1 ? to_face.y / d : 0;
          walls.push_back({p.x, p.y, density_at(p.y, surface_near(p.x)), rho0 * dx * dx, 0, 0, nx, ny});
        }
    return per_path;
  }
  // Modified dynamic walls (English et al. 2022): each wall particle points at the nearest point
  // of a face that water can touch (inside the tank, outside every solid); its ghost node lies
  // twice as far along that vector, mirrored across the face. Corner particles point at the corner:
  // in a convex corner, one as near to both faces, not at the first face found. Pointing at
  // that face, it took the water beside the other face for water behind its own (pair_terms.hpp's
  // contact spring, no_penetration.hpp): at rest beside a box, jets of 3 m/s up the box's sides.
  void point_at_faces(std::vector<NewParticle>& walls) const {
    if (shape) {  // the nearest point of a wet face, a corner where that is nearest
      for (NewParticle& w : walls) {
        const Point p{w.x, w.y};
        Point q = shape->nearest_wet_point(p);
        // A particle of the first row (within 0.6 dx of its face, as pair_terms.hpp counts it)
        // pushes along a spacing of its face each way: within a spacing of a convex corner that
        // reaches round it, into the water beside the next face. It points at the corner, as a
        // lattice's corner particle does, and so is no first-row particle.
        if (norm(q - p) < 0.6 * dx)
          for (const Point& e : shape->convex_corners())
            if (norm(q - e) < dx) q = e;
        w.nx = q.x - w.x, w.ny = q.y - w.y;
      }
      return;
    }
    const double eps = 1e-6 * dx, tie = 1e-9 * dx;
    auto wet = [&](double x, double y) { return x > 0 && x < cfg.tank.length && y > 0 && !inside_solid(x, y); };
    for (NewParticle& w : walls) {
      double best = std::numeric_limits<double>::infinity(), ox = 0, oy = 0;
      auto consider = [&](double qx, double qy) {
        const double dx_ = qx - w.x, dy_ = qy - w.y, d = std::hypot(dx_, dy_);
        if (d <= 0 || d > best + tie || !wet(qx + eps * dx_ / d, qy + eps * dy_ / d)) return;
        if (d < best - tie) {
          best = d, ox = dx_, oy = dy_;
          return;
        }
        // As near to a second face at right angles: the particle sits in a convex corner.
        if (std::abs(dx_ * ox + dy_ * oy) <= tie * d) ox += dx_, oy += dy_;
      };
      for (const Box& b : solids) {
        const double cx = std::clamp(w.x, b.x_min, b.x_max), cy = std::clamp(w.y, b.y_min, b.y_max);
        consider(cx, b.y_min), consider(cx, b.y_max), consider(b.x_min, cy), consider(b.x_max, cy);
      }
      w.nx = ox, w.ny = oy;  // stays zero for a particle with no wet face (it then keeps rho0)
    }
  }
  // No solid within `margin` of p.
  bool clear_of_solids(Point p, double margin) const {
    if (shape && (!shape->in_water_region(p) || shape->distance_to_wet_face(p) < margin)) return false;
    return std::none_of(solids.begin(), solids.end(), [&](const Box& s) {
      return Box{s.x_min - margin, s.y_min - margin, s.x_max + margin, s.y_max + margin}.contains(p.x, p.y);
    });
  }
  // The surface over the point (x, y) of water block k.
  double block_surface(std::size_t k, double x, double y) const {
    const WaterBlock& w = cfg.water[k];
    return w.outline.empty() ? w.depth : surface_above(w.outline, x, y);
  }
  // resolution.packing = "relaxed": the fluid relaxed among the walls and the lattice continued a
  // kernel's reach past each block's free edges (held, so that a free surface keeps its place),
  // then hydrostatic again where each particle now lies.
  SceneSummary::Packing relax(std::vector<NewParticle>& fluid, const std::vector<std::size_t>& block_of, const std::vector<NewParticle>& walls,
                              double h) const {
    std::vector<Point> pts, fixed;
    SpacedPoints water(0.5 * dx, dx);
    for (const NewParticle& f : fluid) pts.push_back({f.x, f.y}), water.keep({f.x, f.y});
    for (const NewParticle& w : walls) fixed.push_back({w.x, w.y});
    const int reach = static_cast<int>(std::ceil(2.0 * h / dx - 1e-9));
    for (const WaterBlock& w : cfg.water) {
      const int ni = cells_along(w.x_max - w.x_min, dx), nj = cells_along(w.depth, dx);
      for (int i = -reach; i < ni + reach; ++i)
        for (int j = 0; j < nj + reach; ++j) {
          const Point p{w.x_min + (i + 0.5) * dx, (j + 0.5) * dx};
          if (!clear_of_solids(p, 0.5 * dx * (1 - 1e-9)) || water.crowded(p)) continue;
          fixed.push_back(p);
        }
    }
    RelaxationSettings settings;
    settings.dx = dx, settings.h = h, settings.kernel = cfg.schemes.kernel;
    // A particle stays in its block's water (within its ends, under its surface less half a
    // spacing, where the top row's centres lie), and a quarter spacing off every face once it is that far.
    const double margin = 0.25 * dx;
    auto allowed = [&](std::size_t i, Point from, Point to) {
      const WaterBlock& w = cfg.water[block_of[i]];
      if (to.x < w.x_min || to.x > w.x_max || to.y > block_surface(block_of[i], to.x, to.y) - 0.5 * dx * (1 - 1e-9)) return false;
      if (clear_of_solids(to, margin)) return true;
      return clear_of_solids(to, 0) && (!shape || shape->distance_to_wet_face(to) > shape->distance_to_wet_face(from));
    };
    const RelaxationReport r = relax_fill(pts, fixed, settings, allowed);
    for (std::size_t i = 0; i < fluid.size(); ++i) {
      NewParticle& f = fluid[i];
      f.x = pts[i].x, f.y = pts[i].y;
      f.rho = density_at(f.y, block_surface(block_of[i], f.x, f.y));
      f.mass = f.rho * dx * dx;
    }
    return {r.iterations, r.moved, r.largest_move, r.residual_before, r.residual_after};
  }
  double surface_near(double x) const {  // water level beside a wall particle at x (0 if dry)
    double best = 0, dist = 1e300;
    for (const auto& w : cfg.water) {
      const double d = x < w.x_min ? w.x_min - x : (x > w.x_max ? x - w.x_max : 0.0);
      if (d < dist - 1e-12) dist = d, best = w.depth;
    }
    return dist <= 3.5 * dx ? best : 0.0;
  }
};

// The obstacle each solid part belongs to, in the order the parts are built (a slotted rectangle
// is several parts), and the obstacles' names.
std::vector<std::size_t> part_owners(const CaseConfig& cfg) {
  std::vector<std::size_t> owners;
  for (std::size_t k = 0; k < cfg.obstacles.size(); ++k)
    for (std::size_t n = obstacle_outlines(cfg.obstacles[k]).size(); n > 0; --n) owners.push_back(k);
  return owners;
}
// The tank's parts, then one entry an obstacle (its parts summed).
std::vector<ScenePart> wall_parts(const CaseConfig& cfg, std::size_t tank, const std::vector<std::size_t>& per_part) {
  std::vector<ScenePart> parts{{"tank", tank}};
  for (std::size_t k = 0; k < cfg.obstacles.size(); ++k) parts.push_back({obstacle_name(cfg, k), 0});
  const std::vector<std::size_t> owners = part_owners(cfg);
  assert(owners.size() == per_part.size());  // both builders lay the parts obstacle_outlines gives, in its order
  for (std::size_t q = 0; q < per_part.size(); ++q) parts[1 + owners[q]].particles += per_part[q];
  return parts;
}

}  // namespace

std::string obstacle_name(const CaseConfig& cfg, std::size_t k) {
  return cfg.obstacles[k].name.empty() ? "obstacle " + std::to_string(k) : cfg.obstacles[k].name;
}

Scene build_scene(const CaseConfig& cfg) {
  if (cfg.dimension == 3) return build_box_scene(cfg);
  validate_case(cfg);
  const double dx = cfg.resolution.dx, h = smoothing_length(cfg), c0 = sound_speed(cfg);
  const double rho0 = cfg.physics.rho0, gamma = cfg.physics.gamma;
  Builder b{cfg, dx, rho0, cfg.physics.gravity, rho0 * c0 * c0 / gamma, gamma, highest_water_level(cfg), {}};
  Scene scene;
  scene.wall_spacing = dx;
  const bool dynamic = layered_walls(cfg.schemes.boundary);
  const double L = cfg.tank.length, H = cfg.tank.height;
  // Dynamic walls need layers as thick as the kernel support; repulsive walls are one line.
  const double t = dynamic ? std::ceil(2.0 * h / dx - 1e-9) * dx : dx;

  const std::vector<std::pair<Box, bool>> tank = {{{-t, -t, L + t, 0}, false}, {{-t, 0, 0, H}, true}, {{L, 0, L + t, H}, true}};
  std::optional<SceneGeometry> shape;
  if (shaped_geometry(cfg)) {  // any shape: the geometry's paths, in place of the boxes
    shape.emplace(cfg);
    b.shape = &*shape;
    scene.bed = shape->bed();
    scene.obstacle_outlines = shape->obstacles();
  } else {
    for (const auto& o : cfg.obstacles) {
      double y = 0;
      auto piece = [&](double y0, double y1) {
        if (y1 - y0 > 1e-12) {
          const Box box{o.x_min, y0, o.x_min + o.width, y1};
          b.solids.push_back(box);
          scene.obstacle_solids.push_back(box);
        }
      };
      for (const auto& s : o.slots) piece(y, s.y_min), y = s.y_max;
      piece(y, o.height);
    }
    for (const auto& [box, _] : tank) b.solids.push_back(box);
  }
  std::optional<Box> gate;
  if (cfg.gate) {
    const auto& res = reservoir(cfg);
    gate = Box{res.x_max, scene.bed.height(res.x_max), res.x_max + t, res.depth + 2 * h};
    b.solids.push_back(*gate);
    scene.walls_move = true;
  }

  std::vector<NewParticle> fluid, walls;
  std::vector<std::size_t> block_of;  // each fluid particle's water block
  // Fluid: square lattice, hydrostatic density, mass = rho dx^2 so each particle is one cell. In
  // a shaped scene a cell is water only half a spacing clear of every face, as on a flat floor; to
  // be relaxed, every cell whose centre is in the water, so that the cells hold the water's area,
  // and the relaxation moves them off the faces.
  const bool relaxed = cfg.resolution.packing == PackingKind::Relaxed;
  const double clearance = relaxed ? 0.0 : 0.5 * dx * (1 - 1e-9);
  for (std::size_t k = 0; k < cfg.water.size(); ++k) {
    const auto& w = cfg.water[k];
    const int ni = cells_along(w.x_max - w.x_min, dx), nj = cells_along(w.depth, dx);
    const std::size_t before = fluid.size();
    for (int i = 0; i < ni; ++i)
      for (int j = 0; j < nj; ++j) {
        const double x = w.x_min + (i + 0.5) * dx, y = (j + 0.5) * dx;
        if (b.inside_solid(x, y) || (!w.outline.empty() && !contains(w.outline, {x, y}))) continue;
        if (shape && shape->distance_to_wet_face({x, y}) < clearance) continue;
        const double rho = b.density_at(y, b.block_surface(k, x, y));
        fluid.push_back({x, y, rho, rho * dx * dx, w.vx, w.vy});
        block_of.push_back(k);
      }
    if (fluid.size() == before)
      throw CaseError("/water/" + std::to_string(k), "holds no water: the block lies under the bed or inside an obstacle");
    scene.summary.water.push_back({"water " + std::to_string(k), fluid.size() - before});
  }

  // Walls: the obstacles, the tank, and the gate only if it is lifted.
  auto emit_solid = [&](const Box& box, bool on_floor) {
    if (dynamic) b.fill_box(walls, box);
    else b.outline_box(walls, box, on_floor);
  };
  const int layers = dynamic ? static_cast<int>(std::lround(t / dx)) : 1;
  if (shape) {
    std::vector<std::size_t> per_path = b.shape_walls(walls, layers);
    const std::size_t tank_count = per_path.front();
    per_path.erase(per_path.begin());
    scene.summary.walls = wall_parts(cfg, tank_count, per_path);
  } else {
    std::vector<std::size_t> per_box;
    for (const Box& box : scene.obstacle_solids) {
      const std::size_t before = walls.size();
      emit_solid(box, box.y_min <= 1e-12);
      per_box.push_back(walls.size() - before);
    }
    const std::size_t tank_first = walls.size();
    if (dynamic) {
      for (const auto& [box, _] : tank) b.fill_box(walls, box);
    } else {  // tank inner outline: floor y = 0 and walls x = 0, x = L, normals into the water
      const int ni = cells_along(L, dx), nj = cells_along(H, dx);
      for (int i = 0; i <= ni; ++i) b.add_oriented(walls, L * i / ni, 0, i == 0 ? 1 : (i == ni ? -1 : 0), 1);
      for (int j = 1; j <= nj; ++j) {
        b.add_oriented(walls, 0, H * j / nj, 1, 0);
        b.add_oriented(walls, L, H * j / nj, -1, 0);
      }
    }
    scene.summary.walls = wall_parts(cfg, walls.size() - tank_first, per_box);
  }
  if (gate) {  // the gate moves up at constant speed; the integrator carries it (zero acceleration)
    const std::size_t first = walls.size();
    emit_solid(*gate, false);
    for (std::size_t i = first; i < walls.size(); ++i) walls[i].vy = cfg.gate->lift_speed;
    scene.summary.walls.push_back({"gate", walls.size() - first});
  }
  if (relaxed) scene.summary.packing = b.relax(fluid, block_of, walls, h);
  scene.summary.shaped = shape.has_value();
  scene.summary.wall_layers = layers;
  scene.summary.wall_spacing = dx;
  if (shape) scene.summary.wet_faces = shape->wet_faces().size();
  if (walls_from_fluid(cfg.schemes.boundary)) b.point_at_faces(walls);  // for the contact spring, and mDBC's ghost nodes
  scene.fluid.assign(fluid);
  scene.walls.assign(walls);
  // The grid spans the tank and its walls, with headroom for splashes (clamped above that).
  const double top = std::max(H, 2 * highest_water_level(cfg)) + 2 * h;
  scene.grid = CellGrid::covering(-t - 2 * h, -t - 2 * h, L + t + 2 * h, top, 2.0 * h);
  return scene;
}

}  // namespace dambreak
