#ifndef SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_JOB_H_
#define SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_JOB_H_

#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/survey/survey_reader.h"
#include "scanforge/v1/ground.pb.h"
#include "services/ground/analysis/deviation_regions.h"
#include "services/ground/analysis/flatness.h"
#include "services/ground/analysis/map_render.h"
#include "services/ground/fill/tiled_gap_fill.h"
#include "services/ground/ground_segmentation.h"

namespace scanforge {

// Everything a ground job does after the segmentation, and how.
struct GroundJobOptions {
  GroundOptions segmentation;
  TiledGapFillOptions fill;  // threads: the segmentation's
  double deviation_window_m = 1.0;
  DeviationRegionOptions regions;             // tolerance_m: what the analysis marks for fixing
  MapRenderOptions render;                    // its tolerance is the regions'
  std::optional<LimitTable> flatness_limits;  // no flatness check without one
  std::vector<Lane> lanes;                    // empty: the whole floor
  FlatnessOptions flatness;
  bool classified_las = true;
  bool ground_e57 = true;
  // Lengths whose params were left 0: the job derives them from the survey's point spacing
  // (DeriveLengths) before the segmentation; the values in `segmentation` are then replaced.
  struct Derived {
    bool voxel_size = false;
    bool normal_radius = false;
    bool grow_radius = false;
    bool grid_resolution = false;
  } derive;
};

// The job's options from its params, every default as documented there; InvalidArgument names
// the field.
absl::StatusOr<GroundJobOptions> GroundJobOptionsFromParams(const v1::GroundParams& params);

// The deliverables a ground job writes, by file name.
inline constexpr char kGroundReportFile[] = "ground.json";
inline constexpr char kClassifiedLasFile[] = "classified.las";
inline constexpr char kGroundE57File[] = "ground.e57";
inline constexpr char kHeightGridFile[] = "height_grid.f32";
inline constexpr char kHeightGridMetaFile[] = "height_grid.json";
inline constexpr char kHeightGridProvenanceFile[] = "height_grid_provenance.u8";
inline constexpr char kHeightMapFile[] = "height_map.png";
inline constexpr char kDeviationMapFile[] = "deviation_map.png";
inline constexpr char kAnalysisMapFile[] = "ground_analysis.png";

// Segments the survey's ground and writes the deliverables into `out_dir`: all of them or, on
// error, none (they are assembled in a staging directory inside it and moved in at the end).
// The report names the files written, in order.
absl::StatusOr<v1::GroundReport> RunGroundJob(const SurveyReader& survey,
                                              const GroundJobOptions& options,
                                              const std::string& out_dir,
                                              const GroundMonitor& monitor);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_JOB_H_
