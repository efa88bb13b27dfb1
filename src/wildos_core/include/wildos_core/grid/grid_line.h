// Visits the cells of the straight line between two points on a LocalMap (the
// CollisionFree test of Algorithms 4 and 5). Bresenham's line between the two
// end cells: the answer depends on the cells alone, not on where inside them the
// ends lie, so an assignment can be re-checked exactly.
#pragma once

#include <cstdlib>

#include <Eigen/Core>

#include "wildos_core/grid/local_map.h"

namespace wildos {

// Calls visit(cell_index) for every cell from a's to b's, both included. Returns
// false as soon as visit does, or when an end lies outside the map.
template <class Visit>
bool walkLine(const LocalMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
              Visit&& visit) {
  int x0, y0, x1, y1;
  if (!map.worldToCell(a, x0, y0) || !map.worldToCell(b, x1, y1)) return false;
  const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
  const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  while (true) {
    if (!visit(map.index(x0, y0))) return false;
    if (x0 == x1 && y0 == y1) return true;
    const int e2 = 2 * err;
    if (e2 >= dy) err += dy, x0 += sx;
    if (e2 <= dx) err += dx, y0 += sy;
  }
}

}  // namespace wildos
