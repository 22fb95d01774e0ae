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
#include "engine/parallel/vector_dispatch.hpp"

namespace dambreak {

namespace {

// The fields of the third axis follow the others, in 3D stores only.
enum Saved { kVx, kVy, kRho, kAx0, kAy0, kDrho0, kAx1, kAy1, kDrho1, kCount2D, kVz = kCount2D, kAz0, kAz1, kCount3D };
int saved_fields(Stores stores) { return stores.empty() || !stores[0]->three_d() ? kCount2D : kCount3D; }

class Beeman final : public Integrator {
 public:
  explicit Beeman(ThreadTeam* team) : team_(team) {}
  void start(Stores stores, const RatesFn& rates) override {
    first_ = add_integrator_fields(stores, saved_fields(stores));
    rates();
    for (ParticleStore* s : stores) {  // a(t - dp) = a(t) for the first step
      f(*s, kAx0) = s->ax, f(*s, kAy0) = s->ay, f(*s, kDrho0) = s->drho;
      if (s->three_d()) f(*s, kAz0) = s->az;
    }
  }

  void step(double dt, Stores stores, const RatesFn& rates) override {
    const double dp = previous_dt_ > 0 ? previous_dt_ : dt;
    for (ParticleStore* s : stores) predict(*s, dt, dp);
    rates();
    for (ParticleStore* s : stores) {
      correct(*s, dt, dp);
      f(*s, kAx0).swap(f(*s, kAx1)), f(*s, kAy0).swap(f(*s, kAy1)), f(*s, kDrho0).swap(f(*s, kDrho1));
      if (s->three_d()) f(*s, kAz0).swap(f(*s, kAz1));
    }
    previous_dt_ = dt;
  }

  int evaluations_per_step() const override { return 1; }

