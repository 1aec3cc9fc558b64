#include "services/floorplan/column_rasters.h"

#include <algorithm>
#include <cmath>

namespace scanforge {

ColumnRasters::ColumnRasters(const VoxelFrame& f, const std::vector<double>& limits)
    : frame(f),
      height_limits(limits),
      structural_count(static_cast<size_t>(f.nx) * f.ny, 0),
      empty_count(limits.size(), std::vector<uint16_t>(static_cast<size_t>(f.nx) * f.ny, 0)),
      full_below_limit(limits.size(), std::vector<uint8_t>(static_cast<size_t>(f.nx) * f.ny, 0)) {}

void ColumnRasters::Add(const SubgridVoxels& voxels, const HeightGrid& floor) {
  const double r = frame.size;
  for (int lj = 0; lj < voxels.rows(); ++lj) {
    for (int li = 0; li < voxels.cols(); ++li) {
      const int i = voxels.col0() + li, j = voxels.row0() + lj;
      const size_t cell = static_cast<size_t>(j) * frame.nx + i;
      const double fg = floor.at(i, j);
      // The levels (4.1) selects for each limit: f_g + r_v <= v_z <= f_g + Δ_h.
      const int k_lo = std::max(0, static_cast<int>(std::ceil((fg + r - frame.min.z()) / r - 0.5)));
      uint32_t structural = 0;
      for (int k = 0; k < voxels.levels(); ++k) {
        const uint32_t local = voxels.Local(li, lj, k);
        const bool full = voxels.full(local);
        const bool empty = !full && voxels.traversed(local);
        structural += !empty;
        voxels_full += full;
        voxels_empty += empty;
        voxels_unknown += !full && !empty;
        if (k < k_lo) continue;
        const double vz = frame.CenterZ(k);
        for (size_t l = 0; l < height_limits.size(); ++l) {
          if (vz > fg + height_limits[l]) continue;
          empty_count[l][cell] += empty;
          full_below_limit[l][cell] |= full;
        }
      }
      structural_count[cell] = static_cast<uint16_t>(std::min<uint32_t>(structural, 65535));
    }
  }
}

}  // namespace scanforge
