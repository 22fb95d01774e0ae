#include "engine/integrators/integrator.hpp"

namespace dambreak {

std::unique_ptr<Integrator> make_beeman(ThreadTeam* team);
std::unique_ptr<Integrator> make_symplectic();

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, ThreadTeam* team) {
  return kind == IntegratorKind::Beeman ? make_beeman(team) : make_symplectic();
}

}  // namespace dambreak
