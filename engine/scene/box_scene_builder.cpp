// The scene of a 3D case: a box tank, walls at x = 0 and x = length, z = 0 and z = width and the
// floor y = 0, with box obstacles standing on the floor and blocks of water at hydrostatic rest.
// Dynamic boundary particles (Crespo et al. 2007), or Adami's pressure-extrapolated ones with
// their face normals: each solid is a lattice of spacing dx, as thick as the kernel support where
// it is a wall; fluid on the cubic lattice, one particle a cell
// of dx^3. The same rules as the 2D builder (scene_builder.cpp), with the third axis.
#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "engine/scene/scene.hpp"

namespace dambreak {

namespace {

int cells_along(double length, double dx) { return std::max(1, static_cast<int>(std::lround(length / dx))); }

// [lo, hi] across the tank's width: both 0 means all of it.
std::pair<double, double> across(double lo, double hi, double width) { return lo == 0 && hi == 0 ? std::pair{0.0, width} : std::pair{lo, hi}; }

struct BoxBuilder {
  const CaseConfig& cfg;
  double dx, rho0, g, tait_b, gamma;

  double density_at(double y, double surface) const { return hydrostatic_density(std::max(0.0, surface - y), rho0, g, tait_b, gamma); }
  // The water level beside a wall particle at (x, z): that of the nearest block within 3.5 dx, else dry.
  double surface_near(double x, double z) const {
    double best = 0, dist = 1e300;
    for (const WaterBlock& w : cfg.water) {
      const auto [z0, z1] = across(w.z_min, w.z_max, cfg.tank.width);
      const double ex = std::max({0.0, w.x_min - x, x - w.x_max}), ez = std::max({0.0, z0 - z, z - z1}), d = std::max(ex, ez);
      if (d < dist - 1e-12) dist = d, best = w.depth;
    }
    return dist <= 3.5 * dx ? best : 0.0;
  }
  // A lattice filling the box, cells as near dx as divide it evenly.
  std::size_t fill(std::vector<NewParticle>& walls, const Box3& b) const {
    const int ni = cells_along(b.x_max - b.x_min, dx), nj = cells_along(b.y_max - b.y_min, dx), nk = cells_along(b.z_max - b.z_min, dx);
    const double sx = (b.x_max - b.x_min) / ni, sy = (b.y_max - b.y_min) / nj, sz = (b.z_max - b.z_min) / nk;
    for (int i = 0; i < ni; ++i)
      for (int j = 0; j < nj; ++j)
        for (int k = 0; k < nk; ++k) {
          NewParticle q{b.x_min + (i + 0.5) * sx, b.y_min + (j + 0.5) * sy, 0, rho0 * dx * dx * dx};
          q.z = b.z_min + (k + 0.5) * sz;
          q.rho = density_at(q.y, surface_near(q.x, q.z));
          walls.push_back(q);
        }
    return static_cast<std::size_t>(ni) * nj * nk;
  }
  // Each wall particle's offset to the nearest point of a wet face of the solids (the tank's walls
  // and the obstacles): the face normal the walls taken from the fluid mirror the velocity across
  // (extrapolated_boundary.hpp), along an edge or a corner where that is nearest (the floor under
  // a box points at the box's foot), at the edge or corner itself where two or three faces are as
  // near (a box's convex edges). As the 2D builder's point_at_faces.
  void point_at_faces(std::vector<NewParticle>& walls, std::span<const Box3> solids, std::span<const Box3> obstacles) const {
    const double L = cfg.tank.length, W = cfg.tank.width, eps = 1e-6 * dx, tie = 1e-9 * dx;
    auto wet = [&](double x, double y, double z) {
      return x > 0 && x < L && y > 0 && z > 0 && z < W &&
             std::none_of(obstacles.begin(), obstacles.end(), [&](const Box3& o) { return o.contains(x, y, z); });
    };
    for (NewParticle& w : walls) {
      double best = std::numeric_limits<double>::infinity(), ox = 0, oy = 0, oz = 0;
      auto consider = [&](double qx, double qy, double qz) {
        const double ex = qx - w.x, ey = qy - w.y, ez = qz - w.z, d = std::sqrt(ex * ex + ey * ey + ez * ez);
        if (d <= 0 || d > best + tie || !wet(qx + eps * ex / d, qy + eps * ey / d, qz + eps * ez / d)) return;
        if (d < best - tie) {
          best = d, ox = ex, oy = ey, oz = ez;
          return;
        }
        // As near to a face at right angles to those found: a convex edge (or, three, a box's corner).
        if (std::abs(ex * ox + ey * oy + ez * oz) <= tie * d) ox += ex, oy += ey, oz += ez;
      };
      for (const Box3& b : solids) {  // the nearest point of each of the box's six faces
        const double cx = std::clamp(w.x, b.x_min, b.x_max), cy = std::clamp(w.y, b.y_min, b.y_max), cz = std::clamp(w.z, b.z_min, b.z_max);
        consider(b.x_min, cy, cz), consider(b.x_max, cy, cz), consider(cx, b.y_min, cz), consider(cx, b.y_max, cz);
        consider(cx, cy, b.z_min), consider(cx, cy, b.z_max);
      }
      w.nx = ox, w.ny = oy, w.nz = oz;
    }
  }
};

}  // namespace

Scene build_box_scene(const CaseConfig& cfg) {
  validate_case(cfg);
  const double dx = cfg.resolution.dx, h = smoothing_length(cfg), c0 = sound_speed(cfg);
  const double rho0 = cfg.physics.rho0, gamma = cfg.physics.gamma;
  const BoxBuilder b{cfg, dx, rho0, cfg.physics.gravity, rho0 * c0 * c0 / gamma, gamma};
  const double L = cfg.tank.length, H = cfg.tank.height, W = cfg.tank.width;
  const double t = std::ceil(2.0 * h / dx - 1e-9) * dx;  // walls as thick as the kernel support
  Scene scene;
  scene.fluid = ParticleStore(3), scene.walls = ParticleStore(3);
  scene.wall_spacing = dx;
  for (std::size_t k = 0; k < cfg.obstacles.size(); ++k) {
    const Obstacle& o = cfg.obstacles[k];
    const auto [z0, z1] = across(o.z_min, o.z_max, W);
    scene.obstacle_boxes.push_back({o.x_min, 0, z0, o.x_min + o.width, o.height, z1});
  }

  std::vector<NewParticle> fluid, walls;
  for (std::size_t k = 0; k < cfg.water.size(); ++k) {
    const WaterBlock& w = cfg.water[k];
    const auto [z0, z1] = across(w.z_min, w.z_max, W);
    const int ni = cells_along(w.x_max - w.x_min, dx), nj = cells_along(w.depth, dx), nk = cells_along(z1 - z0, dx);
    const std::size_t before = fluid.size();
    for (int i = 0; i < ni; ++i)
      for (int j = 0; j < nj; ++j)
        for (int l = 0; l < nk; ++l) {
          const double x = w.x_min + (i + 0.5) * dx, y = (j + 0.5) * dx, z = z0 + (l + 0.5) * dx;
          if (std::any_of(scene.obstacle_boxes.begin(), scene.obstacle_boxes.end(), [&](const Box3& o) { return o.contains(x, y, z); }))
            continue;
          const double rho = b.density_at(y, w.depth);
          NewParticle q{x, y, rho, rho * dx * dx * dx, w.vx, w.vy};
          q.z = z;
          fluid.push_back(q);
        }
    if (fluid.size() == before) throw CaseError("/water/" + std::to_string(k), "holds no water: the block lies inside an obstacle");
    scene.summary.water.push_back({"water " + std::to_string(k), fluid.size() - before});
  }

  // The obstacles, then the tank: the floor under everything, the end walls across the whole
  // width, the side walls between them.
  std::vector<std::size_t> per_obstacle;
  for (const Box3& o : scene.obstacle_boxes) per_obstacle.push_back(b.fill(walls, o));
  const Box3 tank[] = {{-t, -t, -t, L + t, 0, W + t}, {-t, 0, -t, 0, H, W + t}, {L, 0, -t, L + t, H, W + t},
                       {0, 0, -t, L, H, 0},           {0, 0, W, L, H, W + t}};
  std::size_t tank_particles = 0;
  for (const Box3& box : tank) tank_particles += b.fill(walls, box);
  if (walls_from_fluid(cfg.schemes.boundary)) {
    std::vector<Box3> solids(std::begin(tank), std::end(tank));
    solids.insert(solids.end(), scene.obstacle_boxes.begin(), scene.obstacle_boxes.end());
    b.point_at_faces(walls, solids, scene.obstacle_boxes);
  }
  scene.summary.walls.push_back({"tank", tank_particles});
  for (std::size_t k = 0; k < cfg.obstacles.size(); ++k)
    scene.summary.walls.push_back({obstacle_name(cfg, k), per_obstacle[k]});
  scene.summary.wall_layers = static_cast<int>(std::lround(t / dx));
  scene.summary.wall_spacing = dx;
  scene.fluid.assign(fluid);
  scene.walls.assign(walls);
  // The grid spans the tank and its walls, with headroom for splashes (clamped above that).
  const double top = std::max(H, 2 * highest_water_level(cfg)) + 2 * h, margin = t + 2 * h;
  scene.grid = CellGrid::covering(-margin, -margin, -margin, L + margin, top, W + margin, 2.0 * h);
  return scene;
}

}  // namespace dambreak
