#ifndef SCANFORGE_SERVICES_FLOORPLAN_VOXEL_SIZE_H_
#define SCANFORGE_SERVICES_FLOORPLAN_VOXEL_SIZE_H_

#include "absl/status/statusor.h"
#include "common/survey/survey_reader.h"

namespace scanforge {

// r_v from the survey's sampling, for a plan whose voxels a scan's surfaces fill: a voxel smaller
// than the spacing of a scan's points on a wall leaves holes that its rays (and the other
// scans') pass through, and the wall leaks. The spacing that matters is the coarsest scan's step
// times the distance a surface lies from the station that sees it best, about the distance to
// the nearest other station: r_v = max(min_voxel, step × that distance), rounded up to 5 mm and
// capped at max_voxel. The thesis's 5 cm at 1.2 mrad and 10 m spacing; 10 cm at 10 mrad and 10 m.
struct VoxelSizeRule {
  double min_voxel = 0.05;
  double max_voxel = 0.20;
  double lone_distance_m = 10;  // for a station alone
};

absl::StatusOr<double> DeriveVoxelSize(const SurveyReader& survey, const VoxelSizeRule& rule = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_VOXEL_SIZE_H_
