#include "services/collision/corridor_index.h"

#include <limits>

namespace scanforge {

CorridorIndex CorridorIndex::Build(std::vector<Eigen::Vector3d> points, double cell,
                                   int64_t max_cells) {
  CorridorIndex index;
  if (points.empty()) return index;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d span = hi - lo;
  for (;; cell *= 1.25) {
    const Eigen::Vector3d n = (span / cell).array().floor() + 1;
    if (n.prod() <= static_cast<double>(max_cells)) {
      index.nx_ = static_cast<int>(n.x());
      index.ny_ = static_cast<int>(n.y());
      index.nz_ = static_cast<int>(n.z());
      break;
    }
  }
  index.origin_ = lo;
  index.cell_ = cell;
  index.inverse_cell_ = 1 / cell;
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d c = ((p - lo) * index.inverse_cell_).array().floor();
    const int x = std::min(static_cast<int>(c.x()), index.nx_ - 1);
    const int y = std::min(static_cast<int>(c.y()), index.ny_ - 1);
    const int z = std::min(static_cast<int>(c.z()), index.nz_ - 1);
    return (static_cast<size_t>(z) * index.ny_ + y) * index.nx_ + x;
  };
  index.start_.assign(static_cast<size_t>(index.cells()) + 1, 0);
  std::vector<uint32_t> cells(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    cells[i] = static_cast<uint32_t>(cell_of(points[i]));
    ++index.start_[cells[i] + 1];
  }
  for (size_t c = 1; c < index.start_.size(); ++c) index.start_[c] += index.start_[c - 1];
  std::vector<uint32_t> next(index.start_.begin(), index.start_.end() - 1);
  index.points_.resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) index.points_[next[cells[i]]++] = points[i];
  return index;
}

}  // namespace scanforge
