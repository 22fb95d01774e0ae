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
#include "engine/parallel/threads.hpp"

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
    for (ParticleStore* s : stores) predict(*s, dt, dp);
    rates();
    for (ParticleStore* s : stores) {
      correct(*s, dt, dp);
      f(*s, kAx0).swap(f(*s, kAx1)), f(*s, kAy0).swap(f(*s, kAy1)), f(*s, kDrho0).swap(f(*s, kDrho1));
    }
    previous_dt_ = dt;
  }

  int evaluations_per_step() const override { return 1; }

 private:
  Field& f(ParticleStore& s, int k) const { return s.extra[first_ + static_cast<std::size_t>(k)]; }
  // Saves the state and the rates a1 = a(t), then moves to Beeman's position and the predicted
  // velocity and density. One pass over the particles, in parallel.
  void predict(ParticleStore& s, double dt, double dp) {
    const auto n = static_cast<std::int64_t>(s.size());
    double *x = s.x.data(), *y = s.y.data(), *vx = s.vx.data(), *vy = s.vy.data(), *rho = s.rho.data();
    const double *ax = s.ax.data(), *ay = s.ay.data(), *dr = s.drho.data();
    const double *ax0 = f(s, kAx0).data(), *ay0 = f(s, kAy0).data(), *dr0 = f(s, kDrho0).data();
    double *vx0 = f(s, kVx).data(), *vy0 = f(s, kVy).data(), *rho0 = f(s, kRho).data();
    double *ax1 = f(s, kAx1).data(), *ay1 = f(s, kAy1).data(), *dr1 = f(s, kDrho1).data();
    const double kx = dt / (6 * dp), kv = dt / (2 * dp);
#pragma omp parallel for simd schedule(static) if (n >= kParallelMin)
    for (std::int64_t i = 0; i < n; ++i) {
      vx0[i] = vx[i], vy0[i] = vy[i], rho0[i] = rho[i];
      ax1[i] = ax[i], ay1[i] = ay[i], dr1[i] = dr[i];
      x[i] += dt * vx[i] + dt * dt * (0.5 * ax[i] + kx * (ax[i] - ax0[i]));
      y[i] += dt * vy[i] + dt * dt * (0.5 * ay[i] + kx * (ay[i] - ay0[i]));
      vx[i] += dt * (ax[i] + kv * (ax[i] - ax0[i]));
      vy[i] += dt * (ay[i] + kv * (ay[i] - ay0[i]));
      rho[i] += dt * (dr[i] + kv * (dr[i] - dr0[i]));
    }
  }
  // v(t+dt) = v + dt (a1 + a2)/2 - c dt^3/6, with c the parabola's curvature; the same for rho.
  void correct(ParticleStore& s, double dt, double dp) {
    const auto n = static_cast<std::int64_t>(s.size());
    double *vx = s.vx.data(), *vy = s.vy.data(), *rho = s.rho.data();
    const double *ax2 = s.ax.data(), *ay2 = s.ay.data(), *dr2 = s.drho.data();
    const double *vx0 = f(s, kVx).data(), *vy0 = f(s, kVy).data(), *rho0 = f(s, kRho).data();
    const double *ax0 = f(s, kAx0).data(), *ay0 = f(s, kAy0).data(), *dr0 = f(s, kDrho0).data();
    const double *ax1 = f(s, kAx1).data(), *ay1 = f(s, kAy1).data(), *dr1 = f(s, kDrho1).data();
    const auto corrected = [dt, dp](double start, double a0, double a1, double a2) {
      return start + (0.5 * dt) * (a1 + a2) - (dt * dt * dt / 6.0) * (((a2 - a1) / dt + (a0 - a1) / dp) / (dt + dp));
    };
#pragma omp parallel for simd schedule(static) if (n >= kParallelMin)
    for (std::int64_t i = 0; i < n; ++i) {
      vx[i] = corrected(vx0[i], ax0[i], ax1[i], ax2[i]);
      vy[i] = corrected(vy0[i], ay0[i], ay1[i], ay2[i]);
      rho[i] = corrected(rho0[i], dr0[i], dr1[i], dr2[i]);
    }
  }
  std::size_t first_ = 0;
  double previous_dt_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_beeman() { return std::make_unique<Beeman>(); }

}  // namespace dambreak
