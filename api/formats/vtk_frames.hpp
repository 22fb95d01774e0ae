#pragma once
// Particle frames for ParaView: VTK XML UnstructuredGrid (.vtu) files, one vertex cell per
// particle, positions as points (z = 0) and every other field as point data, in raw binary
// appended data (little-endian, UInt64 block headers); and a .pvd collection that gives each
// file its time. Written by hand, not through Debian's VTK: the format is a page of XML, and
// libvtk9-dev would bring 295 packages to install (apt-get -s on Debian 12) and a 105 MB runtime
// library (libvtk9.1) into the image, for it.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/geometry/point.hpp"

namespace dambreak::api {

struct PointSet {
  std::vector<double> x, y;
  std::vector<std::pair<std::string, std::vector<double>>> fields;  // per point
  std::vector<double> z = {};  // 3D; empty: every point at z = 0
};

std::string vtu_points(const PointSet& points);
// A scene's outlines as line segments (VTK_LINE cells), with the point field `outline` giving
// each point's outline index: the tank's path (open) and each obstacle's (closed).
struct Outline {
  std::vector<Point> points;
  bool closed = false;
};
std::string vtu_outlines(const std::vector<Outline>& outlines);
// Frame k of a result JSON (its fields must hold x and y); throws std::invalid_argument otherwise.
std::string frame_vtu(const nlohmann::json& result, std::size_t k);
// A ParaView collection of (time, file name) pairs.
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& files);

}  // namespace dambreak::api
