#pragma once
// Time integrators advance positions, velocities and densities of every particle store from
// the rates (ax, ay, drho; az in 3D) that a rates function fills in. Wall particles are advanced too:
// their acceleration is zero, so fixed walls stay put and a lifted gate moves at its speed.
#include <functional>
#include <memory>
#include <span>
#include <string_view>

#include "engine/particles/particle_store.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

using Stores = std::span<ParticleStore* const>;
using RatesFn = std::function<void()>;  // fills ax, ay, drho of every store from its current state

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Adds the integrator's own fields to each store and evaluates the rates at the initial state.
  virtual void start(Stores stores, const RatesFn& rates) = 0;
  // One step of size dt; rates() may re-sort the stores (all fields move together).
  virtual void step(double dt, Stores stores, const RatesFn& rates) = 0;
  // Rate evaluations per step (cost).
  virtual int evaluations_per_step() const = 0;
};

// Its passes over the particles run on the team's threads (on the caller's without a team).
std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, ThreadTeam* team = nullptr);

// Adds `count` integrator-owned fields to every store; returns the index of the first (the same
// in every store, which must all hold the same number of extra fields).
inline std::size_t add_integrator_fields(Stores stores, int count) {
  std::size_t first = 0;
  for (ParticleStore* s : stores) {
    first = s->extra.size();
    for (int k = 0; k < count; ++k) s->add_field();
  }
  return first;
}
constexpr std::string_view integrator_name(IntegratorKind k) { return k == IntegratorKind::Beeman ? "beeman" : "symplectic"; }

}  // namespace dambreak
