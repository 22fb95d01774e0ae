#pragma once
// Free-surface height and wave-front position from the fluid particles.
//  depth(x): the column of particles within dx of x (in 3D, depth(x, z): within dx of x and of z), walked up from the bed while successive
//    particles are closer than the kernel support 2h, plus dx/2 (each particle is one cell), less
//    the bed's height there; splash above a gap does not count. No particle near the bed: 0 (a
//    dry bed is a depth).
//  front(x_from): the leading edge of the water body connected to x_from, walking right along
//    the particles sorted by x while the gap stays below 2h, plus dx/2; a droplet ahead of a
//    gap wider than the kernel support is not the front.
#include <vector>

#include "engine/geometry/bed_profile.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak {

class FreeSurface {
 public:
  FreeSurface(double dx, double h, BedProfile bed = {}) : dx_(dx), h_(h), bed_(std::move(bed)) {}
  void index(const ParticleStore& fluid);  // must precede depth() and front()
  double depth(double x) const;
  double depth(double x, double z) const;  // 3D: the vertical line at (x, z)
  double front(double x_from) const;
  // The DualSPHysics validation protocol's measures, to set beside published figures:
  //  top(x): the highest fluid particle within dx of x, plus dx/2 (0 where none);
  //  supported_front(): the farthest fluid particle with two others within 2 dx, plus dx/2.
  double top(double x) const;
  double supported_front() const;

 private:
  double dx_, h_;
  BedProfile bed_;
  double column_depth(double x) const;  // from column_, the y of the column's particles
  std::vector<std::pair<double, double>> by_x_;  // (x, y) sorted by x
  std::vector<double> z_by_x_;                   // 3D: each one's z, in the same order
  std::vector<std::size_t> order_;               // 3D: index()'s sort, kept: no allocation a sample
  std::vector<std::pair<double, double>> sorted_;
  mutable std::vector<double> column_;
};

}  // namespace dambreak
