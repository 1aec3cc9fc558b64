#include "services/floorplan/moving_voxels.h"

#include <algorithm>

namespace scanforge {

void SubgridMotion::AddPoint(uint32_t local, uint32_t scan) {
  absl::InlinedVector<uint32_t, 2>& scans = points_[local];
  if (std::find(scans.begin(), scans.end(), scan) == scans.end()) scans.push_back(scan);
}

void SubgridMotion::AddPasses(std::vector<VoxelScan> passes) {
  if (passes_.empty()) {
    passes_ = std::move(passes);
  } else {
    passes_.insert(passes_.end(), passes.begin(), passes.end());
  }
}

const absl::InlinedVector<uint32_t, 2>* SubgridMotion::ScansIn(uint32_t local) const {
  auto it = points_.find(local);
  return it == points_.end() ? nullptr : &it->second;
}

std::vector<VoxelScan> SubgridMotion::Dynamic(const SubgridVoxels& voxels,
                                              absl::FunctionRef<bool(uint32_t)> is_floor) const {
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
          const auto* scans = ScansIn(voxels.Local(i, j, kk));
          if (scans != nullptr && std::find(scans->begin(), scans->end(), scan) != scans->end()) {
            return true;
          }
        }
      }
    }
    return false;
  };
  std::vector<VoxelScan> dynamic;
  for (const auto& [local, through] : passes) {
    const auto* scans = ScansIn(local);
    if (scans == nullptr || is_floor(local) || measured_near(local, through)) continue;
    for (uint32_t scan : *scans) {
      if (scan != through) dynamic.emplace_back(local, scan);
    }
  }
  std::sort(dynamic.begin(), dynamic.end());
  dynamic.erase(std::unique(dynamic.begin(), dynamic.end()), dynamic.end());
  return dynamic;
}

}  // namespace scanforge
