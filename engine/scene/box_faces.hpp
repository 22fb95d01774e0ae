#pragma once
// The faces water can touch in a 3D box scene, and where a pressure sensor sits on one: the tank's
// floor, end and side walls and each box obstacle's top and sides, as axis-aligned rectangles.
#include <string>

#include "engine/geometry/point.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

// A sensor's place on a face: the point, two unit tangents (along: up on a vertical face, else
// along x; across: the other) and the unit normal into the water.
struct FaceSite3 {
  Point3 at, along, across, normal;
};

// The face within half a spacing of `p` whose rectangle holds p's foot, with water on its side
// (not buried in another obstacle). Throws CaseError at `at` where there is none.
FaceSite3 locate_box_face_sensor(const CaseConfig& config, Point3 p, const std::string& at);

}  // namespace dambreak
