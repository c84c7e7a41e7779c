// Grid placement of footprints in an area or on the floor of a volume (spec/anchor.md).
#include <algorithm>
#include <cmath>

#include "tcc/plan/anchor.h"

namespace tcc::plan {

std::optional<GridPlacement> PlaceOnGrid(const model::Location& region,
                                         const std::vector<model::Footprint>& footprints) {
  GridPlacement grid;
  if (!region.is_region()) return std::nullopt;
  for (const model::Footprint& f : footprints) {
    grid.cell_x = std::max(grid.cell_x, f.x);
    grid.cell_y = std::max(grid.cell_y, f.y);
  }
  double c = region.clearance;
  double width = region.size.x(), depth = region.size.y();
  // n cells need n * cell + (n + 1) * clearance; a relative epsilon keeps exact fits.
  auto count = [c](double extent, double cell) {
    if (cell <= 0) return 0;
    double n = (extent - c) / (cell + c);
    return static_cast<int>(std::floor(n + 1e-9));
  };
  grid.columns = std::max(0, count(width, grid.cell_x));
  grid.rows = std::max(0, count(depth, grid.cell_y));
  if (footprints.empty()) return grid;
  if (static_cast<size_t>(grid.columns) * grid.rows < footprints.size()) return std::nullopt;
  double z = region.kind == model::Location::Kind::kVolume ? region.center.z() - region.size.z() / 2
                                                           : region.center.z();
  double x0 = region.center.x() - width / 2 + c + grid.cell_x / 2;
  double y0 = region.center.y() - depth / 2 + c + grid.cell_y / 2;
  for (size_t k = 0; k < footprints.size(); ++k) {
    int i = static_cast<int>(k % grid.columns);
    int j = static_cast<int>(k / grid.columns);
    grid.positions.emplace_back(x0 + i * (grid.cell_x + c), y0 + j * (grid.cell_y + c), z);
  }
  return grid;
}

}  // namespace tcc::plan
