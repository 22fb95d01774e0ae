#pragma once
// Water over the top of the tank's walls, let out of the run (tank.overtopping = "outflow"). The
// tank has no roof, and its walls end at tank.height: a fluid particle above that height and
// beyond a wall's face (by more than half a spacing, where the guard would call it out of the
// tank) has gone over the wall, as water goes over the side of a real open flume, and is taken
// out of the run. What it takes with it is counted: its mass, so the water over the walls is
// known, and its energy, so that the energy check still balances (the water's energy is
// E(0) + W_walls - E_out - dissipated). Water above the walls' top inside the tank (a jet up the
// end wall) stays and falls back.
#include <cstdint>
#include <vector>

#include "engine/observe/field_samplers.hpp"
#include "engine/particles/particle_store.hpp"
#include "engine/physics/tait_eos.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

class Overtopping {
 public:
  explicit Overtopping(const CaseConfig& config);

  struct Outcome {
    std::size_t removed = 0;
    double mass = 0;      // [kg] (per metre of width in 2D)
    EnergySample energy;  // what the removed particles held, as fluid_energy() counts it
  };
  // Takes the particles over the walls out of the store (the others keep their order).
  Outcome remove(ParticleStore& fluid, const TaitEos& eos);

 private:
  bool over(const ParticleStore& f, Eigen::Index i) const;
  double x_lo_, x_hi_, z_lo_, z_hi_, top_, gravity_;
  std::vector<std::int32_t> kept_;
};

}  // namespace dambreak
