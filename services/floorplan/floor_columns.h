#ifndef SCANFORGE_SERVICES_FLOORPLAN_FLOOR_COLUMNS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_FLOOR_COLUMNS_H_

#include "absl/status/statusor.h"
#include "common/raster/height_grid.h"
#include "services/floorplan/voxel_frame.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

// f_g at the centre of every voxel column. Columns off the floor (under walls and racks, beyond
// the floor's edge) take the height of the nearest column on it, so (4.1) is defined everywhere
// and a wall's foot is measured from the floor in front of it. FailedPrecondition when the
// floor has no height at all inside the frame.
absl::StatusOr<HeightGrid> FloorColumns(const FloorSurface& floor, const VoxelFrame& frame);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_FLOOR_COLUMNS_H_
