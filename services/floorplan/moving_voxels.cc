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

void SubgridMotion::AddPasses(std::vector<VoxelScan> passes) {
  if (passes_.empty()) {
    passes_ = std::move(passes);
  } else {
    passes_.insert(passes_.end(), passes.begin(), passes.end());
  }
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
    const SubgridVoxels& voxels, absl::FunctionRef<bool(uint32_t)> is_floor,
    absl::FunctionRef<bool(const Eigen::Vector3f&, uint32_t)> saw_through) const {
  std::vector<VoxelScan> passes = passes_;
  std::sort(passes.begin(), passes.end());
  passes.erase(std::unique(passes.begin(), passes.end()), passes.end());
  auto measured_near = [&](uint32_t local, uint32_t scan) {
    return voxels.AnyAround(local, [&](uint32_t near) {
      const auto* points = PointsIn(near);
      return points != nullptr && std::any_of(points->begin(), points->end(),
                                              [&](const ScanPoint& p) { return p.scan == scan; });
    });
  };
  std::vector<VoxelScan> dynamic;
  for (const auto& [local, through] : passes) {
    const auto* points = PointsIn(local);
    if (points == nullptr || is_floor(local) || measured_near(local, through)) continue;
    for (const ScanPoint& p : *points) {
      if (p.scan != through && saw_through(p.point, through)) dynamic.emplace_back(local, p.scan);
    }
  }
  // Grow each moving object from the voxels confirmed above into the neighbouring ones that only
  // its scan has points in and that another scan's ray passed: a person's edges, where no range
  // image bin lies wholly behind them, and the voxels the guard kept near a ray's end.
  absl::flat_hash_set<uint32_t> passed_by_other;
  for (const auto& [local, through] : passes) {
    const auto* points = PointsIn(local);
    if (points != nullptr && points->size() == 1 && (*points)[0].scan != through) {
      passed_by_other.insert(local);
    }
  }
  absl::flat_hash_set<uint32_t> grown;
  std::vector<VoxelScan> frontier = dynamic;
  while (!frontier.empty()) {
    const auto [local, scan] = frontier.back();
    frontier.pop_back();
    voxels.AnyAround(local, [&](uint32_t next) {
      if (passed_by_other.contains(next) && (*PointsIn(next))[0].scan == scan && !is_floor(next) &&
          grown.insert(next).second) {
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
