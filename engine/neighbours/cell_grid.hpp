#pragma once
// Uniform grid of square cells of side >= the kernel support 2h, so every neighbour of a
// particle lies in the 3x3 block of cells around it. Particles outside the grid are clamped
// into the border cells: they are still found, at the cost of a few more distance checks.
#include <algorithm>
#include <cmath>

namespace dambreak {

struct CellGrid {
  double x0 = 0, y0 = 0;  // lower-left corner [m]
  double size = 1;        // cell side [m]
  int nx = 1, ny = 1;     // cells along x and y

  static CellGrid covering(double xmin, double ymin, double xmax, double ymax, double cell) {
    CellGrid g;
    g.x0 = xmin, g.y0 = ymin, g.size = cell;
    g.nx = std::max(1, static_cast<int>(std::ceil((xmax - xmin) / cell)));
    g.ny = std::max(1, static_cast<int>(std::ceil((ymax - ymin) / cell)));
    return g;
  }
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0) / size)), 0, nx - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0) / size)), 0, ny - 1); }
  int cell(double x, double y) const { return row(y) * nx + column(x); }
  int cell_count() const { return nx * ny; }
};

}  // namespace dambreak
