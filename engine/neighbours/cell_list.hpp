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
  std::int32_t cell_of(std::int32_t i) const { return key_[static_cast<std::size_t>(i)]; }  // after rebuild()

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

  // Half stencil for pair-once loops: calls f(IndexRange) over the particles j > i of the 3x3
  // block around particle i (of this list): the rest of i's row of cells, then the row above.
  // Every pair closer than a cell side is then visited exactly once.
  template <class F>
  void for_each_forward_range(std::int32_t i, F&& f) const {
    const int cell = key_[static_cast<std::size_t>(i)];
    const int cx = cell % grid_.nx, cy = cell / grid_.nx;
    const int c_lo = cx > 0 ? cx - 1 : 0, c_hi = cx + 1 < grid_.nx ? cx + 1 : cx;
    const std::int32_t row_end = start_[cy * grid_.nx + c_hi + 1];
    if (i + 1 < row_end) f(IndexRange{i + 1, row_end});
    if (cy + 1 < grid_.ny) {
      const IndexRange above{start_[(cy + 1) * grid_.nx + c_lo], start_[(cy + 1) * grid_.nx + c_hi + 1]};
      if (above.begin < above.end) f(above);
    }
  }

 private:
  CellGrid grid_;
  std::vector<std::int32_t> start_;  // start_[c] = first particle of cell c; start_[cells] = n
  std::vector<std::int32_t> key_, order_, fill_;
};

}  // namespace dambreak
