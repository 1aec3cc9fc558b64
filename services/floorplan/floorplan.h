#ifndef SCANFORGE_SERVICES_FLOORPLAN_FLOORPLAN_H_
#define SCANFORGE_SERVICES_FLOORPLAN_FLOORPLAN_H_

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/points/point_block.h"
#include "common/survey/survey_reader.h"
#include "services/floorplan/floorplan_options.h"
#include "services/floorplan/plan_image.h"
#include "services/floorplan/polyline.h"
#include "services/floorplan/voxel_frame.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

// One plan: everything below one height limit Δ_h above the floor.
struct FloorplanLayer {
  std::string name;  // H<millimetres>, e.g. H2500
  double height_limit = 0;
  BinaryImage image;                // P after closing and region filling
  std::vector<Polyline> polylines;  // refined (4.3) and simplified
  int64_t vertices_refined = 0;     // before the simplification
  int64_t vertices = 0;             // after it
  uint64_t projected_points = 0;    // |A^⊥| near its contours, deduplicated
};

struct FloorplanPhase {
  std::string name;
  double seconds = 0;
  int64_t peak_resident_bytes = 0;  // the process's peak so far, at the phase's end
};

struct FloorPlan {
  VoxelFrame frame;
  BinaryImage structural;           // S
  FloorplanLayer structural_layer;  // contours of S, refined on the points above the floor
  std::vector<FloorplanLayer> layers;
  uint64_t voxels_full = 0, voxels_empty = 0, voxels_unknown = 0;
  uint64_t points = 0;       // read
  uint64_t rays = 0;         // traced: one per scan and voxel its points fall in
  uint64_t ray_records = 0;  // rays × sub-grids crossed
  uint64_t moving_points = 0;
  std::vector<uint64_t> moving_points_per_scan;
  // Which scans' points are moving in which voxels (VoxelFrame::Key, scan), sorted: the survey's
  // moving-objects record, so later jobs leave those points out.
  std::vector<std::pair<uint64_t, uint32_t>> moving_voxels;
  std::vector<FloorplanPhase> phases;
};

struct FloorplanMonitor {
  std::function<void(absl::string_view phase, double fraction, const std::string& message)>
      progress;                              // may be empty
  std::function<absl::Status()> check_stop;  // may be empty
  // The moving points of one stored block, in world coordinates, with their classification
  // where the block has one (may be empty; called by one thread at a time).
  std::function<absl::Status(uint32_t scan, const PointBlock& moving)> moving_points;
};

// The floor plan of `survey` (thesis §4.2.1–4.2.4) over the floor `floor` (f_g, from the ground
// service): the tri-state voxel grid by ray tracing in sub-grids spilled to `scratch_dir`,
// moving objects, structural elements S, the plan image P and its refined contours per height
// limit. Reads the survey twice, tile by tile. FailedPrecondition when a scan has no origin.
absl::StatusOr<FloorPlan> GenerateFloorPlan(const SurveyReader& survey, const FloorSurface& floor,
                                            const FloorplanOptions& options,
                                            const std::string& scratch_dir,
                                            const FloorplanMonitor& monitor);

// "H2500" for 2.5 m.
std::string LayerName(double height_limit);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_FLOORPLAN_H_
