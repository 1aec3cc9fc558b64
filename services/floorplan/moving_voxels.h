#ifndef SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/container/inlined_vector.h"
#include "absl/functional/function_ref.h"
#include "services/floorplan/subgrid_voxels.h"

namespace scanforge {

// (voxel inside a sub-grid, scan)
using VoxelScan = std::pair<uint32_t, uint32_t>;

// Moving objects in one sub-grid (what the thesis assumes removed, its reference [72]): the
// points of scan s in voxel v are dynamic when a ray of another scan t passed through v — t saw
// through where s saw something — and t measured nothing in v or its 26 neighbours. The second
// condition keeps static surfaces that t's rays graze at a shallow angle: t saw that surface.
class SubgridMotion {
 public:
  // A point of `scan` in full voxel `local`; before the tracing.
  void AddPoint(uint32_t local, uint32_t scan);
  // Passes recorded by one tracing thread: a ray of `scan` through full voxel `local`.
  void AddPasses(std::vector<VoxelScan> passes);

  // The dynamic (voxel, scan) pairs, sorted; voxels where is_floor(local) are never dynamic
  // (the floor under a person is the floor).
  std::vector<VoxelScan> Dynamic(const SubgridVoxels& voxels,
                                 absl::FunctionRef<bool(uint32_t)> is_floor) const;

  // Scans with points in `local` (empty for a voxel without points).
  const absl::InlinedVector<uint32_t, 2>* ScansIn(uint32_t local) const;

 private:
  absl::flat_hash_map<uint32_t, absl::InlinedVector<uint32_t, 2>> points_;
  std::vector<VoxelScan> passes_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_
