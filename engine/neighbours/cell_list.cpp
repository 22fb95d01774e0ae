#include "engine/neighbours/cell_list.hpp"
#include "engine/parallel/threads.hpp"
#include "engine/parallel/vector_dispatch.hpp"

#include <algorithm>

namespace dambreak {

namespace {
// The keys are found this many particles at a time (a vectorised loop), a chunk whose keys all
// stayed skipped at once when listing the particles that changed cell.
constexpr std::int32_t kKeyChunk = 64;
// With more than one particle in this many changing cell, the store is counting-sorted anew: the
// two cost the same near 1 in 45 (measured on 8,000 particles with 9 extra fields, one thread:
// docs/performance.md).
constexpr std::size_t kParticlesPerMover = 48;

// key[i] = the cell of (x[i], y[i]) for i in [lo, hi), their range into [key_min, key_max]; returns
// how many differ from old[i] (none without old keys). The grid by value and the arrays restrict:
// a vectorised loop that does not reload the grid after each store.
// In 3D (z not null) the cells of (x[i], y[i], z[i]).
template <int D>
DAMBREAK_VECTOR_CLONES int cell_keys(const CellGrid grid, const double* __restrict x, const double* __restrict y,
                                     const double* __restrict z, const std::int32_t* __restrict old, std::int32_t* __restrict key,
                                     std::int64_t lo, std::int64_t hi, int& key_min, int& key_max) {
  auto cell = [&](std::int64_t i) __attribute__((always_inline)) {
    if constexpr (D == 3) return grid.cell(x[i], y[i], z[i]);
    else return grid.cell(x[i], y[i]);
  };
  int changed = 0, k_min = key_min, k_max = key_max;
  if (old == nullptr) {
#pragma omp simd reduction(min : k_min) reduction(max : k_max)
    for (std::int64_t i = lo; i < hi; ++i) key[i] = cell(i), k_min = std::min(k_min, key[i]), k_max = std::max(k_max, key[i]);
  } else {
#pragma omp simd reduction(+ : changed) reduction(min : k_min) reduction(max : k_max)
    for (std::int64_t i = lo; i < hi; ++i) {
      const int k = cell(i);
      key[i] = k, k_min = std::min(k_min, k), k_max = std::max(k_max, k), changed += k != old[i];
    }
  }
  key_min = k_min, key_max = k_max;
  return changed;
}
}  // namespace

void CellList::rebuild(ParticleStore& store, std::span<Field* const> stale, ThreadTeam* team) {
  const auto n = static_cast<std::int32_t>(store.size());
  // key_ is sorted and start_ indexes it after every rebuild, so with as many particles as at the
  // last one only those whose cell changed need placing, whatever moved the store since.
  const bool merge = n > 0 && key_.size() == static_cast<std::size_t>(n);
  next_key_.resize(static_cast<std::size_t>(n));
  const auto threads = static_cast<std::size_t>(team_size(team));
  if (movers_by_thread_.size() < threads) movers_by_thread_.resize(threads);  // grows only: no allocation a step
  // A thread that runs no stretch (a pass too small for the team) leaves the empty range.
  key_ranges_.reset(team, KeyRange{grid_.cell_count(), -1});
  for (std::vector<std::int32_t>& movers : movers_by_thread_) movers.clear();
  const std::int32_t* const old_key = merge ? key_.data() : nullptr;
  // The keys in parallel (the floor and clamp of every position), and the particles whose cell
  // changed, each thread's listed in index order.
  parallel_region(team, n >= kParallelMin, [&](const TeamMember& member) {
    const Stretch own = own_stretch(n, member);
    std::vector<std::int32_t>& movers = movers_by_thread_[static_cast<std::size_t>(member.index())];
    KeyRange keys{grid_.cell_count(), -1};
    for (std::int64_t lo = own.begin; lo < own.end; lo += kKeyChunk) {
      const std::int64_t hi = std::min(lo + kKeyChunk, own.end);
      const int changed = store.three_d()
                              ? cell_keys<3>(grid_, store.x.data(), store.y.data(), store.z.data(), old_key, next_key_.data(), lo, hi, keys.min, keys.max)
                              : cell_keys<2>(grid_, store.x.data(), store.y.data(), nullptr, old_key, next_key_.data(), lo, hi, keys.min, keys.max);
      if (changed == 0) continue;
      for (std::int64_t i = lo; i < hi; ++i)
        if (next_key_[i] != old_key[i]) movers.push_back(static_cast<std::int32_t>(i));
    }
    key_ranges_[member] = keys;
  });
  const auto [key_min, key_max] = key_ranges_.fold(KeyRange{grid_.cell_count(), -1}, [](KeyRange a, KeyRange b) {
    return KeyRange{std::min(a.min, b.min), std::max(a.max, b.max)};
  });
  if (!merge) return counting_sort(store, stale, key_min, key_max, team);
  movers_.clear();
  for (const std::vector<std::int32_t>& movers : movers_by_thread_) movers_.insert(movers_.end(), movers.begin(), movers.end());
  if (movers_.empty()) return;  // every particle kept its cell: nothing moves, and the index holds
  if (movers_.size() * kParticlesPerMover > static_cast<std::size_t>(n)) return counting_sort(store, stale, key_min, key_max, team);
  resort_movers(store, stale, key_min, key_max, team);
}

void CellList::set_rows(int key_min, int key_max, std::int32_t n) {
  row_lo_ = n > 0 ? key_min / grid_.nx : 0, row_hi_ = n > 0 ? key_max / grid_.nx : -1;
}

void CellList::counting_sort(ParticleStore& store, std::span<Field* const> stale, int key_min, int key_max, ThreadTeam* team) {
  const auto n = static_cast<std::int32_t>(store.size());
  key_.swap(next_key_);
  set_rows(key_min, key_max, n);
  const std::int32_t base = row_lo_ * grid_.nx;  // the first cell indexed
  const auto cells = static_cast<std::size_t>((row_hi_ - row_lo_ + 1) * grid_.nx);
  start_.assign(cells + 1, 0);  // allocates only when the particles span more rows than ever before
  for (std::int32_t i = 0; i < n; ++i) ++start_[key_[i] - base + 1];
  for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
  if (sparse_) mark_reachable();
  int unsorted = 0;
  for (std::int32_t i = 1; i < n; ++i) unsorted += key_[i] < key_[i - 1];
  if (unsorted == 0) return;  // already in cell order: nothing to move
  order_.resize(static_cast<std::size_t>(n));
  next_key_.resize(static_cast<std::size_t>(n));
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::int32_t i = 0; i < n; ++i) {  // stable counting sort; the keys placed with their particles
    const std::int32_t k = fill_[key_[i] - base]++;
    order_[k] = i, next_key_[k] = key_[i];
  }
  key_.swap(next_key_);
  store.permute(order_, stale, team);
}

