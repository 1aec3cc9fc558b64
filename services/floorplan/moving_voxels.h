#ifndef SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_

#include <cstdint>
#include <utility>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"
#include "absl/container/inlined_vector.h"
#include "absl/functional/function_ref.h"
#include "absl/types/span.h"
#include "services/floorplan/subgrid_voxels.h"

namespace scanforge {

// (voxel inside a sub-grid, scan)
using VoxelScan = std::pair<uint32_t, uint32_t>;

// Moving objects in one sub-grid (what the thesis assumes removed, its reference [72]): the
// points of scan s in voxel v are dynamic when another scan t saw through them — t's nearest
// returns all around their direction lie beyond them and its rays there lie no farther apart
// than a voxel (RangeImages::SawThrough) — and t measured
// nothing in v or its 26 neighbours (a static surface t grazes at a shallow angle: t saw it).
// Each object so found grows into the neighbouring voxels that only its scan has points in and
// that another scan saw through by a looser test (its edges, where no bin lies wholly behind
// it).
class SubgridMotion {
 public:
  // A point of `scan` in full voxel `local` (metres from the frame's corner: the one its ray was
  // traced to).
  void AddPoint(uint32_t local, uint32_t scan, const Eigen::Vector3f& point);

  // The dynamic (voxel, scan) pairs, sorted. Voxels where is_floor(local) are never dynamic (the
  // floor under a person is the floor); witnesses(local) are the scans that may have seen through
  // a point there (the nearest stations), saw_through(point, scan, strict) asks one, by the strict
  // test for the seeds of an object and the loose one for its growth. A voxel that two scans
  // measured is no seed: both saw something there.
  std::vector<VoxelScan> Dynamic(
      const SubgridVoxels& voxels,
      absl::FunctionRef<absl::Span<const uint32_t>(uint32_t)> witnesses,
      absl::FunctionRef<bool(uint32_t)> is_floor,
      absl::FunctionRef<bool(const Eigen::Vector3f&, uint32_t, bool)> saw_through) const;

  // The number of scans with points in `local`.
  size_t ScansIn(uint32_t local) const;

 private:
  struct ScanPoint {
    uint32_t scan;
    Eigen::Vector3f point;
  };
  const absl::InlinedVector<ScanPoint, 2>* PointsIn(uint32_t local) const;

  absl::flat_hash_map<uint32_t, absl::InlinedVector<ScanPoint, 2>> points_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_MOVING_VOXELS_H_
