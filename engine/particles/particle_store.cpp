#include "engine/particles/particle_store.hpp"

#include <algorithm>
#include <utility>

#include "engine/parallel/threads.hpp"

namespace dambreak {

namespace {
template <class F>
void for_each_field(ParticleStore& s, F&& f) {
  for (Field* a : {&s.x, &s.y, &s.vx, &s.vy, &s.rho, &s.p, &s.c, &s.p_rho2, &s.volume, &s.mass, &s.ax, &s.ay, &s.drho,
                   &s.nx, &s.ny})
    f(*a);
  for (Field& a : s.extra) f(a);
}

// permute() moves only the particles that change place when they are fewer than 1 in this many.
constexpr std::size_t kSparsePermuteFraction = 4;

// a[moved[m]] = a[order[moved[m]]] for every m, in place: all gathered into buffer first.
template <class Array, class Buffer>
void move_in_place(Array& a, Buffer& buffer, const std::vector<std::int32_t>& moved, const std::vector<std::int32_t>& order) {
  for (std::size_t m = 0; m < moved.size(); ++m) buffer[m] = a[order[static_cast<std::size_t>(moved[m])]];
  for (std::size_t m = 0; m < moved.size(); ++m) a[moved[m]] = buffer[m];
}
}  // namespace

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
    for (Field& a : extra) a[i] = 0;
    id[k] = static_cast<std::int32_t>(k);
  }
}

std::size_t ParticleStore::add_field() {
  extra.emplace_back(Field::Zero(static_cast<Eigen::Index>(size())));
  return extra.size() - 1;
}

void ParticleStore::permute(const std::vector<std::int32_t>& order, std::span<Field* const> stale) {
  const auto n = static_cast<Eigen::Index>(order.size());
  std::vector<Field*>& fields = permuted_fields_;  // kept: no allocation in the time step
  fields.clear();
  for_each_field(*this, [&](Field& a) {
    if (std::find(stale.begin(), stale.end(), &a) == stale.end()) fields.push_back(&a);
  });
  // From one evaluation to the next most particles keep their place: when few move, only they
  // are moved, in place (a gather into a short buffer, then a scatter).
  moved_.clear();
  for (std::int32_t k = 0; k < static_cast<std::int32_t>(n); ++k)
    if (order[static_cast<std::size_t>(k)] != k) moved_.push_back(k);
  const bool sparse = moved_.size() * kSparsePermuteFraction < order.size();
  scratch_.resize(static_cast<std::size_t>(max_threads()));
  const auto count = static_cast<std::int64_t>(fields.size());
  // One field per thread at a time: each thread gathers into its own scratch array and swaps it
  // in (a pointer swap) or scatters it back, so the fields move in parallel with no copy back.
#pragma omp parallel for schedule(static) if (n >= kParallelMin)
  for (std::int64_t f = 0; f < count; ++f) {
    Field& scratch = scratch_[static_cast<std::size_t>(thread_index())];
    if (scratch.size() != n) scratch.resize(n);
    Field& a = *fields[static_cast<std::size_t>(f)];
    if (sparse) {
      move_in_place(a, scratch, moved_, order);
      continue;
    }
    for (Eigen::Index k = 0; k < n; ++k) scratch[k] = a[order[k]];
    a.swap(scratch);
  }
  scratch_id_.resize(order.size());
  if (sparse) return move_in_place(id, scratch_id_, moved_, order);
  for (std::size_t k = 0; k < order.size(); ++k) scratch_id_[k] = id[order[k]];
  id.swap(scratch_id_);
}

}  // namespace dambreak
