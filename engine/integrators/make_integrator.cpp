#include "engine/integrators/integrator.hpp"

namespace dambreak {

std::unique_ptr<Integrator> make_beeman();
std::unique_ptr<Integrator> make_symplectic();

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind) {
  return kind == IntegratorKind::Beeman ? make_beeman() : make_symplectic();
}

}  // namespace dambreak
