#ifndef SCANFORGE_SERVICES_GROUND_GROUND_SEGMENTATION_H_
#define SCANFORGE_SERVICES_GROUND_GROUND_SEGMENTATION_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/raster/grid_file.h"
#include "common/raster/height_grid.h"
#include "common/survey/survey_reader.h"
#include "services/ground/candidate_cache.h"
#include "services/ground/cone_volume.h"
#include "services/ground/ground_options.h"
#include "services/ground/ground_tiles.h"
#include "services/ground/grow_step_map.h"
#include "services/ground/region_grow.h"

namespace scanforge {

// How long a phase took and how many points went in and came out (thesis Figs. 3.15, 3.17).
struct GroundPhase {
  std::string name;
  uint64_t points_in = 0;
  uint64_t points_out = 0;
  double seconds = 0;
  // The candidate cache's scratch traffic in the phases that read tiles back (normal filter,
  // region grow): what a cache smaller than the survey costs.
  CandidateCache::Traffic cache{};
};

struct GroundMonitor {
  std::function<void(absl::string_view phase, double fraction, const std::string& message)>
      progress;                              // may be empty
  std::function<absl::Status()> check_stop;  // may be empty
};

struct GroundResult {
  std::vector<VirtualPoint> virtual_points;       // every scan's, scored
  std::vector<RemovedVirtualPoint> failed_scans;  // scans without a virtual point, and why
  VirtualPointSelection selection;                // phase 2
  SeedSearch seeds;                               // phase 5's start
  std::vector<GroundPhase> phases;
  uint64_t survey_points = 0;
  uint64_t points_in_volume = 0;   // phase 3 before down-sampling (thesis Fig. 3.17, B1)
  uint64_t crease_points = 0;      // phase 4: kept by the crease refit
  uint64_t ground_candidates = 0;  // down-sampled points in R
  GridFrame grid;  // phase 6's raster (written to Run's grid_path); empty: no ground
  std::vector<std::string> warnings;
};

// What became of a survey point: the phase that dropped it, or ground.
enum class PointVerdict : uint8_t {
  kOutsideVolume = 0,  // phase 3: outside the double cones
  kSteepNormal = 1,    // phase 4: its voxel's normal leans past θ_max
  kNotReached = 2,     // phase 5: not connected to a seed
  kGround = 3,
  kWallFoot = 4,  // in a ground voxel at the foot of a steep surface, above the floor there
};

// Called per stored block in the classification pass: the block (world coordinates, as stored)
// and each point's verdict.
using ClassifiedBlockVisitor = absl::FunctionRef<absl::Status(
    uint32_t scan, const PointBlock& block, absl::Span<const PointVerdict> verdicts)>;

// The thesis's ground segmentation (§3.3.1-3.3.5) over a committed survey, tile by tile: only
// the scan records, the down-sampled tiles in use and two bits per candidate are in memory.
class GroundSegmentation {
 public:
  // `scratch_dir` holds down-sampled tiles that do not fit the cache; removed afterwards.
  static absl::StatusOr<std::unique_ptr<GroundSegmentation>> Create(const SurveyReader* survey,
                                                                    const GroundOptions& options,
                                                                    const std::string& scratch_dir);

  // Phases 1-6. Phase 6 writes the lowest ground point of each cell, unfilled (NaN elsewhere),
  // as a GridFile at `grid_path`, framed by GroundResult::grid, one tile at a time. Errors name
  // the scans when no virtual point survives.
  absl::StatusOr<GroundResult> Run(const GroundMonitor& monitor, const std::string& grid_path);

  // After Run: every stored point with its verdict, block by block (the survey read again, on
  // `threads` threads; `visit` is called by one thread at a time, in no particular tile order).
  absl::Status Classify(const GroundMonitor& monitor, ClassifiedBlockVisitor visit);

 private:
  GroundSegmentation(const SurveyReader* survey, const GroundOptions& options,
                     std::unique_ptr<CandidateCache> cache)
      : survey_(survey), options_(options), cache_(std::move(cache)) {}

  absl::Status FindVirtualPoints(GroundResult& result);
  absl::Status CoarseSegmentation(const GroundMonitor& monitor, GroundResult& result);
  absl::Status FilterNormals(const GroundMonitor& monitor, GroundResult& result);
  absl::Status GrowGround(const GroundMonitor& monitor, GroundResult& result);
  absl::Status Rasterize(const std::string& grid_path, GroundResult& result);
  absl::Status WarnUnreached(uint64_t kept, GroundResult& result) const;
  // Phase 5's step per place on a sparse survey (GroundOptions::sparse_grow_radius).
  absl::StatusOr<GrowStepMap> SparseGrowSteps(const GroundResult& result) const;
  // Every tile with candidates, those whose whole tile is in memory first.
  std::vector<GroundTileState*> ResidentFirst() const;

  const SurveyReader* survey_;
  const GroundOptions options_;
  std::unique_ptr<CandidateCache> cache_;
  std::unique_ptr<ConeVolume> volume_;
  GroundTiles tiles_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_GROUND_SEGMENTATION_H_
