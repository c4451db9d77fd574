#include "naokick/placement_room.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace naokick {

PlacementRoom PlacementRoomNear(const std::function<bool(const Eigen::Vector2d&)>& accepts,
                                const Eigen::Vector2d& around, double extent_m, double grid_m) {
  if (!around.allFinite()) throw std::invalid_argument("PlacementRoomNear: the grid's centre is not finite");
  if (!(grid_m >= 0.001 && grid_m <= 0.05)) {
    throw std::invalid_argument("PlacementRoomNear: grid_m = " + std::to_string(grid_m) + " is out of range [0.001, 0.05]");
  }
  if (!(extent_m >= grid_m && extent_m <= 0.3)) {
    throw std::invalid_argument("PlacementRoomNear: extent_m = " + std::to_string(extent_m) +
                                " is out of range [grid_m, 0.3]");
  }
  const int half = static_cast<int>(std::floor(extent_m / grid_m + 1e-9));
  const int n = 2 * half + 1;
  std::vector<char> ok(static_cast<std::size_t>(n * n), 0);
  auto cell = [&](int i, int j) -> Eigen::Vector2d {
    return around + grid_m * Eigen::Vector2d(static_cast<double>(i - half), static_cast<double>(j - half));
  };
  PlacementRoom room;
  room.center = around;
  room.cells = n * n;
  std::vector<Eigen::Vector2i> refused;
  int accepted = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const bool a = accepts(cell(i, j));
      ok[static_cast<std::size_t>(i * n + j)] = a ? 1 : 0;
      if (a) {
        ++accepted;
      } else {
        refused.emplace_back(i, j);
      }
    }
  }
  room.accepted_area_m2 = accepted * grid_m * grid_m;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (!ok[static_cast<std::size_t>(i * n + j)]) continue;
      // the grid's edge counts as refused: the first cells beyond it were not asked
      double r = std::min({i + 1, j + 1, n - i, n - j}) * grid_m;
      for (const Eigen::Vector2i& b : refused) {
        r = std::min(r, grid_m * std::hypot(b.x() - i, b.y() - j));
      }
      if (i == half && j == half) room.radius_at_around_m = r;
      if (r > room.radius_m) {
        room.radius_m = r;
        room.center = cell(i, j);
      }
    }
  }
  return room;
}

}  // namespace naokick
