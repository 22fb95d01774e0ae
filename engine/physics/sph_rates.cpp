#include "engine/physics/sph_rates.hpp"

#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

#include <algorithm>
#include <cassert>
#include <array>

#include <cmath>

namespace dambreak {

SphRates::SphRates(const CaseConfig& cfg, double wall_spacing, FluidLanes lanes, ThreadTeam* team)
    : kernel_(cfg.schemes.kernel),
      dimension_(cfg.dimension),
      boundary_(cfg.schemes.boundary),
      diffusion_(cfg.schemes.delta > 0 ? cfg.schemes.diffusion : DiffusionKind::None),
      laminar_(cfg.physics.viscosity != ViscosityKind::Artificial),
      turbulent_(cfg.physics.viscosity == ViscosityKind::LaminarSps),
      precision_(cfg.schemes.pair_precision),
      riemann_(cfg.schemes.pressure == PressureKind::Riemann),
      twin_lanes_(lanes == FluidLanes::TwoWhereAvailable && precision_ == PairPrecision::Single && kernel_ == KernelKind::WendlandC2 &&
                  twin_lanes_available()),
      eos_{cfg.physics.rho0, sound_speed(cfg), cfg.physics.gamma},
      gravity_(cfg.physics.gravity),
      team_(team) {
  const double h = smoothing_length(cfg), c0 = sound_speed(cfg);
  pair_ = PairConstants{h, 4 * h * h, 0.01 * h * h, cfg.physics.alpha, cfg.physics.beta,
                        cfg.schemes.delta * h * c0, cfg.physics.rho0 * cfg.physics.gravity / (c0 * c0)};
  if (laminar_) pair_.alpha = pair_.beta = 0, pair_.four_nu = 4 * cfg.physics.nu;  // laminar replaces Pi_ij
  pair_.eta = 0.1 * h;
  pair_.rho0_c0 = cfg.physics.rho0 * c0, pair_.inv_rho0_c0 = 1 / pair_.rho0_c0, pair_.inv_c0 = 1 / c0;
  pair_.rho0_g = cfg.physics.rho0 * cfg.physics.gravity;
  slip_pair_ = pair_;
  slip_pair_.alpha = slip_pair_.beta = 0;  // repulsive walls are slip walls (paper sec. 2.3)
  repulsive_ = RepulsiveConstants{h, wall_spacing, c0, highest_water_level(cfg)};
  contact_ = ContactConstants::for_spacing(cfg.resolution.dx, c0);
  sps_.dx = cfg.resolution.dx;
  modified_ = ModifiedBoundary{boundary_ == BoundaryKind::ModifiedNoSlip, cfg.physics.rho0};
  extrapolated_ = ExtrapolatedBoundary{boundary_ == BoundaryKind::AdamiNoSlip, eos_, gravity_};
}

namespace {
// Blocks of about this many fluid particles, at most kMaxBlocks: enough for two threads to even
// out a core slowed for a moment, few enough that the windows' overlap (up to two rows of cells a
// block) stays small beside the store.
constexpr std::int32_t kBlockParticles = 128, kMaxBlocks = 16;
// Particles an equation-of-state chunk: its fields and their single-precision copies, about 120 kB,
// stay in a core's 1 MB L2 cache between the two loops.
constexpr std::int64_t kEosChunk = 1024;

template <int D = 2>
ParticleI particle_i(const ParticleStore& f, std::int32_t i) {
  if constexpr (D == 3) return {f.x[i], f.y[i], f.vx[i], f.vy[i], f.rho[i], f.p_rho2[i], f.c[i], f.mass[i], f.volume[i], f.z[i], f.vz[i]};
  else return {f.x[i], f.y[i], f.vx[i], f.vy[i], f.rho[i], f.p_rho2[i], f.c[i], f.mass[i], f.volume[i]};
}
}  // namespace

void SphRates::plan_blocks(std::int32_t nf, const CellList& fluid_cells, std::int32_t nw, const CellList& wall_cells) const {
  const std::int32_t count = std::clamp(nf / kBlockParticles, 1, kMaxBlocks);
  blocks_.resize(static_cast<std::size_t>(count));  // sized once: no allocation in the time step
  std::vector<Window>& fluid_windows = fluid_windows_;
  std::vector<Window>& wall_windows = wall_windows_;
  fluid_windows.resize(blocks_.size()), wall_windows.resize(blocks_.size());
  for (std::int32_t b = 0; b < count; ++b) {
    const auto u = static_cast<std::size_t>(b);
    const std::int32_t lo = static_cast<std::int32_t>(static_cast<std::int64_t>(nf) * b / count);
    const std::int32_t hi = static_cast<std::int32_t>(static_cast<std::int64_t>(nf) * (b + 1) / count);
    blocks_[u] = {lo, hi};
    if (lo == hi) {  // no particles (only when nf == 0)
      fluid_windows[u] = {lo, lo}, wall_windows[u] = b > 0 ? wall_windows[u - 1] : Window{};
      continue;
    }
    // Forward pairs reach no further than the end of the row above a block's last particle, wall
    // pairs no further than the rows next to its first and last; dead SIMD lanes up to a chunk
    // beyond either end.
    // (In 3D "the row above" is the farthest of the forward rows, a layer and a row on.)
    const int first_row = fluid_cells.row_of(lo), last_row = fluid_cells.row_of(hi - 1), span = fluid_cells.neighbour_row_span();
    fluid_windows[u] = {std::max(0, lo - kLanes), std::min(nf, fluid_cells.rows(last_row + span, last_row + span).end + kLanes)};
    const IndexRange near = wall_cells.rows(first_row - span, last_row + span);
    wall_windows[u] = {std::max(0, near.begin - kLanes), std::min(nw, near.end + kLanes)};
  }
  const int rates = dimension_ == 3 ? 4 : 3;  // ax, ay, drho (and az)
  if (precision_ == PairPrecision::Single) fluid_partials_single_.plan(fluid_windows, rates);
  else fluid_partials_.plan(fluid_windows, rates);
  wall_partials_.plan(wall_windows, 1);
  block_wall_power_.assign(blocks_.size(), 0.0);
  for (Field* f : {&wall_ax_, &wall_ay_, &wall_drho_})
    if (f->size() != nf) f->resize(nf);
  if (dimension_ == 3 && wall_az_.size() != nf) wall_az_.resize(nf);
}

template <class Kernel, bool kRepulsive, bool kLaminar, bool kRiemann>
DAMBREAK_VECTOR_CLONES double SphRates::sum_wall_pairs(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells,
                                                       const ParticleStore& walls, const CellList& wall_cells, std::size_t u) const {
  constexpr int D = Kernel::kDimension;
  const RateAccumulators wa{nullptr, nullptr, wall_partials_.field(u, 0)};
  const PairSource<double> wall_source = pair_source(walls);
  const bool push_only_walls = walls_from_fluid(boundary_);
  double wall_power = 0, max_mu = 0;
  // On one grid (a simulation's lists share it) a fluid particle's cell is its key already.
  const bool one_grid = fluid_cells.grid() == wall_cells.grid();
  for (std::int32_t i = blocks_[u].lo; i < blocks_[u].hi; ++i) {
    bool near = true;
    if (one_grid) near = wall_cells.may_reach_cell(fluid_cells.cell_of(i));
    else if constexpr (D == 3) near = wall_cells.may_reach(fluid.x[i], fluid.y[i], fluid.z[i]);
    else near = wall_cells.may_reach(fluid.x[i], fluid.y[i]);
    if (!near) {  // most particles: no wall near
      wall_ax_[i] = wall_ay_[i] = wall_drho_[i] = 0;
      if constexpr (D == 3) wall_az_[i] = 0;
      continue;
    }
    const ParticleI pi = particle_i<D>(fluid, i);
    LaneSumsOf<double, D> by_walls;  // kept apart to account for the work the walls do on the fluid
    // Walls that take their state from the fluid push and never pull by the fluid particle's own tension (p < 0, the
    // stretched tongue of a dam break). mDBC's pressure is >= 0; Adami's follows the fluid's, tension too, which
    // draws a film in: no_penetration.hpp.
    ParticleI pw = pi;
    if (push_only_walls) pw.p_over_rho2 = std::max(0.0, pi.p_over_rho2);
    ContactLanesOf<D> contact;
    bool near_walls = false;  // most particles are not: their walls' sums are zero and not added up
    auto add_wall_range = [&](IndexRange r) __attribute__((always_inline)) {
      near_walls = true;
      // Repulsive walls are slip walls: no viscous term of either kind.
      add_pair_terms<Diffusion::Off, false, kLaminar && !kRepulsive, kRiemann>(k, kRepulsive ? slip_pair_ : pair_, pw, wall_source, r, by_walls, wa);
      if constexpr (kRepulsive) add_repulsive_force(repulsive_, pi, walls, r, by_walls);  // (2D only, validate_case)
      else if (push_only_walls) find_contact<D>(contact_, pi, walls, r, contact);
    };
    if constexpr (D == 3) wall_cells.for_each_neighbour_range(pi.x, pi.y, pi.z, add_wall_range);
    else wall_cells.for_each_neighbour_range(pi.x, pi.y, add_wall_range);
    double wall_ax = 0, wall_ay = 0, wall_drho = 0, wall_az = 0;
    if (near_walls) {
      if (push_only_walls) contact.add_force(contact_, by_walls);
      wall_ax = by_walls.total_ax(), wall_ay = by_walls.total_ay(), wall_drho = by_walls.total_drho();
      if constexpr (D == 3) wall_az = by_walls.total_az();
      wall_power += pi.mass * (wall_ax * pi.vx + wall_ay * pi.vy);
      if constexpr (D == 3) wall_power += pi.mass * wall_az * pi.vz;
      max_mu = std::max(max_mu, by_walls.max_mu());
    }
    wall_ax_[i] = wall_ax, wall_ay_[i] = wall_ay, wall_drho_[i] = wall_drho;
    if constexpr (D == 3) wall_az_[i] = wall_az;
  }
  block_wall_power_[u] = wall_power;
  return max_mu;
}

template <class Real, class Kernel, Diffusion kDiffusion, bool kLaminar>
DAMBREAK_VECTOR_CLONES SphRates::BlockMaxima SphRates::sum_fluid_pairs(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells,
                                                                       std::size_t u) const {
  constexpr int D = Kernel::kDimension;
  BlockMaxima maxima;
  BasicBlockPartials<Real>& partials = fluid_partials<Real>();
  const RateAccumulatorsOf<Real> fa{partials.field(u, 0), partials.field(u, 1), partials.field(u, 2), D == 3 ? partials.field(u, 3) : nullptr};
  const PairSource<Real> fluid_source = [&] {
    if constexpr (std::is_same_v<Real, float>) return fluid_mirror_.source();
    else return pair_source(fluid);
  }();
  const PairConstantsOf<Real> fluid_pair = pair_.as<Real>();
  bool twins = false;  // the block's pairs summed two particles a register (twin_pair_terms.hpp)
#if DAMBREAK_TWIN_LANES
  if constexpr (std::is_same_v<Real, float> && std::is_same_v<Kernel, WendlandC2Kernel<D>>) {
    if (twin_lanes_ && fluid_source.n >= kLanes) {
      maxima = sum_twin_fluid_pairs<kDiffusion, kLaminar, D>(k, fluid, fluid_source, fluid_cells, u);
      twins = true;
    }
  }
#endif
  for (std::int32_t i = blocks_[u].lo; i < blocks_[u].hi && !twins; ++i) {
    const ParticleI pi = particle_i<D>(fluid, i);
    const ParticleOf<Real> pi_real = pi.as<Real>();
    LaneSumsOf<Real, D> sums;
    auto add_range = [&](IndexRange r) __attribute__((always_inline)) {
      add_pair_terms<kDiffusion, true, kLaminar, kDiffusion == Diffusion::Riemann>(k, fluid_pair, pi_real, fluid_source, r, sums, fa);
    };
    if constexpr (D == 3) fluid_cells.for_each_forward_range(i, pi.x, pi.y, pi.z, add_range);
    else fluid_cells.for_each_forward_range(i, pi.x, pi.y, add_range);
    add_particle_totals(fa, fluid, i, sums.total_ax(), sums.total_ay(), sums.total_drho(), sums.max_mu(), maxima);
    if constexpr (D == 3) add_particle_total_az(fa, i, sums.total_az());
  }
  // Laminar + SPS: the SPS stress over the same pairs, a pass of its own (not one more variant
  // of the pass above: that would compile every combination once more).
  if (turbulent_) {
    constexpr bool k3D = D == 3;
    const StressFields t{sps_.txx.data(), sps_.txy.data(), sps_.tyy.data(), k3D ? sps_.txz.data() : nullptr, k3D ? sps_.tyz.data() : nullptr,
                         k3D ? sps_.tzz.data() : nullptr};
    for (std::int32_t i = blocks_[u].lo; i < blocks_[u].hi; ++i) {
      const ParticleI pi = particle_i<D>(fluid, i);
      StressI ti{sps_.txx[i], sps_.txy[i], sps_.tyy[i]};
      if constexpr (k3D) ti.xz = sps_.txz[i], ti.yz = sps_.tyz[i], ti.zz = sps_.tzz[i];
      LaneSumsOf<double, D> sums;
      auto add_range = [&](IndexRange r) __attribute__((always_inline)) { add_sps_terms(k, pair_.support2, pi, ti, fluid, t, r, sums, fa); };
      if constexpr (k3D) fluid_cells.for_each_forward_range(i, pi.x, pi.y, pi.z, add_range);
      else fluid_cells.for_each_forward_range(i, pi.x, pi.y, add_range);
      fa.ax[i] += static_cast<Real>(sums.total_ax()), fa.ay[i] += static_cast<Real>(sums.total_ay());
      if constexpr (k3D) fa.az[i] += static_cast<Real>(sums.total_az());
    }
  }
  return maxima;
}

#if DAMBREAK_TWIN_LANES
template <Diffusion kDiffusion, bool kLaminar, int D>
DAMBREAK_TWIN_TARGET SphRates::BlockMaxima SphRates::sum_twin_fluid_pairs(const WendlandC2Kernel<D>& k, const ParticleStore& fluid,
                                                                          const PairSource<float>& source, const CellList& fluid_cells,
                                                                          std::size_t u) const {
  BlockMaxima maxima;
  FloatBlockPartials& partials = fluid_partials_single_;
  const RateAccumulatorsOf<float> fa{partials.field(u, 0), partials.field(u, 1), partials.field(u, 2), D == 3 ? partials.field(u, 3) : nullptr};
  const PairConstantsOf<float> pc = pair_.as<float>();
  const std::int32_t hi = blocks_[u].hi;
  for (std::int32_t i = blocks_[u].lo; i < hi;) {
    // i and the next particle if it is in the same row (their forward stencils then share the
    // row above); else i alone, the high half dead.
    const bool twin = i + 1 < hi && fluid_cells.row_of(i + 1) == fluid_cells.row_of(i);
    const std::int32_t i1 = twin ? i + 1 : i;
    const TwinI pi = twin_particles<D>(source, i, i1);
    const double x_min = std::min(fluid.x[i], fluid.x[i1]), x_max = std::max(fluid.x[i], fluid.x[i1]);
    TwinSums sums = zero_twin_sums();
    const std::int32_t i1_from = twin ? i + 2 : INT32_MAX;  // i1's pairs in its row start after it
    if constexpr (D == 3) {
      const CellList::TwinForwardRanges3 r = fluid_cells.forward_ranges(i, x_min, x_max, fluid.y[i], fluid.z[i], fluid.y[i1], fluid.z[i1]);
      for (int k_range = 0; k_range < r.count; ++k_range) {
        const IndexRange range = r.range[k_range];
        if (range.begin < range.end)
          add_twin_pair_terms<kDiffusion, kLaminar>(k, pc, pi, source, range, k_range == 0 ? i1_from : twin ? range.begin : INT32_MAX, sums, fa);
      }
    } else {
      const CellList::ForwardRanges r = fluid_cells.forward_ranges(i, x_min, x_max, std::max(fluid.y[i], fluid.y[i1]));
      if (r.row.begin < r.row.end) add_twin_pair_terms<kDiffusion, kLaminar>(k, pc, pi, source, r.row, i1_from, sums, fa);
      if (r.above.begin < r.above.end)
        add_twin_pair_terms<kDiffusion, kLaminar>(k, pc, pi, source, r.above, twin ? r.above.begin : INT32_MAX, sums, fa);
    }
    const TwinTotals t = twin_totals<D>(sums);
    const int particles = twin ? 2 : 1;
    for (int half = 0; half < particles; ++half) {
      add_particle_totals(fa, fluid, i + half, t.ax[half], t.ay[half], t.drho[half], t.mu_max[half], maxima);
      if constexpr (D == 3) add_particle_total_az(fa, i + half, t.az[half]);
    }
    i += particles;
  }
  return maxima;
}
#endif

template <class Real, class Kernel, Diffusion kDiffusion, bool kRepulsive, bool kLaminar>
SphRates::BlockMaxima SphRates::sum_block(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                                          const CellList& wall_cells, std::size_t u) const {
  fluid_partials<Real>().zero(u), wall_partials_.zero(u);
  // The walls first: the fluid pass adds their totals with its own, one sum per particle.
  const double wall_mu =
      sum_wall_pairs<Kernel, kRepulsive, kLaminar, kDiffusion == Diffusion::Riemann>(k, fluid, fluid_cells, walls, wall_cells, u);
  BlockMaxima maxima = sum_fluid_pairs<Real, Kernel, kDiffusion, kLaminar>(k, fluid, fluid_cells, u);
  maxima.mu = std::max(maxima.mu, wall_mu);
  return maxima;
}

template <class Real, class Kernel, Diffusion kDiffusion, bool kRepulsive, bool kLaminar>
RateSummary SphRates::compute_with(const Kernel& k, ParticleStore& fluid, const CellList& fluid_cells, ParticleStore& walls,
                                   const CellList& wall_cells, bool fluid_eos_done) const {
  const auto nf = static_cast<std::int32_t>(fluid.size()), nw = static_cast<std::int32_t>(walls.size());
  plan_blocks(nf, fluid_cells, nw, wall_cells);
  claims_.reset(blocks_.size());
  // Reproducible sums on any schedule and thread count: each block of particles i sums into its
  // own buffers (BlockPartials), which are added in block order, and so is the walls' power.
  // Maxima are exact in any order.
  constexpr bool kMirrored = std::is_same_v<Real, float>;
  constexpr int D = Kernel::kDimension;
  if constexpr (kMirrored) fluid_mirror_.resize(fluid);
  thread_maxima_.reset(team_, Maxima{});
  parallel_region(team_, true, [&](const TeamMember& member) {
    Maxima& maxima = thread_maxima_[member];
    const Stretch own = own_stretch(nf, member);
    // Every thread its stretch; every block reads all of them. A chunk at a time, so that the
    // copy reads what the equation of state has just written while it is in cache (a stretch of
    // a large tank is far larger than the cache).
    for (std::int64_t lo = own.begin; lo < own.end; lo += kEosChunk) {
      const std::int64_t hi = std::min(own.end, lo + kEosChunk);
      if (!fluid_eos_done) eos_.update_stretch(fluid, lo, hi);
      if constexpr (kMirrored) fluid_mirror_.copy(fluid, lo, hi);
    }
    if (kMirrored || !fluid_eos_done) member.barrier();
    claims_.run(member, [&](std::size_t b) {
      const BlockMaxima m = sum_block<Real, Kernel, kDiffusion, kRepulsive, kLaminar>(k, fluid, fluid_cells, walls, wall_cells, b);
      maxima.mu = std::max(maxima.mu, m.mu), maxima.c = std::max(maxima.c, m.c);
    });
    member.barrier();  // every block's buffers are complete
    const std::array<double*, 4> fluid_rates{fluid.ax.data(), fluid.ay.data(), fluid.drho.data(), fluid.az.data()};
    const std::array start{0.0, -gravity_, 0.0, 0.0};
    fluid_partials<Real>().reduce(member, nf, std::span(fluid_rates).first(D + 1), std::span(start).first(D + 1));
    // The largest acceleration over the stretch this thread has just summed, while it is in
    // cache and with no barrier before it.
    double accel2 = 0;
    if constexpr (D == 3)
      for (std::int64_t i = own.begin; i < own.end; ++i)
        accel2 = std::max(accel2, fluid.ax[i] * fluid.ax[i] + fluid.ay[i] * fluid.ay[i] + fluid.az[i] * fluid.az[i]);
    else
      for (std::int64_t i = own.begin; i < own.end; ++i) accel2 = std::max(accel2, fluid.ax[i] * fluid.ax[i] + fluid.ay[i] * fluid.ay[i]);
    maxima.accel2 = accel2;
    const std::array<double*, 1> wall_rates{walls.drho.data()};
    wall_partials_.reduce(member, nw, wall_rates, std::array{0.0});
  });
  const Maxima top = thread_maxima_.fold(Maxima{}, [](Maxima a, const Maxima& b) {
    return Maxima{std::max(a.accel2, b.accel2), std::max(a.mu, b.mu), std::max(a.c, b.c)};
  });
  double wall_power = 0;
  for (double w : block_wall_power_) wall_power += w;
  return {std::sqrt(top.accel2), top.mu, top.c, wall_power};
}

RateSummary SphRates::compute(ParticleStore& fluid, CellList& fluid_cells, ParticleStore& walls, CellList& wall_cells,
                              bool walls_move) const {
  // What this evaluation writes before reading it, and the wall normals a fluid store leaves at
  // zero, need not move with the particles.
  assert((fluid.nx == 0).all() && (fluid.ny == 0).all());
  fluid_cells.rebuild(fluid, fluid.fluid_resort_stale(), team_);
  if (walls_move) wall_cells.rebuild(walls, {}, team_);
  // The fluid's equation of state runs inside the pair sums' parallel region, each thread on the
  // stretch it then copies (one parallel region less an evaluation), unless a pass before the sums
  // reads the fluid's volumes or pressures: the walls taken from the fluid and the SPS stress.
  const bool from_fluid = walls_from_fluid(boundary_);
  const bool fluid_eos_first = from_fluid || turbulent_;
  if (fluid_eos_first) eos_.update(fluid, team_);
  if (from_fluid) {
    motion_vx_ = walls.vx, motion_vy_ = walls.vy;
    if (adami_walls(boundary_)) extrapolated_.extrapolate(kernel_, pair_.h, fluid, fluid_cells, walls, motion_vx_, motion_vy_, team_);
    else modified_.extrapolate(kernel_, pair_.h, fluid, fluid_cells, walls, motion_vx_, motion_vy_, team_);
  }
  eos_.update(walls, team_);
  if (turbulent_) sps_.update(kernel_, pair_.h, fluid, fluid_cells, walls, wall_cells, team_);
  const RateSummary summary = with_kernel(kernel_, dimension_, pair_.h, [&](const auto& k) {
    using K = std::decay_t<decltype(k)>;
    auto by_precision = [&]<Diffusion kD, bool kRepulsive, bool kLaminar>() {
      return precision_ == PairPrecision::Single
                 ? compute_with<float, K, kD, kRepulsive, kLaminar>(k, fluid, fluid_cells, walls, wall_cells, fluid_eos_first)
                 : compute_with<double, K, kD, kRepulsive, kLaminar>(k, fluid, fluid_cells, walls, wall_cells, fluid_eos_first);
    };
    auto by_viscosity = [&]<Diffusion kD, bool kRepulsive>() {
      return laminar_ ? by_precision.template operator()<kD, kRepulsive, true>() : by_precision.template operator()<kD, kRepulsive, false>();
    };
    auto by_boundary = [&]<Diffusion kD>() {
      // The Riemann term and 3D: layered walls only (validate_case).
      if constexpr (kD == Diffusion::Riemann || K::kDimension == 3) return by_viscosity.template operator()<kD, false>();
      else
        return boundary_ == BoundaryKind::Repulsive ? by_viscosity.template operator()<kD, true>()
                                                    : by_viscosity.template operator()<kD, false>();
    };
    if (riemann_) return by_boundary.template operator()<Diffusion::Riemann>();
    switch (diffusion_) {
      case DiffusionKind::Molteni: return by_boundary.template operator()<Diffusion::Plain>();
      case DiffusionKind::Fourtakas: return by_boundary.template operator()<Diffusion::Hydrostatic>();
      case DiffusionKind::None: break;
    }
    return by_boundary.template operator()<Diffusion::Off>();
  });
  if (from_fluid) {  // their density comes from the fluid, not from continuity; their motion is their own
    walls.drho.setZero();
    walls.vx.swap(motion_vx_), walls.vy.swap(motion_vy_);
    if (walls.three_d()) walls.vz.setZero();  // 3D walls rest (no gate in 3D yet)
  }
  // Walls feel no force: they rest or move at their prescribed constant velocity. Written here
  // like every other rate, so that an integrator may reuse the arrays it saved (Beeman swaps them).
  walls.ax.setZero(), walls.ay.setZero();
  if (walls.three_d()) walls.az.setZero();
  return summary;
}

template <class Kernel>
DAMBREAK_VECTOR_CLONES void SphRates::shepard_stretch(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, double* out,
                                                      std::int64_t begin, std::int64_t end) const {
  const double* __restrict x = fluid.x.data();
  const double* __restrict y = fluid.y.data();
  const double* __restrict m = fluid.mass.data();
  const double* __restrict vol = shepard_volume_.data();
  constexpr bool k3D = Kernel::kDimension == 3;
  const double* __restrict z = k3D ? fluid.z.data() : nullptr;
  for (std::int64_t i = begin; i < end; ++i) {
    const double xi = x[i], yi = y[i], zi = k3D ? z[i] : 0.0;
    double num = 0, den = 0;
    auto add_range = [&](IndexRange r) __attribute__((always_inline)) {
      double n = 0, d = 0;
#pragma omp simd reduction(+ : n, d)
      for (std::int32_t j = r.begin; j < r.end; ++j) {
        const double dx = xi - x[j], dy = yi - y[j];
        double r2 = dx * dx + dy * dy;
        if constexpr (k3D) r2 += (zi - z[j]) * (zi - z[j]);
        const double w = k.w(std::sqrt(r2));
        n += m[j] * w;
        d += vol[j] * w;
      }
      num += n, den += d;
    };
    if constexpr (k3D) fluid_cells.for_each_neighbour_range(xi, yi, zi, add_range);
    else fluid_cells.for_each_neighbour_range(xi, yi, add_range);
    out[i] = num / den;  // den > 0: the self term W(0) V_i is always in the sum
  }
}

void SphRates::shepard(ParticleStore& fluid, CellList& fluid_cells, Field& scratch) const {
  fluid_cells.rebuild(fluid, {}, team_);
  const auto n = static_cast<std::int64_t>(fluid.size());
  if (scratch.size() != fluid.rho.size()) scratch.resize(fluid.rho.size());
  if (shepard_volume_.size() != fluid.rho.size()) shepard_volume_.resize(fluid.rho.size());
  with_kernel(kernel_, dimension_, pair_.h, [&](const auto& k) {
    // Every particle's neighbour sums: worth a team at any size (unlike the O(N) passes).
    parallel_region(team_, true, [&](const TeamMember& member) {
      const Stretch own = own_stretch(n, member);
      // m_j / rho_j once a particle, not once a pair: a division a lane beside the kernel's
      // square root and its own division held the pass to the divider's pace.
      for (std::int64_t i = own.begin; i < own.end; ++i) shepard_volume_[i] = fluid.mass[i] / fluid.rho[i];
      member.barrier();
      shepard_stretch(k, fluid, fluid_cells, scratch.data(), own.begin, own.end);
    });
  });
  fluid.rho.swap(scratch);
}

}  // namespace dambreak
