#pragma once
// Uniform grid of cells: rows as tall as the search radius (the kernel support 2h), so every
// neighbour of a particle lies in its own row or the rows just above and below, and columns a
// quarter of that wide, so the part of a row that the radius reaches from a particle (the chord
// of its circle across the row) ends within a quarter radius of the circle. Particles outside
// the grid are clamped into the border cells: they are still found, at the cost of a few more
// distance checks.
#include <algorithm>
#include <cmath>

namespace dambreak {

struct CellGrid {
  static constexpr int kColumnsPerRadius = 4;
  double x0 = 0, y0 = 0;  // lower-left corner [m]
  double size = 1;        // row height: the search radius [m]
  double width = 0.25;    // column width [m]
  int nx = 1, ny = 1;     // cells along x and y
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
  int column(double x) const { return index((x - x0) * inv_width, nx); }
  int row(double y) const { return index((y - y0) * inv_size, ny); }
  int cell(double x, double y) const { return row(y) * nx + column(x); }
  int cell_count() const { return nx * ny; }
  // Half the chord that the circle of the search radius around height y cuts across row r (its
  // reach along x there); negative when the circle misses the row. A hair wider than exact, so
  // that rounding never drops a neighbour on the edge.
  // The border rows reach out to infinity: particles beyond the grid are clamped into them.
  double reach(int r, double y) const {
    const double bottom = r > 0 ? y0 + r * size : -HUGE_VAL, top = r + 1 < ny ? y0 + (r + 1) * size : HUGE_VAL;
    const double gap = std::max({0.0, bottom - y, y - top});
    return gap >= size ? -1.0 : std::sqrt(size * size - gap * gap) + 1e-9 * size;
  }

 private:
  // floor(t) clamped to [0, n - 1]; a NaN position (a run about to be stopped) goes to 0 (std::min
  // keeps its first argument when a comparison fails, std::max here its 0). A min, a max and a
  // truncation: no compare-and-select chains in the range walks, which compute a few per particle.
  static int index(double t, int n) { return static_cast<int>(std::max(0.0, std::min(t, static_cast<double>(n - 1)))); }
};

}  // namespace dambreak
