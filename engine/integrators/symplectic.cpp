// Symplectic position-Verlet, as in DualSPHysics (Crespo et al. 2015; Leimkuhler & Matthews 2015):
//   predictor: x' = x + dt/2 v,  v' = v + dt/2 a(x, v),  rho' = rho + dt/2 drho(x, v)
//   corrector: v1 = v + dt a(x', v'),  x1 = x' + dt/2 v1,
//              rho1 = rho (2 - e) / (2 + e), e = -drho(x', v') / rho' dt
// Two rate evaluations per step; second order.
#include "engine/integrators/integrator.hpp"

namespace dambreak {

namespace {

enum Saved { kVx, kVy, kRho, kCount2D, kVz = kCount2D, kCount3D };  // vz in 3D stores only

class Symplectic final : public Integrator {
 public:
  void start(Stores stores, const RatesFn& rates) override {
    first_ = add_integrator_fields(stores, stores.empty() || !stores[0]->three_d() ? kCount2D : kCount3D);
    rates();
  }

  void step(double dt, Stores stores, const RatesFn& rates) override {
    rates();  // a(x, v) at the start of the step
    for (ParticleStore* s : stores) {
      f(*s, kVx) = s->vx, f(*s, kVy) = s->vy, f(*s, kRho) = s->rho;
      s->x += (0.5 * dt) * s->vx;
      s->y += (0.5 * dt) * s->vy;
      s->vx += (0.5 * dt) * s->ax;
      s->vy += (0.5 * dt) * s->ay;
      s->rho += (0.5 * dt) * s->drho;
      if (s->three_d()) f(*s, kVz) = s->vz, s->z += (0.5 * dt) * s->vz, s->vz += (0.5 * dt) * s->az;
    }
    rates();  // at the half step
    for (ParticleStore* s : stores) {
      s->vx = f(*s, kVx) + dt * s->ax;
      s->vy = f(*s, kVy) + dt * s->ay;
      s->x += (0.5 * dt) * s->vx;
      s->y += (0.5 * dt) * s->vy;
      if (s->three_d()) s->vz = f(*s, kVz) + dt * s->az, s->z += (0.5 * dt) * s->vz;
      // (2 - e) / (2 + e) with e = -dt drho / rho, element-wise without a temporary
      s->rho = f(*s, kRho) * (2.0 + dt * s->drho / s->rho) / (2.0 - dt * s->drho / s->rho);
    }
  }

  int evaluations_per_step() const override { return 2; }

 private:
  Field& f(ParticleStore& s, int k) const { return s.extra[first_ + static_cast<std::size_t>(k)]; }
  std::size_t first_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_symplectic() { return std::make_unique<Symplectic>(); }

}  // namespace dambreak