 private:
  Field& f(ParticleStore& s, int k) const { return s.extra[first_ + static_cast<std::size_t>(k)]; }
  // Saves the state and the rates a1 = a(t), then moves to Beeman's position and the predicted
  // velocity and density. One pass over the particles, in parallel. The rates are saved by
  // swapping their arrays afterwards, not copied: the evaluation that follows writes every rate
  // of every store before it reads one (SphRates::compute).
  void predict(ParticleStore& s, double dt, double dp) {
    double* const state[] = {s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), s.rho.data()};
    const double* const rates[] = {s.ax.data(), s.ay.data(), s.drho.data(), f(s, kAx0).data(), f(s, kAy0).data(), f(s, kDrho0).data()};
    double* const saved[] = {f(s, kVx).data(), f(s, kVy).data(), f(s, kRho).data()};
    for_each_stretch(team_, static_cast<std::int64_t>(s.size()), [&](std::int64_t lo, std::int64_t hi) {
      predict_stretch(lo, hi, dt, dp, state, rates, saved);
      if (s.three_d()) predict_axis_stretch(lo, hi, dt, dp, s.z.data(), s.vz.data(), s.az.data(), f(s, kAz0).data(), f(s, kVz).data());
    });
    s.ax.swap(f(s, kAx1)), s.ay.swap(f(s, kAy1)), s.drho.swap(f(s, kDrho1));
    if (s.three_d()) s.az.swap(f(s, kAz1));
  }
  DAMBREAK_VECTOR_CLONES static void predict_stretch(std::int64_t lo, std::int64_t hi, double dt, double dp, double* const (&state)[5],
                              const double* const (&rates)[6], double* const (&saved)[3]) {
    double* __restrict x = state[0];
    double* __restrict y = state[1];
    double* __restrict vx = state[2];
    double* __restrict vy = state[3];
    double* __restrict rho = state[4];
    const double* __restrict ax = rates[0];
    const double* __restrict ay = rates[1];
    const double* __restrict dr = rates[2];
    const double* __restrict ax0 = rates[3];
    const double* __restrict ay0 = rates[4];
    const double* __restrict dr0 = rates[5];
    double* __restrict vx0 = saved[0];
    double* __restrict vy0 = saved[1];
    double* __restrict rho0 = saved[2];
    const double kx = dt / (6 * dp), kv = dt / (2 * dp);
#pragma omp simd
    for (std::int64_t i = lo; i < hi; ++i) {
      vx0[i] = vx[i], vy0[i] = vy[i], rho0[i] = rho[i];
      x[i] += dt * vx[i] + dt * dt * (0.5 * ax[i] + kx * (ax[i] - ax0[i]));
      y[i] += dt * vy[i] + dt * dt * (0.5 * ay[i] + kx * (ay[i] - ay0[i]));
      vx[i] += dt * (ax[i] + kv * (ax[i] - ax0[i]));
      vy[i] += dt * (ay[i] + kv * (ay[i] - ay0[i]));
      rho[i] += dt * (dr[i] + kv * (dr[i] - dr0[i]));
    }
  }
  // The same for the third axis' position and velocity.
  DAMBREAK_VECTOR_CLONES static void predict_axis_stretch(std::int64_t lo, std::int64_t hi, double dt, double dp, double* __restrict z,
                                                          double* __restrict vz, const double* __restrict az, const double* __restrict az0,
                                                          double* __restrict vz0) {
    const double kx = dt / (6 * dp), kv = dt / (2 * dp);
#pragma omp simd
    for (std::int64_t i = lo; i < hi; ++i) {
      vz0[i] = vz[i];
      z[i] += dt * vz[i] + dt * dt * (0.5 * az[i] + kx * (az[i] - az0[i]));
      vz[i] += dt * (az[i] + kv * (az[i] - az0[i]));
    }
  }
  // v(t+dt) = v + dt (a1 + a2)/2 - c dt^3/6, with c the parabola's curvature; the same for rho.
  // Multiplied out, c dt^3/6 = k2 (a2 - a1) + k0 (a0 - a1), k2 = dt^2 / (6 (dt + dp)) and
  // k0 = dt^3 / (6 dp (dt + dp)): two products where c took three divisions an element (measured,
  // most of this pass's time).
  void correct(ParticleStore& s, double dt, double dp) {
    const auto n = static_cast<std::int64_t>(s.size());
    const std::pair<Field*, int> fields[] = {{&s.vx, kVx}, {&s.vy, kVy}, {&s.rho, kRho}, {&s.vz, kVz}};
    const Field* rates[] = {&s.ax, &s.ay, &s.drho, &s.az};
    const int first_rates[] = {kAx0, kAy0, kDrho0, kAz0}, second_rates[] = {kAx1, kAy1, kDrho1, kAz1};
    const int corrected = s.three_d() ? 4 : 3;
    for_each_stretch(team_, n, [&](std::int64_t lo, std::int64_t hi) {
      for (int k = 0; k < corrected; ++k)
        correct_stretch(lo, hi, dt, dp, fields[k].first->data(), f(s, fields[k].second).data(), f(s, first_rates[k]).data(),
                        f(s, second_rates[k]).data(), rates[k]->data());
    });
  }
  DAMBREAK_VECTOR_CLONES static void correct_stretch(std::int64_t lo, std::int64_t hi, double dt, double dp, double* __restrict out,
                              const double* __restrict start, const double* __restrict a0, const double* __restrict a1,
                              const double* __restrict a2) {
    const double half_dt = 0.5 * dt, k2 = dt * dt / (6.0 * (dt + dp)), k0 = k2 * dt / dp;
#pragma omp simd
    for (std::int64_t i = lo; i < hi; ++i) out[i] = start[i] + half_dt * (a1[i] + a2[i]) - (k2 * (a2[i] - a1[i]) + k0 * (a0[i] - a1[i]));
  }
  ThreadTeam* team_;
  std::size_t first_ = 0;
  double previous_dt_ = 0;
};

}  // namespace

std::unique_ptr<Integrator> make_beeman(ThreadTeam* team) { return std::make_unique<Beeman>(team); }

}  // namespace dambreak
