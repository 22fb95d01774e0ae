#pragma once
// Right-hand side of the SPH equations for the whole particle system: re-sorts particles into
// cell order, applies the equation of state, then sums the pair terms into accelerations and
// density rates. Wall particles take part in the sums of their fluid neighbours and evolve
// their own density by continuity (they are fixed in space):
//  dynamic walls (Crespo et al. 2007): layers as thick as the kernel support, viscous (no slip);
//  repulsive walls (the paper, sec. 2.3): one layer, slip (no viscosity), plus the Monaghan &
//  Kos (1999) short-range repulsion that keeps fluid particles from crossing;
//  modified dynamic walls (English et al. 2022): dynamic layers whose density and velocity are
//  taken from the fluid at mirrored ghost nodes before each evaluation (modified_boundary.hpp);
//  pressure-extrapolated walls (Adami et al. 2012): layers whose pressure is extrapolated from the
//  fluid about each wall particle before each evaluation (extrapolated_boundary.hpp).
#include <type_traits>
#include <vector>

#include "engine/neighbours/cell_list.hpp"
#include "engine/parallel/block_claims.hpp"
#include "engine/parallel/block_partials.hpp"
#include "engine/particles/particle_store.hpp"
#include "engine/physics/extrapolated_boundary.hpp"
#include "engine/physics/modified_boundary.hpp"
#include "engine/physics/pair_source.hpp"
#include "engine/physics/pair_terms.hpp"
#include "engine/physics/sps_stress.hpp"
#include "engine/physics/tait_eos.hpp"
#include "engine/physics/twin_pair_terms.hpp"
#include "engine/scene/case_config.hpp"

namespace dambreak {

struct RateSummary {
  double max_accel = 0;  // max |a_i| over the fluid [m/s^2]
  double max_mu = 0;     // max |h v_ij . x_ij / (r^2 + eta^2)| [m/s] (Monaghan & Kos 1999 step limit)
  double max_c = 0;      // max local sound speed [m/s]
  double wall_power = 0; // sum_i m_i a_wall,i . v_i [W per m of width]: work rate of the walls on the fluid
};

class SphRates {
 public:
  // Single-precision fluid pairs take two particles a register where the CPU has AVX-512 (the
  // default) or one particle a register anywhere (the same sums in another order: for tests).
  enum class FluidLanes { TwoWhereAvailable, One };
  // Its passes run on the team's threads (all on the calling one without a team).
  SphRates(const CaseConfig& config, double wall_spacing, FluidLanes lanes = FluidLanes::TwoWhereAvailable, ThreadTeam* team = nullptr);

  // Writes ax, ay and drho of every particle of both stores (the walls' accelerations: zero)
  // before reading any of them.
  RateSummary compute(ParticleStore& fluid, CellList& fluid_cells, ParticleStore& walls, CellList& wall_cells,
                      bool walls_move) const;
  // Shepard filter (density re-initialisation): rho_i = sum_j m_j W_ij / sum_j V_j W_ij over the fluid.
  void shepard(ParticleStore& fluid, CellList& fluid_cells, Field& scratch) const;

  const TaitEos& eos() const { return eos_; }
  double h() const { return pair_.h; }
  int dimension() const { return dimension_; }
  KernelKind kernel() const { return kernel_; }
  bool twin_lanes() const { return twin_lanes_; }  // single-precision fluid pairs two particles a register

