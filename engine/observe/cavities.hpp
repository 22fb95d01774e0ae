#pragma once
// Enclosed air: areas of the air pockets inside the water. A grid of cells (side dx/2) over the
// tank is wet where a fluid particle lies within 0.75 dx (every point of a particle lattice is),
// solid inside obstacles, and air otherwise; air reached by a flood fill from the open top is
// outside air, the rest is enclosed: each 4-connected pocket is one cavity.
#include <vector>

#include "engine/particles/particle_store.hpp"
#include "engine/scene/scene.hpp"

namespace dambreak {

struct CavitySample {
  double t = 0;
  double area = 0;        // total enclosed air [m^2 per m of width]
  int count = 0;          // pockets of at least (dx)^2
  double largest = 0;     // [m^2]
};

class CavityFinder {
 public:
  CavityFinder(double tank_length, double top, double dx, const std::vector<Box>& solids);
  CavitySample measure(const ParticleStore& fluid, double t);

 private:
  double dx_, cell_;
  int nx_, ny_;
  std::vector<unsigned char> solid_, state_;  // state: 0 air, 1 wet, 2 solid, 3 outside air, 4 counted
  std::vector<int> stack_;
};

}  // namespace dambreak
