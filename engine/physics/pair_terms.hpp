#pragma once
// The SPH pair sums of the continuity and momentum equations over one contiguous range of
// neighbours j (part of a row of cells). Each pair is visited once and both particles get
// their share: the kernel gradient is antisymmetric, grad_j W_ji = -grad_i W_ij. Written
// branch-free so the compiler vectorises over j: a pair beyond the support 2h gets a zero
// kernel gradient and contributes nothing.
#include <algorithm>
#include <cmath>

#include "engine/neighbours/cell_list.hpp"
#include "engine/neighbours/lane_chunks.hpp"
#include "engine/particles/particle_store.hpp"
#include "engine/physics/pair_source.hpp"

namespace dambreak {

// Real: the precision of the pair arithmetic (pair_source.hpp). The constants and particle i
// are converted once per block and per particle, not in the lanes.
template <class Real>
struct PairConstantsOf {
  Real h, support2, eta2;     // smoothing length, (2h)^2, eta^2 = (0.1 h)^2 (paper eq. 6: phi = 0.1 h)
  Real alpha, beta;           // Monaghan (1989) artificial viscosity (paper eq. 6)
  Real delta_h_c0 = 0;        // density diffusion coefficient delta h c0
  Real hydrostatic_drho = 0;  // rho0 g / c0^2 (Fourtakas et al. 2019), per metre of height
  Real four_nu = 0;           // 4 nu, laminar viscosity (Lo & Shao 2002)
  Real eta = 0;               // 0.1 h: the least distance a pair's closing speed is taken over
  Real rho0_c0 = 0, inv_rho0_c0 = 0, inv_c0 = 0;  // acoustic impedance, its inverse, 1 / c0 (Riemann solver)
  Real rho0_g = 0;                                  // rho0 g: the hydrostatic pressure gradient
  template <class To>
  PairConstantsOf<To> as() const {
    return {To(h),       To(support2),         To(eta2),     To(alpha),   To(beta),
            To(delta_h_c0), To(hydrostatic_drho), To(four_nu), To(eta), To(rho0_c0),
            To(inv_rho0_c0), To(inv_c0), To(rho0_g)};
  }
};
using PairConstants = PairConstantsOf<double>;

template <class Real>
struct ParticleOf {  // the particle i of the pairs
  Real x, y, vx, vy, rho, p_over_rho2, c, mass, volume;
  Real z = 0, vz = 0;  // 3D
  template <class To>
  ParticleOf<To> as() const {
    return {To(x), To(y), To(vx), To(vy), To(rho), To(p_over_rho2), To(c), To(mass), To(volume), To(z), To(vz)};
  }
};
using ParticleI = ParticleOf<double>;

template <class Real>
struct RateAccumulatorsOf {  // what the particles j collect (one set per block)
  Real* __restrict ax;
  Real* __restrict ay;
  Real* __restrict drho;
  Real* __restrict az = nullptr;  // 3D
};
using RateAccumulators = RateAccumulatorsOf<double>;

// Density diffusion in the continuity equation: none, Molteni & Colagrossi's, Fourtakas et al.'s,
// or the Riemann solver's pressure jump (Zhang, Hu & Adams 2017).
enum class Diffusion { Off, Plain, Hydrostatic, Riemann };

// Pairs (i, j), j in r, both particles moving and carrying momentum:
//  continuity (paper eq. 7):  drho_i = rho_i sum_j V_j v_ij . grad_i W_ij
//  momentum (paper eq. 8):    a_i   = -sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij
//  viscosity (paper eq. 6):   Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij when v_ij . x_ij < 0,
//                             mu_ij = h v_ij . x_ij / (r^2 + eta^2)
//  laminar viscosity (Lo & Shao 2002), instead of Pi_ij:
//                             a_i  += sum_j m_j 4 nu (x_ij . grad_i W_ij) / ((rho_i + rho_j)(r^2 + eta^2)) v_ij
//  diffusion (Molteni & Colagrossi 2009; Fourtakas et al. 2019 subtracts the hydrostatic part):
//    drho_i += delta h c0 sum_j 2 (rho_j - rho_i - rho^H_ji) (x_ji . grad_i W_ij) / (r^2 + eta^2) V_j
//  Riemann solver (kRiemann; Zhang, Hu & Adams 2017, eqs. 12-19), in place of p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij:
//    a_i = -sum_j m_j 2 P* / (rho_i rho_j) grad_i W_ij,  2 P* = p_i + p_j + rho0 c0 beta U,
//    U = (v_i - v_j) . e_ij the pair's closing speed (e_ij = x_ji / r), beta = min(1, 3 max(U, 0) / c0)
//    (the low-dissipation limiter: no dissipation as the pair separates); and with
//    Diffusion::Riemann the interface velocity v* = v_mean + (p_i - p_j) / (2 rho0 c0) e_ij in the
//    continuity equation, drho_i = 2 rho_i sum_j V_j (v_i - v*) . grad_i W_ij, which adds
//    drho_i += rho_i V_j (p_i - p_j - p^H_ij) / (rho0 c0) (x_ij . grad_i W_ij) / r, less the
//    hydrostatic jump p^H_ij = -rho0 g (y_i - y_j), as Fourtakas et al. (2019) do for the density
//    diffusion: whole, it diffuses the hydrostatic gradient itself (a tank at rest, dx 0.02 m:
//    the column rose 5.5 mm in 1 s and its floor pressure fell 5-6 %).
// With kJMomentum false (dynamic wall particles j) only drho_j is collected for j.
// The same terms in 2D and 3D (the kernel's dimension): in 3D every vector has its z component.
template <Diffusion kDiffusion, bool kJMomentum, bool kLaminar, bool kRiemann = false, class Kernel, class Real>
[[gnu::always_inline]] inline void add_pair_terms(const Kernel k, const PairConstantsOf<Real> pc, const ParticleOf<Real> pi,
                                                  const PairSource<Real> s, IndexRange r, LaneSumsOf<Real, Kernel::kDimension>& out,
                                                  const RateAccumulatorsOf<Real>& acc) {
  constexpr bool k3D = Kernel::kDimension == 3;
  // Everything the loop reads is a local value or a restrict pointer: no alias versioning.
  Real* __restrict acc_ax = acc.ax;
  Real* __restrict acc_ay = acc.ay;
  Real* __restrict acc_drho = acc.drho;
  [[maybe_unused]] Real* __restrict acc_az = acc.az;
  [[maybe_unused]] const Real* __restrict z = s.z;
  [[maybe_unused]] const Real* __restrict vz = s.vz;
  const Real* __restrict x = s.x;
  const Real* __restrict y = s.y;
  const Real* __restrict vx = s.vx;
  const Real* __restrict vy = s.vy;
  const Real* __restrict rho = s.rho;
  const Real* __restrict pr2 = s.p_rho2;
  const Real* __restrict vol = s.volume;
  const Real* __restrict c = s.c;
  const Real* __restrict m = s.mass;
  [[maybe_unused]] constexpr Real kZero = 0, kOne = 1, kHalf = 0.5, kTwo = 2;  // (not every variant uses each)
  auto lane = [&](int l, std::int32_t j, bool live) __attribute__((always_inline)) {
    const Real dx = pi.x - x[j], dy = pi.y - y[j];
    [[maybe_unused]] Real dz = kZero, dvz = kZero;
    Real r2 = dx * dx + dy * dy;
    if constexpr (k3D) dz = pi.z - z[j], dvz = pi.vz - vz[j], r2 += dz * dz;
    const Real inside = live && r2 < pc.support2 ? kOne : kZero;
    const Real f = inside * k.grad_factor(std::min(r2, pc.support2));  // grad_i W_ij = f (x_i - x_j)
    const Real dvx = pi.vx - vx[j], dvy = pi.vy - vy[j];
    Real vr = dvx * dx + dvy * dy;
    if constexpr (k3D) vr += dvz * dz;
    // One division for both 1 / (r^2 + eta^2) and 1 / (rho_i + rho_j).
    const Real r2e = r2 + pc.eta2, rho_sum = pi.rho + rho[j], inv = kOne / (r2e * rho_sum);
    const Real inv_r2e = inv * rho_sum;
    const Real mu = pc.h * vr * inv_r2e;
    Real visc = kZero, lam = kZero;
    if constexpr (kLaminar) lam = pc.four_nu * f * r2 * inv;  // times v_ij: a_i += m_j lam v_ij, a_j -= m_i lam v_ij
    else if constexpr (!kRiemann) visc = vr < kZero ? (-pc.alpha * kHalf * (pi.c + c[j]) * mu + pc.beta * mu * mu) * kTwo * inv * r2e : kZero;
    Real force;  // a_i -= m_j force x_ij, a_j += m_i force x_ij
    [[maybe_unused]] Real r = kZero, p_i = kZero, p_j = kZero;
    if constexpr (kRiemann) {
      r = std::sqrt(r2);
      p_i = pi.p_over_rho2 * pi.rho * pi.rho, p_j = pr2[j] * rho[j] * rho[j];
      const Real closing = -vr / std::max(r, pc.eta);
      const Real limiter = std::min(kOne, Real(3) * std::max(closing, kZero) * pc.inv_c0);
      force = (p_i + p_j + pc.rho0_c0 * limiter * closing) / (pi.rho * rho[j]) * f;
    } else {
      force = (pi.p_over_rho2 + pr2[j] + visc) * f;
    }
    out.ax[l] -= m[j] * force * dx;
    out.ay[l] -= m[j] * force * dy;
    if constexpr (kLaminar) out.ax[l] += m[j] * lam * dvx, out.ay[l] += m[j] * lam * dvy;
    if constexpr (k3D) {
      out.az[l] -= m[j] * force * dz;
      if constexpr (kLaminar) out.az[l] += m[j] * lam * dvz;
    }
    const Real fvr = f * vr;
    out.drho[l] += pi.rho * vol[j] * fvr;
    Real drho_j = rho[j] * pi.volume * fvr;
    out.mu_max[l] = std::max(out.mu_max[l], inside * std::abs(mu));
    if constexpr (kDiffusion == Diffusion::Riemann) {
      static_assert(kRiemann, "the Riemann pressure jump goes with the Riemann momentum term");
      const Real jump = (p_i - p_j + pc.rho0_g * dy) * pc.inv_rho0_c0 * f * r;  // times rho V of the other particle
      out.drho[l] += pi.rho * vol[j] * jump;
      drho_j -= rho[j] * pi.volume * jump;
    } else if constexpr (kDiffusion != Diffusion::Off) {
      Real drho_ji = rho[j] - pi.rho;
      if constexpr (kDiffusion == Diffusion::Hydrostatic) drho_ji -= pc.hydrostatic_drho * dy;
      const Real d = pc.delta_h_c0 * kTwo * drho_ji * (-f * r2) * inv_r2e;
      out.drho[l] += d * vol[j];
      drho_j -= d * pi.volume;
    }
    if constexpr (kJMomentum) {
      acc_ax[j] += pi.mass * force * dx;
      acc_ay[j] += pi.mass * force * dy;
      if constexpr (kLaminar) acc_ax[j] -= pi.mass * lam * dvx, acc_ay[j] -= pi.mass * lam * dvy;
      if constexpr (k3D) {
        acc_az[j] += pi.mass * force * dz;
        if constexpr (kLaminar) acc_az[j] -= pi.mass * lam * dvz;
      }
    }
    acc_drho[j] += drho_j;
  };
  if constexpr (k3D) for_each_lane_within(r, s.n, x, y, z, pi.x, pi.y, pi.z, pc.support2, lane);
  else for_each_lane_within(r, s.n, x, y, pi.x, pi.y, pc.support2, lane);
}

// The SPS stress term (sps_stress.hpp) over the fluid pairs (i, j), j in r, each pair once:
//   a_i += m_j (t_i + t_j) . grad_i W_ij,  a_j -= m_i (t_i + t_j) . grad_i W_ij,  t = tau / rho^2
struct StressI {
  double xx, xy, yy;
  double xz = 0, yz = 0, zz = 0;  // 3D
};
struct StressFields {  // t of every fluid particle j (xz, yz, zz: 3D only)
  const double *xx, *xy, *yy, *xz = nullptr, *yz = nullptr, *zz = nullptr;
};
// In double precision, whatever the accumulators' (Real: the fluid's pair precision).
template <class Kernel, class Real>
[[gnu::always_inline]] inline void add_sps_terms(const Kernel k, double support2, const ParticleI pi, const StressI ti, const ParticleStore& s,
                                                 const StressFields t, IndexRange r, LaneSums& out, const RateAccumulatorsOf<Real>& acc) {
  Real* __restrict acc_ax = acc.ax;
  Real* __restrict acc_ay = acc.ay;
  const double* __restrict txx = t.xx;
  const double* __restrict txy = t.xy;
  const double* __restrict tyy = t.yy;
  const double* __restrict x = s.x.data();
  const double* __restrict y = s.y.data();
  const double* __restrict m = s.mass.data();
  for_each_lane_within(r, static_cast<std::int32_t>(s.size()), x, y, pi.x, pi.y, support2, [&](int l, std::int32_t j, bool live) __attribute__((always_inline)) {
    const double dx = pi.x - x[j], dy = pi.y - y[j], r2 = dx * dx + dy * dy;
    const double f = (live && r2 < support2 ? 1.0 : 0.0) * k.grad_factor(std::min(r2, support2));
    const double gx = f * dx, gy = f * dy;
    const double sxx = ti.xx + txx[j], sxy = ti.xy + txy[j], syy = ti.yy + tyy[j];
    const double fx = sxx * gx + sxy * gy, fy = sxy * gx + syy * gy;
    out.ax[l] += m[j] * fx, out.ay[l] += m[j] * fy;
    acc_ax[j] -= static_cast<Real>(pi.mass * fx), acc_ay[j] -= static_cast<Real>(pi.mass * fy);
  });
}

// The same in 3D: t has six components (sps_stress.hpp), t . grad_i W its z row too.
template <class Kernel, class Real>
[[gnu::always_inline]] inline void add_sps_terms(const Kernel k, double support2, const ParticleI pi, const StressI ti, const ParticleStore& s,
                                                 const StressFields t, IndexRange r, LaneSumsOf<double, 3>& out, const RateAccumulatorsOf<Real>& acc) {
  Real* __restrict acc_ax = acc.ax;
  Real* __restrict acc_ay = acc.ay;
  Real* __restrict acc_az = acc.az;
  const double* __restrict x = s.x.data();
  const double* __restrict y = s.y.data();
  const double* __restrict z = s.z.data();
  const double* __restrict m = s.mass.data();
  const double* __restrict txx = t.xx;
  const double* __restrict txy = t.xy;
  const double* __restrict tyy = t.yy;
  const double* __restrict txz = t.xz;
  const double* __restrict tyz = t.yz;
  const double* __restrict tzz = t.zz;
  for_each_lane_within(r, static_cast<std::int32_t>(s.size()), x, y, z, pi.x, pi.y, pi.z, support2,
                       [&](int l, std::int32_t j, bool live) __attribute__((always_inline)) {
    const double dx = pi.x - x[j], dy = pi.y - y[j], dz = pi.z - z[j], r2 = dx * dx + dy * dy + dz * dz;
    const double f = (live && r2 < support2 ? 1.0 : 0.0) * k.grad_factor(std::min(r2, support2));
    const double gx = f * dx, gy = f * dy, gz = f * dz;
    const double sxx = ti.xx + txx[j], sxy = ti.xy + txy[j], syy = ti.yy + tyy[j];
    const double sxz = ti.xz + txz[j], syz = ti.yz + tyz[j], szz = ti.zz + tzz[j];
    const double fx = sxx * gx + sxy * gy + sxz * gz, fy = sxy * gx + syy * gy + syz * gz, fz = sxz * gx + syz * gy + szz * gz;
    out.ax[l] += m[j] * fx, out.ay[l] += m[j] * fy, out.az[l] += m[j] * fz;
    acc_ax[j] -= static_cast<Real>(pi.mass * fx), acc_ay[j] -= static_cast<Real>(pi.mass * fy), acc_az[j] -= static_cast<Real>(pi.mass * fz);
  });
}

// Monaghan & Kos (1999) repulsive force of wall particles on fluid particle i, per unit mass:
//   f = n_k R(psi) P(xi) eps,  R = A (1 - q) / sqrt(q), q = psi / 2h, A = 0.01 c_i^2 / h,
//   P = (1 + cos(pi xi / db)) / 2 (a partition of unity along the wall for particle spacing db),
//   eps = eps(z) + eps(u_perp): stronger deep under the still-water level and for fast approach.
struct RepulsiveConstants {
  double h, wall_spacing, c0;
  double still_level;  // highest initial water level [m]
};

[[gnu::always_inline]] inline void add_repulsive_force(const RepulsiveConstants& rc, const ParticleI& pi, const ParticleStore& w,
                                IndexRange r, LaneSums& out) {
  const double* __restrict x = w.x.data();
  const double* __restrict y = w.y.data();
  const double* __restrict vx = w.vx.data();
  const double* __restrict vy = w.vy.data();
  const double* __restrict nx = w.nx.data();
  const double* __restrict ny = w.ny.data();
  const double two_h = 2.0 * rc.h, a = 0.01 * pi.c * pi.c / rc.h;
  const double z = pi.y - rc.still_level;  // elevation above the still-water level
  const double eps_z = z >= 0 ? 0.02 : (-z < rc.still_level ? -z / rc.still_level + 0.02 : 1.0);
  const double pi_over_db = M_PI / rc.wall_spacing;
  // psi < 2h and xi < db: no force beyond r^2 = (2h)^2 + db^2.
  const double reach2 = two_h * two_h + rc.wall_spacing * rc.wall_spacing;
  for_each_lane_within(r, static_cast<std::int32_t>(w.size()), x, y, pi.x, pi.y, reach2, [&](int l, std::int32_t j, bool live) __attribute__((always_inline)) {
    const double dx = pi.x - x[j], dy = pi.y - y[j];
    const double psi = dx * nx[j] + dy * ny[j];               // distance off the wall
    const double xi = std::abs(dy * nx[j] - dx * ny[j]);      // distance along the wall
    const bool near = live && psi > 0.0 && psi < two_h && xi < rc.wall_spacing;
    const double q = std::clamp(psi / two_h, 1e-6, 1.0);
    const double u_perp = (pi.vx - vx[j]) * nx[j] + (pi.vy - vy[j]) * ny[j];
    const double eps_u = u_perp > 0.0 ? 0.0 : std::min(1.0, 20.0 * std::abs(u_perp) / rc.c0);
    const double force = near ? a * (1.0 - q) / std::sqrt(q) * 0.5 * (1.0 + std::cos(pi_over_db * xi)) * (eps_z + eps_u) : 0.0;
    out.ax[l] += force * nx[j];
    out.ay[l] += force * ny[j];
  });
}

// Contact force of modified dynamic walls. Their pressure keeps the fluid half a spacing off the
// face, but a fluid particle driven onto a wall particle (r -> 0, where the kernel gradient
// vanishes; seen in the impact corner of Buchner's dam break at dx = 0.01 m) feels no push and
// sinks through the layer. Only behind the face, a spring pushes it back, from the first-layer
// particle k (face offset o_k, |o_k| = dx/2) behind whose face it lies deepest:
//   f = n_k A min(1, -psi_k / (dx/2)),  psi_k = (x_i - q_k) . n_k < 0, q_k = x_k + o_k, n_k = o_k / |o_k|,
//   over the k within dx of i along their face; A = 4 U^2 / dx, U = 0.03 c0.
// On a flat face this is the partition-of-unity sum of Monaghan & Kos (1999), sum_k f_k P(xi_k)
// with P = (1 + cos(pi xi / dx)) / 2: the two particles within dx share psi and their P add to 1.
// At a concave corner that sum fades to nothing (each face's partition tapers off at its end, and
// the corner particle points along the diagonal, at no face): measured, a particle went out
// through Buchner's impact corner at dx = 0.005 m. The deepest face keeps the full push there.
// Measured: stronger (U = 0.05 or 0.2 c0), or acting from dx/4 in front of the face, it shoots
// particles back into the impact on the paper's obstacle and their density leaves the guard's
// band; at 0.03 c0 Buchner (dx 0.01 and 0.02) and the paper's obstacle (dx 0.01) run through
// with both mDBC variants.
struct ContactConstants {
  double dx, a;
  static ContactConstants for_spacing(double dx, double c0) {
    const double u = 0.03 * c0;
    return {dx, 4.0 * u * u / dx};
  }
};

// A fluid particle that lies squarely in front of a face is in the water, whatever other face it
// lies behind: within a spacing in front of a first-layer particle's face point and within half a
// spacing of it along the face (the stretch that particle stands for). Beside a solid's convex
// corner, and most of all an acute one (a wedge's tip), the water by one face lies behind the
// other face's line, within its particles' reach along it: at rest round a triangle 0.16 m high
// (a 53-degree tip) the spring, pushing it, threw jets of 2.5 m/s off the tip.
[[gnu::always_inline]] inline bool squarely_in_front(double psi, double along, double dx) { return psi >= 0.0 && psi < dx && along < 0.5 * dx; }

// A wall particle pointing at a corner or an edge, as near to its faces (0.71 dx in a lattice's
// corner or edge, 0.87 dx in a box's corner), is no first-layer particle: it pushes only where no
// face does, from the small region behind both faces at a convex corner that the faces' first
// layers do not reach (they stop dx/2 short of it), along its diagonal, within 0.6 dx of the
// corner along that. Without it a particle falling onto SPHERIC test 2's box slipped in at its
// top edge (t = 1.91 s, Adami slip walls).
constexpr double kCornerReach2 = 0.81;  // corner particles lie within 0.9 dx of their corner
constexpr double kCornerAlong = 0.6;

// The deepest penetration of particle i seen by each lane, with the normal it is pushed along.
template <int D>
struct DeepestLanes {
  double depth[kLanes], nx[kLanes], ny[kLanes];  // depth = min(1, -psi / (dx/2))
  double nz[D == 3 ? kLanes : 1];                // 3D
  DeepestLanes() {
    zero_lanes(depth, nx, ny);
    if constexpr (D == 3) zero_lanes(nz);
  }
  [[gnu::always_inline]] void keep(int l, double d, double x, double y, double z) {
    const bool deeper = d > depth[l];
    depth[l] = deeper ? d : depth[l];
    nx[l] = deeper ? x : nx[l];
    ny[l] = deeper ? y : ny[l];
    if constexpr (D == 3) nz[l] = deeper ? z : nz[l];
  }
  int deepest() const {  // the first lane of equal depth: a fixed order
    int k = 0;
    for (int l = 1; l < kLanes; ++l)
      if (depth[l] > depth[k]) k = l;
    return k;
  }
  void add(const ContactConstants& cc, int k, LaneSumsOf<double, D>& out) const {
    out.ax[0] += cc.a * depth[k] * nx[k], out.ay[0] += cc.a * depth[k] * ny[k];
    if constexpr (D == 3) out.az[0] += cc.a * depth[k] * nz[k];
  }
};

// What particle i's lanes found over all its wall ranges: behind faces, behind corners, and
// whether squarely in front of a face.
template <int D = 2>
struct ContactLanesOf {
  DeepestLanes<D> face, corner;
  double facing[kLanes];  // 1 where the lane found i squarely in front of a face
  ContactLanesOf() { zero_lanes(facing); }
  // Adds the spring of the deepest face to out, where none that of the deepest corner, unless i
  // lies squarely in front of a face.
  void add_force(const ContactConstants& cc, LaneSumsOf<double, D>& out) const {
    for (int l = 0; l < kLanes; ++l)
      if (facing[l] > 0) return;
    const int k = face.deepest();
    if (face.depth[k] == 0) {
      const int c = corner.deepest();
      if (corner.depth[c] > 0) return corner.add(cc, c, out);
    }
    face.add(cc, k, out);
  }
};
using ContactLanes = ContactLanesOf<2>;

// In 3D the same spring; "along the face" is then the distance from the face point q_k within
// the face's plane, |(x_i - q_k) - psi_k n_k|. Only a face the particle lies at most 1.5 dx
// behind pushes: in 3D a particle just past a box's front face also lies "behind" its top face
// (the box's height behind it) and would be pushed up through the box; in 2D one just past a
// side of a wedge lies deep behind the other side and would be pushed out through it.
template <int D = 2>
[[gnu::always_inline]] inline void find_contact(const ContactConstants& cc, const ParticleI& pi, const ParticleStore& w, IndexRange r,
                                                ContactLanesOf<D>& lanes) {
  const double* __restrict x = w.x.data();
  const double* __restrict y = w.y.data();
  const double* __restrict ox = w.nx.data();
  const double* __restrict oy = w.ny.data();
  const double* __restrict z = D == 3 ? w.z.data() : nullptr;
  const double* __restrict oz = D == 3 ? w.nz.data() : nullptr;
  const double first_layer2 = 0.36 * cc.dx * cc.dx;
  for_each_lane(r, static_cast<std::int32_t>(w.size()), [&](int l, std::int32_t j, bool live) __attribute__((always_inline)) {
    double o2 = ox[j] * ox[j] + oy[j] * oy[j];
    if constexpr (D == 3) o2 += oz[j] * oz[j];
    const double inv = o2 > 0 ? 1.0 / std::sqrt(o2) : 0.0, nx = ox[j] * inv, ny = oy[j] * inv;
    const double dx = pi.x - x[j] - ox[j], dy = pi.y - y[j] - oy[j];
    double psi = dx * nx + dy * ny, xi = 0;
    double nz = 0;
    if constexpr (D == 3) {
      nz = oz[j] * inv;
      const double dz = pi.z - z[j] - oz[j];
      psi += dz * nz;
      const double tx = dx - psi * nx, ty = dy - psi * ny, tz = dz - psi * nz;
      xi = std::sqrt(tx * tx + ty * ty + tz * tz);
    } else {
      xi = std::abs(dy * nx - dx * ny);
    }
    const bool first_layer = live && o2 > 0 && o2 < first_layer2;
    const bool near = first_layer && psi < 0.0 && psi > -1.5 * cc.dx && xi < cc.dx;
    lanes.facing[l] = first_layer && squarely_in_front(psi, xi, cc.dx) ? 1.0 : lanes.facing[l];
    const bool in_corner = live && o2 >= first_layer2 && o2 < kCornerReach2 * cc.dx * cc.dx && psi < 0.0 && psi > -1.5 * cc.dx &&
                           xi < kCornerAlong * cc.dx;
    const double depth = std::min(1.0, -psi / (0.5 * cc.dx));
    lanes.corner.keep(l, in_corner ? depth : 0.0, nx, ny, nz);
    lanes.face.keep(l, near ? depth : 0.0, nx, ny, nz);
  });
}

}  // namespace dambreak
