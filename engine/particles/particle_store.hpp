#pragma once
// One set of particles in two or three dimensions, one array per field (structure of arrays).
// y is vertical in both (gravity along -y); a 3D store adds z, the tank's width, whose fields
// (z, vz, az, nz) hold no elements in a 2D store, which therefore costs and moves what it did.
// A simulation holds two: the fluid and the walls. Integrators may add fields of their own
// (saved states, previous rates) with add_field(); permute() keeps every field in step
// when the neighbour search re-sorts particles into cell order.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/parallel/thread_team.hpp"
#include "engine/particles/moved_runs.hpp"

namespace dambreak {

using Field = Eigen::ArrayXd;

struct NewParticle {  // a particle to create, at rest unless given a velocity
  double x, y, rho, mass;
  double vx = 0, vy = 0, nx = 0, ny = 0;
  double z = 0, vz = 0, nz = 0;  // read only into a 3D store
};

struct ParticleStore {
  Field x, y;        // position [m]
  Field vx, vy;      // velocity [m/s]
  Field rho;         // density [kg/m^3]
  Field p;           // pressure [Pa], from the equation of state
  Field c;           // local sound speed [m/s]
  Field p_rho2;      // p / rho^2 and
  Field volume;      // m / rho, derived with p (per-particle factors of the pair sums)
  Field mass;        // [kg] (per metre of width in 2D)
  Field ax, ay;      // acceleration [m/s^2]
  Field drho;        // density rate [kg/m^3/s]
  Field nx, ny;      // walls: repulsive, the unit outward normal; modified dynamic, the vector to
                     // the nearest point of the wall face (the ghost node lies twice as far); else zero
  Field z, vz, az, nz;  // the third axis: sized in a 3D store only
  std::vector<std::int32_t> id;  // index at creation: stable across re-sorting
  std::vector<Field> extra;      // integrator-owned fields

  ParticleStore() : ParticleStore(2) {}
  explicit ParticleStore(int dimension);
  int dimension() const { return dimension_; }
  bool three_d() const { return dimension_ == 3; }
  std::size_t size() const { return id.size(); }
  void resize(std::size_t n);
  // Appends one particle at rest; returns its index. Grows every array by one: for a few
  // particles (tests); scenes are made with assign().
  std::size_t add(double px, double py, double density, double particle_mass);
  // Replaces the contents with these particles (ids 0..n-1), sizing every array once.
  void assign(const std::vector<NewParticle>& particles);
  // Adds an integrator-owned field of the current size; returns its index into extra.
  std::size_t add_field();
  // Reorders every field so that new index k holds old index order[k]; the fields in `stale`,
  // which the caller recomputes before it reads them, are left as they are. The fields are
  // shared out among the team's threads (all on this one without a team).
  void permute(const std::vector<std::int32_t>& order, std::span<Field* const> stale = {}, ThreadTeam* team = nullptr);
  // The same reordering given as the runs of particles that change place (the others keep theirs).
  // The first `in_order` runs keep their particles' order among themselves (to and from both
  // increase along them: the particles that kept their cell in a re-sort), so they may be moved in
  // place; the others, any order (the particles that changed cell), go through a buffer.
  void move_runs(std::span<const MovedRun> runs, std::span<Field* const> stale = {}, ThreadTeam* team = nullptr,
                 std::size_t in_order = 0);
  // Keeps only the particles `kept` (old indices, increasing), in their order, in every field and
  // id, and drops the others (water leaving the run). Ids are not renumbered: they stay unique.
  void keep(std::span<const std::int32_t> kept);
  // The fields a re-sort of the fluid before a rate evaluation need not move: those the evaluation
  // writes before it reads them (the equation of state's p, c, p/rho^2, volume and the rates a,
  // drho) and the wall normals (nx, ny), zero in a fluid store and read only from the walls'.
  std::array<Field*, 11> fluid_resort_stale() { return {&p, &c, &p_rho2, &volume, &ax, &ay, &drho, &nx, &ny, &az, &nz}; }

 private:
  int dimension_;
  const std::vector<Field*>& moved_fields(std::span<Field* const> stale);  // every field not in `stale`
  std::vector<Field> scratch_;          // one per thread (permute)
  std::vector<Field*> permuted_fields_;  // permute's list of the fields
  std::vector<std::int32_t> scratch_id_;
  std::vector<MovedRun> runs_;  // the particles that change place (permute)
  std::vector<std::vector<double>> run_buffers_;  // one per thread (move_runs)
};

}  // namespace dambreak
