#include "engine/particles/particle_store.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "engine/parallel/threads.hpp"

namespace dambreak {

namespace {
template <class F>
void for_each_field(ParticleStore& s, F&& f) {
  for (Field* a : {&s.x, &s.y, &s.vx, &s.vy, &s.rho, &s.p, &s.c, &s.p_rho2, &s.volume, &s.mass, &s.ax, &s.ay, &s.drho,
                   &s.nx, &s.ny})
    f(*a);
  if (s.three_d())
    for (Field* a : {&s.z, &s.vz, &s.az, &s.nz}) f(*a);
  for (Field& a : s.extra) f(a);
}

// permute() moves the particles run by run (moved_runs.hpp) while there are fewer runs than one
// per this many particles (measured on the paper case: about 2,000 of 8,000 particles move in
// about 40 runs); else it gathers every particle.
constexpr std::size_t kParticlesPerRun = 32;
}  // namespace

ParticleStore::ParticleStore(int dimension) : dimension_(dimension) {
  if (dimension != 2 && dimension != 3) throw std::invalid_argument("a particle store has 2 or 3 dimensions, not " + std::to_string(dimension));
}

void ParticleStore::resize(std::size_t n) {
  for_each_field(*this, [n](Field& a) { a.conservativeResize(static_cast<Eigen::Index>(n)); });
  id.resize(n);
}

std::size_t ParticleStore::add(double px, double py, double density, double particle_mass) {
  const std::size_t k = size();
  resize(k + 1);
  const auto i = static_cast<Eigen::Index>(k);
  x[i] = px, y[i] = py, vx[i] = 0, vy[i] = 0, rho[i] = density, p[i] = 0, c[i] = 0, p_rho2[i] = 0, volume[i] = particle_mass / density;
  mass[i] = particle_mass, ax[i] = 0, ay[i] = 0, drho[i] = 0, nx[i] = 0, ny[i] = 0;
  if (three_d()) z[i] = 0, vz[i] = 0, az[i] = 0, nz[i] = 0;
  for (Field& a : extra) a[i] = 0;
  id[k] = static_cast<std::int32_t>(k);
  return k;
}

void ParticleStore::assign(const std::vector<NewParticle>& ps) {
  resize(0);
  resize(ps.size());
  for (std::size_t k = 0; k < ps.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const NewParticle& q = ps[k];
    x[i] = q.x, y[i] = q.y, vx[i] = q.vx, vy[i] = q.vy, rho[i] = q.rho, p[i] = 0, c[i] = 0, p_rho2[i] = 0;
    volume[i] = q.mass / q.rho, mass[i] = q.mass, ax[i] = 0, ay[i] = 0, drho[i] = 0, nx[i] = q.nx, ny[i] = q.ny;
    if (three_d()) z[i] = q.z, vz[i] = q.vz, az[i] = 0, nz[i] = q.nz;
    for (Field& a : extra) a[i] = 0;
    id[k] = static_cast<std::int32_t>(k);
  }
}

std::size_t ParticleStore::add_field() {
  extra.emplace_back(Field::Zero(static_cast<Eigen::Index>(size())));
  return extra.size() - 1;
}

void ParticleStore::keep(std::span<const std::int32_t> kept) {
  // Increasing indices: each value moves down or stays, so one forward pass compacts in place.
  auto compact = [&](auto& a) {
    for (std::size_t k = 0; k < kept.size(); ++k) a[static_cast<Eigen::Index>(k)] = a[static_cast<Eigen::Index>(kept[k])];
  };
  for_each_field(*this, compact);
  for (std::size_t k = 0; k < kept.size(); ++k) id[k] = id[static_cast<std::size_t>(kept[k])];
  resize(kept.size());
}

const std::vector<Field*>& ParticleStore::moved_fields(std::span<Field* const> stale) {
  std::vector<Field*>& fields = permuted_fields_;  // kept: no allocation in the time step
  fields.clear();
  for_each_field(*this, [&](Field& a) {
    if (std::find(stale.begin(), stale.end(), &a) == stale.end()) fields.push_back(&a);
  });
  return fields;
}

void ParticleStore::permute(const std::vector<std::int32_t>& order, std::span<Field* const> stale, ThreadTeam* team) {
  const auto n = static_cast<Eigen::Index>(order.size());
  // From one evaluation to the next most particles keep their place, and those that move do so
  // in runs: new indices [k, k + length) holding old ones [k + d, k + d + length). The search
  // stops once there are too many runs to move them one by one.
  runs_.clear();
  bool by_runs = true;
  for (std::int32_t k = 0; k < static_cast<std::int32_t>(n); ++k) {
    const std::int32_t from = order[static_cast<std::size_t>(k)];
    if (from == k) continue;
    if (!runs_.empty() && runs_.back().to + runs_.back().length == k && runs_.back().from + runs_.back().length == from) {
      ++runs_.back().length;
      continue;
    }
    runs_.push_back({k, from, 1});
    if (runs_.size() * kParticlesPerRun >= order.size()) {
      by_runs = false;
      break;
    }
  }
  if (by_runs) return move_runs(runs_, stale, team);
  const std::vector<Field*>& fields = moved_fields(stale);
  const auto threads = static_cast<std::size_t>(team_size(team));
  if (scratch_.size() < threads) scratch_.resize(threads);  // grows only: no allocation a step
  // One field per thread at a time: each thread gathers into its own scratch array and swaps it
  // in (a pointer swap), so the fields move in parallel.
  parallel_region(team, n >= kParallelMin, [&](const TeamMember& member) {
    Field& scratch = scratch_[static_cast<std::size_t>(member.index())];
    if (scratch.size() != n) scratch.resize(n);
    const Stretch own = own_stretch(static_cast<std::int64_t>(fields.size()), member);
    for (std::int64_t f = own.begin; f < own.end; ++f) {
      Field& a = *fields[static_cast<std::size_t>(f)];
      for (Eigen::Index k = 0; k < n; ++k) scratch[k] = a[order[static_cast<std::size_t>(k)]];
      a.swap(scratch);
    }
  });
  scratch_id_.resize(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) scratch_id_[k] = id[static_cast<std::size_t>(order[k])];
  id.swap(scratch_id_);
}

void ParticleStore::move_runs(std::span<const MovedRun> runs, std::span<Field* const> stale, ThreadTeam* team, std::size_t in_order) {
  const std::vector<Field*>& fields = moved_fields(stale);
  const auto threads = static_cast<std::size_t>(team_size(team));
  if (run_buffers_.size() < threads) run_buffers_.resize(threads);
  const auto n = static_cast<std::int64_t>(size());
  // Each thread moves, in every field, the parts of the runs that land in its own stretch, so
  // that the passes after the re-sort find their stretch in their own core's cache (whole fields
  // a thread, half of every field was the other core's after each re-sort: the predictor's
  // thread-time doubled on two threads).
  parallel_region(team, n >= kParallelMin, [&](const TeamMember& member) {
    const Stretch own = own_stretch(n, member);
    std::vector<double>& buffer = run_buffers_[static_cast<std::size_t>(member.index())];
    // f(to, from, length) for the part of each run k in [first, last) that lands in this stretch.
    auto for_each_part = [&](std::size_t first, std::size_t last, auto&& f) {
      for (std::size_t k = first; k < last; ++k) {
        const MovedRun& r = runs[k];
        const std::int64_t lo = std::max<std::int64_t>(r.to, own.begin), hi = std::min<std::int64_t>(r.to + r.length, own.end);
        if (lo < hi) f(lo, r.from + (lo - r.to), hi - lo);
      }
    };
    // A part is moved in place when its run keeps its order and its source lies in this stretch
    // (no other thread writes there); the rest are read into the buffer before any thread writes.
    auto in_place = [&](std::size_t k, std::int64_t from, std::int64_t len) { return k < in_order && from >= own.begin && from + len <= own.end; };
    auto for_each_buffered = [&](auto&& f) {
      for (std::size_t k = 0; k < runs.size(); ++k)
        for_each_part(k, k + 1, [&](std::int64_t to, std::int64_t from, std::int64_t len) {
          if (!in_place(k, from, len)) f(to, from, len);
        });
    };
    std::size_t length = 0;
    for_each_buffered([&](std::int64_t, std::int64_t, std::int64_t len) { length += static_cast<std::size_t>(len); });
    if (buffer.size() < length * fields.size()) buffer.resize(length * fields.size());
    double* at = buffer.data();
    for (Field* a : fields)
      for_each_buffered([&](std::int64_t, std::int64_t from, std::int64_t len) { at = std::copy_n(a->data() + from, len, at); });
    member.barrier();
    // In place, in an order that reads every source before it is overwritten: the runs in order
    // keep the particles' order, so a run shifted down writes only below its own source and above
    // the sources of the runs before it shifted down (moved already) or up (whose sources end
    // below its destination), and likewise upwards; the sources of the particles that changed
    // cell are in the buffer. So runs shifted down go first, lowest first, then those shifted up,
    // highest first, each one copied in its own direction.
    for (Field* a : fields) {
      double* v = a->data();
      for (std::size_t k = 0; k < in_order; ++k)
        for_each_part(k, k + 1, [&](std::int64_t to, std::int64_t from, std::int64_t len) {
          if (to < from && in_place(k, from, len)) std::copy(v + from, v + from + len, v + to);
        });
      for (std::size_t k = in_order; k-- > 0;)
        for_each_part(k, k + 1, [&](std::int64_t to, std::int64_t from, std::int64_t len) {
          if (to > from && in_place(k, from, len)) std::copy_backward(v + from, v + from + len, v + to + len);
        });
    }
    at = buffer.data();
    for (Field* a : fields)
      for_each_buffered([&](std::int64_t to, std::int64_t, std::int64_t len) { std::copy_n(at, len, a->data() + to), at += len; });
  });
  scratch_id_.resize(size());
  dambreak::move_runs(id.data(), scratch_id_.data(), runs);
}

}  // namespace dambreak
