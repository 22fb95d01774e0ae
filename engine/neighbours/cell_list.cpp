#include "engine/neighbours/cell_list.hpp"
#include "engine/parallel/threads.hpp"

#include <algorithm>

namespace dambreak {

void CellList::rebuild(ParticleStore& store, std::span<Field* const> stale) {
  const auto n = static_cast<std::int32_t>(store.size());
  key_.resize(static_cast<std::size_t>(n));
  // The keys in parallel (the floor and clamp of every position); counting and placing, a few
  // integer operations a particle, stay serial.
  int unsorted = 0, key_min = grid_.cell_count(), key_max = -1;
#pragma omp parallel reduction(+ : unsorted) reduction(min : key_min) reduction(max : key_max) if (n >= kParallelMin)
  {
#pragma omp for schedule(static)
    for (std::int32_t i = 0; i < n; ++i) {
      key_[i] = grid_.cell(store.x[i], store.y[i]);
      key_min = std::min(key_min, key_[i]), key_max = std::max(key_max, key_[i]);
    }
#pragma omp for schedule(static)
    for (std::int32_t i = 1; i < n; ++i) unsorted += key_[i] < key_[i - 1];
  }
  row_lo_ = n > 0 ? key_min / grid_.nx : 0, row_hi_ = n > 0 ? key_max / grid_.nx : -1;
  const std::int32_t base = row_lo_ * grid_.nx;  // the first cell indexed
  const auto cells = static_cast<std::size_t>((row_hi_ - row_lo_ + 1) * grid_.nx);
  start_.assign(cells + 1, 0);  // allocates only when the particles span more rows than ever before
  for (std::int32_t i = 0; i < n; ++i) ++start_[key_[i] - base + 1];
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  if (sparse_) mark_reachable();
  if (unsorted == 0) return;  // already in cell order: nothing to move
  order_.resize(static_cast<std::size_t>(n));
  sorted_key_.resize(static_cast<std::size_t>(n));
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::int32_t i = 0; i < n; ++i) {  // stable counting sort; the keys placed with their particles
    const std::int32_t k = fill_[key_[i] - base]++;
    order_[k] = i, sorted_key_[k] = key_[i];
  }
  key_.swap(sorted_key_);
  store.permute(order_, stale);
}

void CellList::mark_reachable() {
  // From column c, a search reaches columns column(x -+ radius): c -+ kColumnsPerRadius, one more
  // for the rounding of x -+ radius; and rows one up and down. Marked from each particle's cell
  // outwards: a few dozen bytes a particle, where walking the grid's cells (49k in the paper's
  // tank) would cost every rebuild of a moving wall (a lifted gate) more than it saves.
  constexpr int kReach = CellGrid::kColumnsPerRadius + 1;
  const int nx = grid_.nx, ny = grid_.ny;
  reachable_.assign(static_cast<std::size_t>(grid_.cell_count()), 0);
  for (const std::int32_t key : key_) {
    const int r = key / nx, c = key % nx;
    const int c_lo = std::max(c - kReach, 0), c_hi = std::min(c + kReach, nx - 1);
    for (int rr = std::max(r - 1, 0); rr <= std::min(r + 1, ny - 1); ++rr)
      std::fill(reachable_.begin() + rr * nx + c_lo, reachable_.begin() + rr * nx + c_hi + 1, std::uint8_t{1});
  }
}

}  // namespace dambreak
