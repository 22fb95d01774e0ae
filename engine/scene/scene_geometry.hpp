#pragma once
// The solids a case's water meets, as paths with the solid to the right of travel: the tank (down
// the left wall, along the bed, up the right wall) and each obstacle's outline, clockwise. The
// faces that water can touch are the pieces of those edges with water beside them: a face buried
// in another solid is no face.
#include <string>
#include <vector>

#include "engine/geometry/bed_profile.hpp"
#include "engine/geometry/polygon.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

struct Face {  // a piece of a solid's outline with water on its left
  Point a, b;
};

class SceneGeometry {
 public:
  explicit SceneGeometry(const CaseConfig& config);
  const BedProfile& bed() const { return bed_; }
  const Path& tank_outline() const { return tank_; }       // open
  const std::vector<Path>& obstacles() const { return obstacles_; }  // closed, clockwise
  // Inside the tank, above the bed and outside every obstacle.
  bool in_water_region(Point p) const;
  const std::vector<Face>& wet_faces() const { return faces_; }
  const Face* nearest_wet_face(Point p) const;  // nullptr in a scene with no wet face
  Point nearest_wet_point(Point p) const;
  // Where one wet face ends and the next begins with a turn to the right: a corner of a solid
  // that points into the water (a box's top corners, a sill's crest, a wedge's tip).
  const std::vector<Point>& convex_corners() const { return convex_corners_; }
  double distance_to_wet_face(Point p) const { return norm(nearest_wet_point(p) - p); }

 private:
  void find_wet_faces();
  double length_;
  BedProfile bed_;
  Path tank_;
  std::vector<Path> obstacles_;
  std::vector<Face> faces_;
  std::vector<Point> convex_corners_;
};

// A face sensor's place: the point on the face, the face's unit tangent and its unit normal into
// the water. Throws CaseError at `at` for a spot on no face that water touches.
struct FaceSite {
  Point at, along, normal;
};
FaceSite locate_face_sensor(const CaseConfig& config, const SceneGeometry& geometry, const FaceSensorSpot& spot, const std::string& at);

// An obstacle's solid parts as clockwise polygons: a polygon as given, a rectangle as its
// corners, cut by its slots into one rectangle each.
std::vector<Path> obstacle_outlines(const Obstacle& obstacle);

}  // namespace dambreak
