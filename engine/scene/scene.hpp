#pragma once
// The particles a case starts from: fluid on a square lattice at hydrostatic rest, and the walls,
// floor, obstacles and (only if it is lifted) the gate as boundary particles. Nothing the case
// does not hold is generated.
#include <string>
#include <vector>

#include "engine/neighbours/cell_grid.hpp"
#include "engine/particles/particle_store.hpp"
#include "engine/geometry/bed_profile.hpp"
#include "engine/geometry/polygon.hpp"
#include "engine/observe/run_stats.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

struct Box {  // axis-aligned solid rectangle
  double x_min, y_min, x_max, y_max;
  bool contains(double x, double y) const { return x > x_min && x < x_max && y > y_min && y < y_max; }
};

struct Box3 {  // axis-aligned solid box (3D scenes)
  double x_min, y_min, z_min, x_max, y_max, z_max;
  bool contains(double x, double y, double z) const {
    return x > x_min && x < x_max && y > y_min && y < y_max && z > z_min && z < z_max;
  }
};

struct Scene {
  ParticleStore fluid, walls;
  CellGrid grid;                  // shared by fluid and wall cell lists
  std::vector<Box> obstacle_solids;  // solid parts of rectangular obstacles (slots cut out), for the leak guard
  std::vector<Box3> obstacle_boxes;  // 3D scenes: the obstacles, likewise (obstacle_solids is then empty)
  // A shaped scene (shaped_geometry): the bed, and every obstacle's solid parts as clockwise
  // polygons (its rectangles too, and then obstacle_solids is empty).
  BedProfile bed;
  std::vector<Path> obstacle_outlines;
  bool walls_move = false;        // true only with a lifted gate
  double wall_spacing = 0;        // spacing of wall particles along a face [m]
  SceneSummary summary;           // what was generated, part by part
};

Scene build_scene(const CaseConfig& config);
// Obstacle k's name in the scene summary: its own, or "obstacle k".
std::string obstacle_name(const CaseConfig& config, std::size_t k);
// A 3D case's scene (dimension 3): a box tank with box obstacles (box_scene_builder.cpp).
Scene build_box_scene(const CaseConfig& config);

// Hydrostatic density at depth d below a free surface, inverting the Tait equation (paper eqs. 11-12).
double hydrostatic_density(double depth, double rho0, double gravity, double tait_b, double gamma);

}  // namespace dambreak