// The particles that kept their cell keep their order; each one's rank r among them is its place
// less the movers stored before it, before and after. The movers (movers_, by old index) leave
// and arrive (arrivals_, by new cell, ties by index: the stable sort's order), each arrival before
// the particles that kept their cell and sort after it by (cell, index). So between the ranks where
// a mover left or arrived, the particles that kept their cell shift alike: runs, found in
// O(movers log n), of the ~48 of the paper case's 8,000 particles that change cell an evaluation.
void CellList::resort_movers(ParticleStore& store, std::span<Field* const> stale, int key_min, int key_max, ThreadTeam* team) {
  const auto n = static_cast<std::int32_t>(store.size());
  const auto movers = static_cast<std::int32_t>(movers_.size());
  arrivals_ = movers_;
  std::sort(arrivals_.begin(), arrivals_.end(), [&](std::int32_t a, std::int32_t b) {
    return next_key_[a] != next_key_[b] ? next_key_[a] < next_key_[b] : a < b;
  });
  // An arrival's rank: the old places before it (those of the cells below its new one and of that
  // cell's particles stored before it, as key_ is sorted by (cell, index) too, found from the old
  // index) less the movers among them.
  arrival_rank_.resize(arrivals_.size());
  for (std::size_t m = 0; m < arrivals_.size(); ++m) {
    const std::int32_t a = arrivals_[m], cell = next_key_[a];
    const std::int32_t before = std::clamp(a, stored_before(cell, n), stored_before(cell + 1, n));
    arrival_rank_[m] = before - static_cast<std::int32_t>(std::lower_bound(movers_.begin(), movers_.end(), before) - movers_.begin());
  }
  // Departure d stood before the ranks >= movers_[d] - d; the rank r's old place is r plus the
  // departures before it, its new one r plus the arrivals before it.
  auto departure_rank = [&](std::int32_t d) { return movers_[d] - d; };
  runs_.clear();
  const std::int32_t kept = n - movers;
  for (std::int32_t r = 0, d = 0, m = 0; r < kept;) {
    while (d < movers && departure_rank(d) <= r) ++d;
    while (m < movers && arrival_rank_[m] <= r) ++m;
    const std::int32_t next = std::min({kept, d < movers ? departure_rank(d) : kept, m < movers ? arrival_rank_[m] : kept});
    if (d != m) runs_.push_back({r + m, r + d, next - r});
    r = next;
  }
  for (std::int32_t m = 0; m < movers; ++m) runs_.push_back({arrival_rank_[m] + m, arrivals_[m], 1});
  index_cells_after_moves(n, key_min, key_max);
  store.move_runs(runs_, stale, team, runs_.size() - static_cast<std::size_t>(movers));  // the kept particles' runs in order
  key_buffer_.resize(static_cast<std::size_t>(n));
  move_runs(next_key_.data(), key_buffer_.data(), std::span<const MovedRun>(runs_));
  key_.swap(next_key_);
  if (sparse_) mark_reachable();
}

