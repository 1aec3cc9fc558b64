#ifndef SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_JOB_H_
#define SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_JOB_H_

#include <string>

#include "absl/status/statusor.h"
#include "common/survey/survey_reader.h"
#include "scanforge/v1/floorplan.pb.h"
#include "scanforge/v1/survey_edit.pb.h"
#include "services/floorplan/floorplan.h"
#include "services/ground/adapter/ground_deliverables.h"

namespace scanforge {

// What a floor plan job runs with.
struct FloorplanJobOptions {
  FloorplanOptions plan;
  // voxel_size was left 0: the job derives r_v from the survey's spacing (DeriveVoxelSize) and
  // replaces plan.voxel_size (the thesis's 5 cm until then).
  bool derive_voxel = false;
};

// The options from the params, every default as documented there; InvalidArgument names the
// field.
absl::StatusOr<FloorplanJobOptions> FloorplanOptionsFromParams(const v1::FloorplanParams& params);

// The deliverables a floor plan job writes, by file name.
inline constexpr char kFloorplanDxfFile[] = "floorplan.dxf";
inline constexpr char kFloorplanJsonFile[] = "floorplan.json";
inline constexpr char kStructuralPngFile[] = "structural.png";
inline constexpr char kMovingPointsFile[] = "moving_points.las";
inline constexpr char kFloorplanReportFile[] = "floorplan_report.json";
// floorplan_<layer>.png, e.g. floorplan_H2500.png
std::string FloorplanPreviewFile(const std::string& layer);

struct FloorplanJobResult {
  v1::FloorplanReport report;
  // The survey's new moving-objects record (common/survey/moving_voxels.h), to be committed
  // with the job.
  v1::MovingVoxels moving;
};

// Draws the floor plan of `survey` (read with its moving points: the job finds them again) over
// the floor of `ground` and writes the deliverables into `out_dir`: all of them or, on error,
// none. The report names the files written, in order.
absl::StatusOr<FloorplanJobResult> RunFloorplanJob(const SurveyReader& survey,
                                                   const GroundDeliverables& ground,
                                                   const FloorplanJobOptions& options,
                                                   const std::string& out_dir,
                                                   const FloorplanMonitor& monitor);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_ADAPTER_FLOORPLAN_JOB_H_
