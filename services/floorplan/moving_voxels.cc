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
  const uint32_t levels = static_cast<uint32_t>(voxels.levels());
  const uint32_t cols = static_cast<uint32_t>(voxels.cols());
  auto measured_near = [&](uint32_t local, uint32_t scan) {
    const int k = static_cast<int>(local % levels);
    const int li = static_cast<int>((local / levels) % cols);
    const int lj = static_cast<int>(local / levels / cols);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        for (int dk = -1; dk <= 1; ++dk) {
          const int i = li + di, j = lj + dj, kk = k + dk;
          if (i < 0 || j < 0 || kk < 0 || i >= voxels.cols() || j >= voxels.rows() ||
              kk >= voxels.levels()) {
            continue;
          }
          const auto* points = PointsIn(voxels.Local(i, j, kk));
          if (points == nullptr) continue;
          for (const ScanPoint& p : *points) {
            if (p.scan == scan) return true;
          }
        }
      }
    }
    return false;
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
    const int k = static_cast<int>(local % levels);
    const int li = static_cast<int>((local / levels) % cols);
    const int lj = static_cast<int>(local / levels / cols);
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        for (int dk = -1; dk <= 1; ++dk) {
          const int i = li + di, j = lj + dj, kk = k + dk;
          if (i < 0 || j < 0 || kk < 0 || i >= voxels.cols() || j >= voxels.rows() ||
              kk >= voxels.levels()) {
            continue;
          }
          const uint32_t next = voxels.Local(i, j, kk);
          if (!passed_by_other.contains(next) || (*PointsIn(next))[0].scan != scan ||
              is_floor(next) || !grown.insert(next).second) {
            continue;
          }
          dynamic.emplace_back(next, scan);
          frontier.emplace_back(next, scan);
        }
      }
    }
  }
  std::sort(dynamic.begin(), dynamic.end());
  dynamic.erase(std::unique(dynamic.begin(), dynamic.end()), dynamic.end());
  return dynamic;
}

}  // namespace scanforge
