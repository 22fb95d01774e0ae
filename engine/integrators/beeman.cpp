// Beeman predictor-corrector (the paper, sec. 2.5), in its variable-step form.
// With the step dt, the previous step dp and the rates a0 = a(t - dp), a1 = a(t):
//   x(t+dt)  = x + dt v + dt^2 (a1/2 + dt (a1 - a0) / (6 dp))          Beeman's position, third order locally
//   v*(t+dt) = v + dt (a1 + dt (a1 - a0) / (2 dp))                       predicted velocity (and density)
//   a2 = a(x(t+dt), v*(t+dt))
//   v(t+dt)  = v + integral over [t, t+dt] of the parabola through a0, a1, a2
//            = v + dt (a1 + a2) / 2 - c dt^3 / 6,  c = ((a2 - a1)/dt + (a0 - a1)/dp) / (dt + dp)
// For dt = dp this is v + dt (5 a2 + 8 a1 - a0) / 12. The position is never updated with the
// predicted velocity (SPHysics does, which costs an order).
#include "engine/integrators/integrator.hpp"

namespace dambreak {

namespace {

enum Saved { kVx, kVy, kRho, kAx0, kAy0, kDrho0, kAx1, kAy1, kDrho1, kCount };

class Beeman final : public Integrator {
 public:
  void start(Stores stores, const RatesFn& rates) override {
    first_ = add_integrator_fields(stores, kCount);
    rates();
    for (ParticleStore* s : stores) {  // a(t - dp) = a(t) for the first step
      f(*s, kAx0) = s->ax, f(*s, kAy0) = s->ay, f(*s, kDrho0) = s->drho;
    }
  }

  void step(double dt, Stores stores, const RatesFn& rates) override {
    const double dp = previous_dt_ > 0 ? previous_dt_ : dt;
    for (ParticleStore* s : stores) {
      Field &ax0 = f(*s, kAx0), &ay0 = f(*s, kAy0), &dr0 = f(*s, kDrho0);
      f(*s, kVx) = s->vx, f(*s, kVy) = s->vy, f(*s, kRho) = s->rho;
      f(*s, kAx1) = s->ax, f(*s, kAy1) = s->ay, f(*s, kDrho1) = s->drho;
      const double kx = dt / (6 * dp), kv = dt / (2 * dp);
      s->x += dt * s->vx + dt * dt * (0.5 * s->ax + kx * (s->ax - ax0));
      s->y += dt * s->vy + dt * dt * (0.5 * s->ay + kx * (s->ay - ay0));
      s->vx += dt * (s->ax + kv * (s->ax - ax0));
      s->vy += dt * (s->ay + kv * (s->ay - ay0));
      s->rho += dt * (s->drho + kv * (s->drho - dr0));
    }
    rates();
    for (ParticleStore* s : stores) {
      correct(s->vx, f(*s, kVx), f(*s, kAx0), f(*s, kAx1), s->ax, dt, dp);
      correct(s->vy, f(*s, kVy), f(*s, kAy0), f(*s, kAy1), s->ay, dt, dp);
      correct(s->rho, f(*s, kRho), f(*s, kDrho0), f(*s, kDrho1), s->drho, dt, dp);
      f(*s, kAx0).swap(f(*s, kAx1)), f(*s, kAy0).swap(f(*s, kAy1)), f(*s, kDrho0).swap(f(*s, kDrho1));
    }
    previous_dt_ = dt;
  }

  int evaluations_per_step() const override { return 1; }

 private:
  Field& f(ParticleStore& s, int k) const { return s.extra[first_ + static_cast<std::size_t>(k)]; }
  static void correct(Field& out, const Field& start, const Field& a0, const Field& a1, const Field& a2, double dt, double dp) {
    // out = start + dt (a1 + a2)/2 - c dt^3/6, with c the parabola's curvature
    out = start + (0.5 * dt) * (a1 + a2) - (dt * dt * dt / 6.0) * (((a2 - a1) / dt + (a0 - a1) / dp) / (dt + dp));
  }
  std::size_t first_ = 0;
  double previous_dt_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_beeman() { return std::make_unique<Beeman>(); }

}  // namespace dambreak
