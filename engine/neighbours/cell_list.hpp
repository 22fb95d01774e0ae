#pragma once
// Cell-linked list kept as particle order: the store is counting-sorted by cell (row-major), so
// the three cells of one grid row around a particle are one contiguous index range. That turns
// the neighbour loop into three tight loops over contiguous arrays.
#include <cstdint>
#include <vector>

#include "engine/neighbours/cell_grid.hpp"
#include "engine/particles/particle_store.hpp"

namespace dambreak {

struct IndexRange {
  std::int32_t begin, end;
};

class CellList {
 public:
  explicit CellList(CellGrid grid = {}) : grid_(grid) {}

  // Sorts the store into cell order (a stable counting sort) and indexes the cells.
  void rebuild(ParticleStore& store);
  const CellGrid& grid() const { return grid_; }

  // Calls f(IndexRange) for each of the (up to) three rows of cells around (x, y).
  template <class F>
  void for_each_neighbour_range(double x, double y, F&& f) const {
    const int cx = grid_.column(x), cy = grid_.row(y);
    const int c_lo = cx > 0 ? cx - 1 : 0, c_hi = cx + 1 < grid_.nx ? cx + 1 : cx;
    for (int r = cy - 1; r <= cy + 1; ++r) {
      if (r < 0 || r >= grid_.ny) continue;
      const int first = r * grid_.nx + c_lo, last = r * grid_.nx + c_hi;
      const IndexRange range{start_[first], start_[last + 1]};
      if (range.begin < range.end) f(range);
    }
  }

 private:
  CellGrid grid_;
  std::vector<std::int32_t> start_;  // start_[c] = first particle of cell c; start_[cells] = n
  std::vector<std::int32_t> key_, order_, fill_;
};

}  // namespace dambreak
