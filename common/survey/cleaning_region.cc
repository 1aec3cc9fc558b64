#include "common/survey/cleaning_region.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace scanforge {

CleaningRegion::CleaningRegion(const v1::CleaningRecord& record)
    : keep_(record.action() == v1::CleaningRecord::KEEP),
      min_(Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity())),
      max_(-min_) {
  for (const v1::Point2& p : record.polygon()) {
    polygon_.emplace_back(p.x(), p.y());
    min_ = min_.cwiseMin(polygon_.back());
    max_ = max_.cwiseMax(polygon_.back());
  }
  if (record.has_z_min()) z_min_ = record.z_min();
  if (record.has_z_max()) z_max_ = record.z_max();
  if (record.relative_to_floor()) floor_ = &record.floor();
}

bool CleaningRegion::Holds(double x, double y, double z) const {
  if (x < min_.x() || x > max_.x() || y < min_.y() || y > max_.y()) return false;
  if (floor_ != nullptr) {
    const std::optional<double> floor = FloorPatchHeight(*floor_, x, y);
    if (!floor.has_value()) return false;  // no floor known there: nothing to be relative to
    z -= *floor;
  }
  if (z < z_min_ || z > z_max_) return false;
  bool inside = false;
  for (size_t i = 0, j = polygon_.size() - 1; i < polygon_.size(); j = i++) {
    const Eigen::Vector2d& a = polygon_[i];
    const Eigen::Vector2d& b = polygon_[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

std::optional<double> FloorPatchHeight(const v1::FloorPatch& patch, double x, double y) {
  if (!(patch.resolution() > 0) || patch.width() < 1 || patch.height() < 1) return std::nullopt;
  const double u = (x - patch.origin_x()) / patch.resolution();
  const double v = (y - patch.origin_y()) / patch.resolution();
  if (!(u >= 0 && v >= 0 && u <= patch.width() - 1 && v <= patch.height() - 1)) {
    return std::nullopt;
  }
  const int i = std::min(static_cast<int>(u), std::max(0, patch.width() - 2));
  const int j = std::min(static_cast<int>(v), std::max(0, patch.height() - 2));
  const double fu = u - i, fv = v - j;
  double sum = 0, weights = 0, plain_sum = 0;
  int plain_count = 0;
  bool all = true;
  for (int dj = 0; dj <= 1; ++dj) {
    for (int di = 0; di <= 1; ++di) {
      const int ci = std::min(i + di, patch.width() - 1);
      const int cj = std::min(j + dj, patch.height() - 1);
      const float h = patch.heights(cj * patch.width() + ci);
      if (std::isnan(h)) {
        all = false;
        continue;
      }
      const double w = (di ? fu : 1 - fu) * (dj ? fv : 1 - fv);
      sum += w * h;
      weights += w;
      plain_sum += h;
      ++plain_count;
    }
  }
  if (plain_count == 0) return std::nullopt;
  if (all) return sum / weights;
  return plain_sum / plain_count;
}

absl::StatusOr<v1::FloorPatch> SampleFloorPatch(const v1::CleaningRecord& record,
                                                const FloorLookup& floor, double resolution,
                                                int64_t max_nodes) {
  const CleaningRegion region(record);
  const Eigen::Vector2d extent = region.max() - region.min();
  // Nodes for a resolution r: the box plus one node either side.
  auto nodes = [&](double r, int axis) {
    return static_cast<int64_t>(std::ceil(extent[axis] / r)) + 3;
  };
  while (nodes(resolution, 0) * nodes(resolution, 1) > max_nodes) resolution *= 1.5;
  v1::FloorPatch patch;
  patch.set_resolution(resolution);
  patch.set_origin_x(region.min().x() - resolution);
  patch.set_origin_y(region.min().y() - resolution);
  patch.set_width(static_cast<int32_t>(nodes(resolution, 0)));
  patch.set_height(static_cast<int32_t>(nodes(resolution, 1)));
  bool any = false;
  for (int j = 0; j < patch.height(); ++j) {
    for (int i = 0; i < patch.width(); ++i) {
      const std::optional<double> h =
          floor(patch.origin_x() + i * resolution, patch.origin_y() + j * resolution);
      any |= h.has_value();
      patch.add_heights(h.has_value() ? static_cast<float>(*h)
                                      : std::numeric_limits<float>::quiet_NaN());
    }
  }
  if (!any) {
    return absl::FailedPreconditionError(
        "relative_to_floor: the ground result has no floor under the polygon");
  }
  return patch;
}

}  // namespace scanforge
