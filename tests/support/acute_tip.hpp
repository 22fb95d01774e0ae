#pragma once
// A solid's acute tip for the wall-contact tests: two faces of a 53-degree tip (the rest basin's
// triangle, 0.16 m high on a 0.16 m base) meeting at `tip`, each with first-layer wall particles
// half a spacing behind it from a spacing and a half along it (the builder points those nearer
// the tip at the tip: no first layer), their offsets to the face as mDBC and Adami walls hold them.
#include <cmath>
#include <vector>

#include "engine/geometry/point.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak::test {

struct AcuteTip {
  Point tip;
  double dx;
  // Face 1 runs down the tip's left side, face 2 down its right; water on the outside of each.
  Point down1{-std::sin(std::atan(0.5)), -std::cos(std::atan(0.5))}, down2{std::sin(std::atan(0.5)), -std::cos(std::atan(0.5))};
  Point out1{down1.y, -down1.x}, out2{-down2.y, down2.x};  // unit normals into the water

  std::vector<NewParticle> face(Point down, Point out, double mass) const {
    std::vector<NewParticle> ps;
    for (int k = 0; k < 6; ++k) {
      const Point q = tip + down * ((1.5 + k) * dx), at = q - out * (0.5 * dx);
      NewParticle w{at.x, at.y, 1000, mass};
      w.nx = q.x - at.x, w.ny = q.y - at.y;
      ps.push_back(w);
    }
    return ps;
  }
  std::vector<NewParticle> face1(double mass) const { return face(down1, out1, mass); }
  std::vector<NewParticle> both_faces(double mass) const {
    std::vector<NewParticle> ps = face1(mass), two = face(down2, out2, mass);
    ps.insert(ps.end(), two.begin(), two.end());
    return ps;
  }
};

}  // namespace dambreak::test
