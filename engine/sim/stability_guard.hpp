#pragma once
// Stops a run that has gone wrong, with what, where and when: a non-finite value, a fluid
// particle through a wall or into an obstacle, a density outside the band around rho0, or a
// time step collapsing below its floor. Cheap: one pass over the fluid per step.
#include <limits>
#include <optional>
#include <string>

#include "engine/parallel/threads.hpp"
#include "engine/particles/particle_store.hpp"
#include "engine/scene/scene.hpp"

namespace dambreak {

class StabilityGuard {
 public:
  // Its checks run on the team's threads (on the caller's without a team).
  StabilityGuard(const CaseConfig& config, const Scene& scene, double dt_floor, ThreadTeam* team = nullptr);
  // The reason to stop, or nothing. Also tracks the worst density deviation seen.
  std::optional<std::string> check(const ParticleStore& fluid, double dt, double t, long step);
  // Energy the scheme created by itself: E(t) - W_walls(t) - E(0), as a fraction of E(0).
  std::optional<std::string> check_energy(double created_fraction, double t, long step) const;
  double max_density_deviation() const { return max_deviation_; }
  std::size_t particles_lost() const { return lost_; }

 private:
  struct Scan {  // what the particles [begin, end) hold; as constructed, what no particles hold
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    double rho_min = kInf, rho_max = -kInf, x_min = kInf, x_max = -kInf, y_min = kInf;
    double z_min = kInf, z_max = -kInf;  // 3D
    bool finite = true;  // every x, y, vx, vy and rho (and z, vz)
    long in_obstacle = 0;
    void merge(const Scan& o);
  };
  Scan scan(const ParticleStore& fluid, std::int64_t begin, std::int64_t end) const;
  void scan_third_axis(const ParticleStore& fluid, std::int64_t begin, std::int64_t end, Scan& scan) const;  // 3D stores
  std::string describe(const ParticleStore& fluid, Eigen::Index i, double t, long step) const;
  double rho0_, rho_lo_, rho_hi_, band_lo_, band_hi_, dt_floor_, energy_growth_;
  double x_lo_, x_hi_, y_lo_;   // containment: half a spacing beyond the wall faces
  double wall_top_;             // the tank's walls end here: above it the tank is open
  double z_lo_ = 0, z_hi_ = 0;  // and across the width (3D)
  std::vector<Box> obstacles_;  // obstacle solids shrunk by half a spacing
  std::vector<Box3> boxes_;     // 3D: likewise
  // A shaped scene's solids shrunk by half a spacing: the bed's pieces, each the line under which
  // lies solid, and the obstacles' outlines moved inwards, with their bounding boxes.
  struct BedPiece { double x0, x1, y0, slope; };
  struct Inset { Path outline; Box bounds; };
  std::vector<BedPiece> bed_;
  std::vector<Inset> insets_;
  long count_in_insets(const double* x, const double* y, std::int64_t begin, std::int64_t end) const;
  bool in_solid(double x, double y) const;  // in an obstacle or under the bed, past the half spacing
  bool out_or_inside(const ParticleStore& fluid, Eigen::Index i, bool& out) const;  // out of the tank, or in a solid
  double max_deviation_ = 0;
  std::size_t lost_ = 0;
  ThreadTeam* team_;
  PerThread<Scan> scans_;  // one a thread, merged after the pass
};

}  // namespace dambreak
