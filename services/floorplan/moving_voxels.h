#ifndef SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"
#include "absl/container/inlined_vector.h"
#include "absl/functional/function_ref.h"
#include "services/floorplan/subgrid_voxels.h"

namespace scanforge {

// (voxel inside a sub-grid, scan)
using VoxelScan = std::pair<uint32_t, uint32_t>;

// Moving objects in one sub-grid (what the thesis assumes removed, its reference [72]): the
// points of scan s in voxel v are dynamic when a ray of another scan t passed through v — t saw
// through where s saw something —, t measured nothing in v or its 26 neighbours (a static surface
// that t's rays graze at a shallow angle: t saw it) and t's returns all around the direction of v
// lie beyond it (a ray past an object's silhouette edge: t saw the object beside it). Each object
// so found grows into the neighbouring voxels that only its scan has points in and another
// scan's ray passed.
class SubgridMotion {
 public:
  // A point of `scan` in full voxel `local` (metres from the frame's corner: the one its ray was
  // traced to); before the tracing.
  void AddPoint(uint32_t local, uint32_t scan, const Eigen::Vector3f& point);
  // Passes recorded by one tracing thread: a ray of `scan` through full voxel `local`.
  void AddPasses(std::vector<VoxelScan> passes);

  // The dynamic (voxel, scan) pairs, sorted. Voxels where is_floor(local) are never dynamic
  // (the floor under a person is the floor); a pass of scan t counts for scan s's point p only
  // where saw_through(p, t) confirms that t measured beyond p all around its direction: a ray
  // that crossed the voxel above a surface it grazes, or past an object's silhouette, did not.
  std::vector<VoxelScan> Dynamic(
      const SubgridVoxels& voxels, absl::FunctionRef<bool(uint32_t)> is_floor,
      absl::FunctionRef<bool(const Eigen::Vector3f&, uint32_t)> saw_through) const;

  // The number of scans with points in `local`.
  size_t ScansIn(uint32_t local) const;

 private:
  struct ScanPoint {
    uint32_t scan;
    Eigen::Vector3f point;
  };
  const absl::InlinedVector<ScanPoint, 2>* PointsIn(uint32_t local) const;

  absl::flat_hash_map<uint32_t, absl::InlinedVector<ScanPoint, 2>> points_;
  std::vector<VoxelScan> passes_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_
