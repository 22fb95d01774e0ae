#pragma once
// Uniform grid of cells: rows as tall as the search radius (the kernel support 2h), so every
// neighbour of a particle lies in its own row or the rows just above and below, and columns a
// quarter of that wide, so the part of a row that the radius reaches from a particle (the chord
// of its circle across the row) ends within a quarter radius of the circle. Particles outside
// the grid are clamped into the border cells: they are still found, at the cost of a few more
// distance checks. In 3D the grid has layers along z as thick as the rows are tall, and a "row"
// is one row of one layer (rows numbered layer by layer): so the cells of a row are still one
// contiguous stretch of the cell order, and a neighbour lies in one of the 3 x 3 rows around.
#include <algorithm>
#include <cmath>

namespace dambreak {

struct CellGrid {
  static constexpr int kColumnsPerRadius = 4;
  double x0 = 0, y0 = 0;  // lower-left corner [m]
  double z0 = 0;          // and its z (3D)
  double size = 1;        // row height: the search radius [m]
  double width = 0.25;    // column width [m]
  int nx = 1, ny = 1;     // cells along x and y
  int nz = 1;             // layers along z: 1 in 2D
  double inv_size = 1, inv_width = 4;  // multiplied, not divided: a few of these per particle and range
  bool operator==(const CellGrid&) const = default;

  static CellGrid covering(double xmin, double ymin, double xmax, double ymax, double radius) {
    CellGrid g;
    g.x0 = xmin, g.y0 = ymin, g.size = radius, g.width = radius / kColumnsPerRadius;
    g.inv_size = 1.0 / g.size, g.inv_width = 1.0 / g.width;
    g.nx = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / g.width)));
    g.ny = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / radius)));
    return g;
  }
  // The same over a box, with layers along z.
  static CellGrid covering(double xmin, double ymin, double zmin, double xmax, double ymax, double zmax, double radius) {
    CellGrid g = covering(xmin, ymin, xmax, ymax, radius);
    g.z0 = zmin, g.nz = std::max(1, static_cast<int>(std::ceil((zmax - zmin) / radius)));
    return g;
  }
  int column(double x) const { return index((x - x0) * inv_width, nx); }
  int row(double y) const { return index((y - y0) * inv_size, ny); }
  int layer(double z) const { return index((z - z0) * inv_size, nz); }
  int row(double y, double z) const { return layer(z) * ny + row(y); }  // a row of a layer (3D)
  int cell(double x, double y) const { return row(y) * nx + column(x); }
  int cell(double x, double y, double z) const { return row(y, z) * nx + column(x); }
  int rows() const { return ny * nz; }
  int cell_count() const { return nx * ny * nz; }
  // Half the chord that the circle of the search radius around height y cuts across row r (its
  // reach along x there); negative when the circle misses the row. A hair wider than exact, so
  // that rounding never drops a neighbour on the edge.
  // The border rows reach out to infinity: particles beyond the grid are clamped into them.
  double reach(int r, double y) const {
    const double gap = gap_to(r, ny, y0, y);
    return gap >= size ? -1.0 : std::sqrt(size * size - gap * gap) + 1e-9 * size;
  }
  // In 3D, across row r of a layer (r = layer ny + row): the sphere's chord there.
  double reach(int r, double y, double z) const {
    const double gy = gap_to(r % ny, ny, y0, y), gz = gap_to(r / ny, nz, z0, z), gap2 = gy * gy + gz * gz;
    return gap2 >= size * size ? -1.0 : std::sqrt(size * size - gap2) + 1e-9 * size;
  }

 private:
  // How far t lies outside slab k of n (each `size` thick from t0); the border slabs reach to infinity.
  double gap_to(int k, int n, double t0, double t) const {
    const double bottom = k > 0 ? t0 + k * size : -HUGE_VAL, top = k + 1 < n ? t0 + (k + 1) * size : HUGE_VAL;
    return std::max({0.0, bottom - t, t - top});
  }
  // floor(t) clamped to [0, n - 1]; a NaN position (a run about to be stopped) goes to 0 (std::min
  // keeps its first argument when a comparison fails, std::max here its 0). A min, a max and a
  // truncation: no compare-and-select chains in the range walks, which compute a few per particle.
  static int index(double t, int n) { return static_cast<int>(std::max(0.0, std::min(t, static_cast<double>(n - 1)))); }
};

}  // namespace dambreak
