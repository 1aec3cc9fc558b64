#include "services/floorplan/moving_voxels.h"

#include <algorithm>

#include "absl/container/flat_hash_set.h"

namespace scanforge {

void SubgridMotion::AddPoint(uint32_t local, uint32_t scan, const Eigen::Vector3f& point) {
  absl::InlinedVector<ScanPoint, 2>& points = points_[local];
  for (const ScanPoint& p : points) {
    if (p.scan == scan) return;
  }
  points.push_back({scan, point});
}

const absl::InlinedVector<SubgridMotion::ScanPoint, 2>* SubgridMotion::PointsIn(
    uint32_t local) const {
  auto it = points_.find(local);
  return it == points_.end() ? nullptr : &it->second;
}

size_t SubgridMotion::ScansIn(uint32_t local) const {
  const auto* points = PointsIn(local);
  return points == nullptr ? 0 : points->size();
}

std::vector<VoxelScan> SubgridMotion::Dynamic(
    const SubgridVoxels& voxels, absl::FunctionRef<absl::Span<const uint32_t>(uint32_t)> witnesses,
    absl::FunctionRef<bool(uint32_t)> is_floor,
    absl::FunctionRef<bool(const Eigen::Vector3f&, uint32_t, bool)> saw_through) const {
  auto measured_near = [&](uint32_t local, uint32_t scan) {
    // The floor beside a person's feet, which every scan sees, says nothing of the feet.
    return voxels.AnyAround(local, [&](uint32_t near) {
      const auto* points = PointsIn(near);
      return points != nullptr && !is_floor(near) &&
             std::any_of(points->begin(), points->end(),
                         [&](const ScanPoint& p) { return p.scan == scan; });
    });
  };
  auto seen_through = [&](uint32_t local, const ScanPoint& p, bool strict) {
    const absl::Span<const uint32_t> near = witnesses(local);
    return std::any_of(near.begin(), near.end(), [&](uint32_t through) {
      return through != p.scan && saw_through(p.point, through, strict) &&
             !measured_near(local, through);
    });
  };
  std::vector<VoxelScan> dynamic;
  for (const auto& [local, points] : points_) {
    if (points.size() != 1 || is_floor(local)) continue;
    if (seen_through(local, points[0], true)) dynamic.emplace_back(local, points[0].scan);
  }
  // Grow each moving object from the voxels confirmed above into the neighbouring ones that only
  // its scan has points in and the loose test passes: a person's edges.
  absl::flat_hash_set<uint32_t> grown;
  std::vector<VoxelScan> frontier = dynamic;
  while (!frontier.empty()) {
    const auto [local, scan] = frontier.back();
    frontier.pop_back();
    voxels.AnyAround(local, [&](uint32_t next) {
      const auto* points = PointsIn(next);
      if (points != nullptr && points->size() == 1 && (*points)[0].scan == scan &&
          !is_floor(next) && !grown.contains(next) && seen_through(next, (*points)[0], false)) {
        grown.insert(next);
        dynamic.emplace_back(next, scan);
        frontier.emplace_back(next, scan);
      }
      return false;
    });
  }
  std::sort(dynamic.begin(), dynamic.end());
  dynamic.erase(std::unique(dynamic.begin(), dynamic.end()), dynamic.end());
  return dynamic;
}

}  // namespace scanforge
