#ifndef SCANFORGE_TOOLS_EVALUATE_FLOORPLAN_QUALITY_H_
#define SCANFORGE_TOOLS_EVALUATE_FLOORPLAN_QUALITY_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/status/statusor.h"
#include "services/floorplan/floorplan.h"
#include "tools/simulate/survey.h"

namespace scanforge {

// A key point of the true layout and how far the plan's nearest vertex is.
struct KeyPointError {
  std::string kind;  // wall_corner, column_corner, rack_corner
  Eigen::Vector2d xy;
  double error = 0;  // m; infinity when the layer has no vertex
};

// Agreement of a floor plan with the simulator's layout at one height limit.
struct LayerQuality {
  std::string layer;
  double obstacle_iou = 0;  // inside the hall: occupied by the plan vs by a footprint in the slab
  double free_iou = 0;      // the same for the free floor
  std::vector<KeyPointError> key_points;
  double key_mean = 0, key_max = 0, key_within_2cm = 0;
};

struct FloorplanQuality {
  std::optional<simulate::SurveyResult> survey;
  FloorplanOptions options;  // as run
  FloorPlan plan;
  std::vector<LayerQuality> layers;  // one per height limit
  uint64_t moving_labelled = 0;      // points the simulator labels moving
  uint64_t moving_found = 0;         // of those, flagged moving
  uint64_t moving_false = 0;         // flagged moving but labelled otherwise
  std::array<uint64_t, 32> moving_false_by_label{};
  double ground_seconds = 0, plan_seconds = 0;
};

// Simulates `scene` into a store under `work_dir`, runs the ground job with its defaults, draws
// the plan with `options` and scores each layer at `raster` metres: key points (the hall's
// corners, the columns' and racks' corners) against the nearest polyline vertex, obstacle and
// free-floor IoU of the refined polylines (filled even-odd) against the footprints standing in
// the slab f_g + r_v .. f_g + Δ_h, and the moving-point flags against the labels. With
// `error_maps` (a path prefix), writes per layer <prefix><layer>_errors.png (black: both
// occupied, red: only the plan, blue: only the layout) and <prefix><layer>_image.png (P).
// With derive_voxel, r_v follows the survey's spacing (DeriveVoxelSize) as the job's default does.
absl::StatusOr<FloorplanQuality> EvaluateFloorplan(const simulate::SurveyOptions& scene,
                                                   const FloorplanOptions& options,
                                                   const std::string& work_dir,
                                                   bool derive_voxel = true, double raster = 0.01,
                                                   const std::string& error_maps = "");

}  // namespace scanforge

#endif  // SCANFORGE_TOOLS_EVALUATE_FLOORPLAN_QUALITY_H_