std::int32_t CellList::stored_before(std::int32_t cell, std::int32_t n) const {
  const std::int32_t c = cell - row_lo_ * grid_.nx, cells = static_cast<std::int32_t>(start_.size()) - 1;
  return c <= 0 ? 0 : c >= cells ? n : start_[c];
}

// start_ anew from the old one: the particles before cell a are those that were, plus the
// arrivals in cells below a, less the departures from them; that difference changes only at the
// movers' cells, so where the rows indexed stay the same only the cells between a mover's old and
// new ones change.
void CellList::index_cells_after_moves(std::int32_t n, int key_min, int key_max) {
  const auto movers = static_cast<std::int32_t>(movers_.size());
  const std::int32_t old_base = row_lo_ * grid_.nx, old_cells = static_cast<std::int32_t>(start_.size()) - 1;
  set_rows(key_min, key_max, n);
  const std::int32_t base = row_lo_ * grid_.nx, cells = (row_hi_ - row_lo_ + 1) * grid_.nx;
  const bool in_place = base == old_base && cells == old_cells;
  if (!in_place) next_start_.resize(static_cast<std::size_t>(cells) + 1);
  std::vector<std::int32_t>& out = in_place ? start_ : next_start_;
  // out[a - base] = stored_before(a) + delta for the cells a in [a0, a1), zone by zone (below the
  // old rows, in them, above them) so that each loop vectorises.
  auto fill = [&](std::int32_t a0, std::int32_t a1, std::int32_t delta) {
    std::int32_t a = a0;
    for (; a < std::min(a1, old_base); ++a) out[a - base] = delta;
    for (const std::int32_t a_end = std::min(a1, old_base + old_cells); a < a_end; ++a) out[a - base] = start_[a - old_base] + delta;
    for (; a < a1; ++a) out[a - base] = n + delta;
  };
  // The departures' old cells and the arrivals' new ones, each in increasing order.
  auto departure_cell = [&](std::int32_t d) { return key_[movers_[d]]; };
  auto arrival_cell = [&](std::int32_t m) { return next_key_[arrivals_[m]]; };
  const std::int32_t end = base + cells + 1;
  for (std::int32_t a = base, d = 0, m = 0, delta = 0; a < end;) {
    while (d < movers && departure_cell(d) < a) ++d, --delta;
    while (m < movers && arrival_cell(m) < a) ++m, ++delta;
    const std::int32_t next = std::min({end, d < movers ? departure_cell(d) + 1 : end, m < movers ? arrival_cell(m) + 1 : end});
    if (!in_place || delta != 0) fill(a, next, delta);
    a = next;
  }
  if (!in_place) start_.swap(next_start_);
}

void CellList::mark_reachable() {
  // From column c, a search reaches columns column(x -+ radius): c -+ kColumnsPerRadius, one more
  // for the rounding of x -+ radius; and rows one up and down. Marked from each particle's cell
  // outwards: a few dozen bytes a particle, where walking the grid's cells (49k in the paper's
  // tank) would cost every rebuild of a moving wall (a lifted gate) more than it saves. In 3D the
  // rows one up and down in the layers one before and after too.
  constexpr int kReach = CellGrid::kColumnsPerRadius + 1;
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  reachable_.assign(static_cast<std::size_t>(grid_.cell_count()), 0);
  for (const std::int32_t key : key_) {
    const int r = key / nx, c = key % nx, ry = r % ny, rz = r / ny;
    const int c_lo = std::max(c - kReach, 0), c_hi = std::min(c + kReach, nx - 1);
    for (int lz = std::max(rz - 1, 0); lz <= std::min(rz + 1, nz - 1); ++lz)
      for (int ly = std::max(ry - 1, 0); ly <= std::min(ry + 1, ny - 1); ++ly) {
        const int rr = lz * ny + ly;
        std::fill(reachable_.begin() + rr * nx + c_lo, reachable_.begin() + rr * nx + c_hi + 1, std::uint8_t{1});
      }
  }
}

}  // namespace dambreak