 private:
  template <class Real, class Kernel, Diffusion kDiffusion, bool kRepulsive, bool kLaminar>
  RateSummary compute_with(const Kernel& k, ParticleStore& fluid, const CellList& fluid_cells, ParticleStore& walls,
                           const CellList& wall_cells, bool fluid_eos_done) const;  // else the equation of state runs in it
  // The pair sums of block u into its buffers. Its two passes are the hot loops, built for each
  // vector ISA where the build dispatches by CPU (engine/parallel/vector_dispatch.hpp).
  struct BlockMaxima {
    double mu = 0, c = 0;
  };
  template <class Kernel>
  void shepard_stretch(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, double* out, std::int64_t begin,
                       std::int64_t end) const;  // Shepard's sums of particles [begin, end), likewise built per ISA
  // Block u: its buffers zeroed, then its particles' wall pairs, then their fluid pairs. Two passes,
  // so that the precision and the diffusion (the fluid's) and the boundary (the walls') are
  // template parameters of one pass each, not of both: half the instantiations to compile.
  template <class Real, class Kernel, Diffusion kDiffusion, bool kRepulsive, bool kLaminar>
  BlockMaxima sum_block(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                        const CellList& wall_cells, std::size_t u) const;
  // The walls' pair terms (in double) and forces on each particle i of block u, into the walls'
  // buffers and wall_ax_, wall_ay_, wall_drho_ at i (zero where no wall is near); returns the largest mu.
  template <class Kernel, bool kRepulsive, bool kLaminar, bool kRiemann>
  double sum_wall_pairs(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, const ParticleStore& walls,
                        const CellList& wall_cells, std::size_t u) const;
  // The fluid pairs of block u in precision Real, each particle's own sums added with its wall totals.
  template <class Real, class Kernel, Diffusion kDiffusion, bool kLaminar>
  BlockMaxima sum_fluid_pairs(const Kernel& k, const ParticleStore& fluid, const CellList& fluid_cells, std::size_t u) const;
  // Particle i's own pair totals plus its walls' (one sum, in double), into its block's buffers; its maxima.
  template <class Real>
  void add_particle_totals(const RateAccumulatorsOf<Real>& fa, const ParticleStore& fluid, std::int32_t i, double ax, double ay, double drho,
                           double mu, BlockMaxima& maxima) const {
    fa.ax[i] += static_cast<Real>(ax + wall_ax_[i]), fa.ay[i] += static_cast<Real>(ay + wall_ay_[i]);
    fa.drho[i] += static_cast<Real>(drho + wall_drho_[i]);
    maxima.mu = std::max(maxima.mu, mu), maxima.c = std::max(maxima.c, fluid.c[i]);
  }
  template <class Real>  // and the third axis' (3D)
  void add_particle_total_az(const RateAccumulatorsOf<Real>& fa, std::int32_t i, double az) const {
    fa.az[i] += static_cast<Real>(az + wall_az_[i]);
  }
#if DAMBREAK_TWIN_LANES
  // The same in single precision, two particles of a row at a time (twin_pair_terms.hpp), built
  // for AVX-512 and run where the CPU has it (twin_lanes_).
  template <Diffusion kDiffusion, bool kLaminar, int D>
  DAMBREAK_TWIN_TARGET BlockMaxima sum_twin_fluid_pairs(const WendlandC2Kernel<D>& k, const ParticleStore& fluid, const PairSource<float>& source,
                                                        const CellList& fluid_cells, std::size_t u) const;
#endif

  KernelKind kernel_;
  int dimension_;  // 2 or 3: the kernels' normalisation and the vectors' components
  BoundaryKind boundary_;
  DiffusionKind diffusion_;
  bool laminar_, turbulent_;
  PairPrecision precision_;  // of the fluid-fluid pairs; the walls' are in double
  bool riemann_;             // the Riemann solver's pressure term (diffusion then none)
  bool twin_lanes_;          // single-precision fluid pairs two particles at a time (AVX-512, Wendland C2)
  TaitEos eos_;
  PairConstants pair_, slip_pair_;
  RepulsiveConstants repulsive_;
  ModifiedBoundary modified_;
  ExtrapolatedBoundary extrapolated_;
  ContactConstants contact_;
  mutable SpsStress sps_;  // laminar + SPS only: per-particle stress of the current evaluation
  double gravity_;
  // Blocks of fluid particles and their partial sums: pairs are visited once and both particles
  // collect their share, in the buffers of the block of particle i (any thread may run a block).
  void plan_blocks(std::int32_t nf, const CellList& fluid_cells, std::int32_t nw, const CellList& wall_cells) const;
  mutable std::vector<Window> blocks_, fluid_windows_, wall_windows_;
  ThreadTeam* team_;
  mutable BlockClaims claims_;  // which thread runs which block, own share first
  struct Maxima {
    double accel2 = 0, mu = 0, c = 0;
  };
  mutable PerThread<Maxima> thread_maxima_;
  mutable BlockPartials fluid_partials_, wall_partials_;
  mutable FloatBlockPartials fluid_partials_single_;  // single precision: the fluid's partial sums,
  mutable PairMirror fluid_mirror_;                   // and the float copies its pairs read
  template <class Real>
  BasicBlockPartials<Real>& fluid_partials() const {
    if constexpr (std::is_same_v<Real, float>) return fluid_partials_single_;
    else return fluid_partials_;
  }
  mutable std::vector<double> block_wall_power_;
  mutable Field wall_ax_, wall_ay_, wall_drho_, wall_az_;  // per fluid particle: what the walls give it (sum_wall_pairs; az in 3D)
  mutable Field shepard_volume_;  // m / rho of every fluid particle, for the Shepard filter's sums
  mutable Field motion_vx_, motion_vy_;  // modified walls: their own velocity while the pair terms see the fluid's
};

}  // namespace dambreak
