#ifndef SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_DELIVERABLES_H_
#define SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_DELIVERABLES_H_

#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "common/store/store.h"
#include "common/survey/survey_reader.h"
#include "scanforge/v1/ground.pb.h"
#include "services/ground/floor_surface.h"
#include "services/ground/ground_segmentation.h"

namespace scanforge {

// A ground job's deliverables in a local directory: what the services built on f_g (floor plan,
// collision) read of it.
struct GroundDeliverables {
  std::string dir;
  v1::GroundReport report;  // ground.json
  std::string job_id;       // the job that made it; empty for a local directory
};

// The ground deliverables in `dir` (a `scanforge ground --out` directory); NotFound or
// DataLoss naming the file when the report or the height grid is missing or does not match.
absl::StatusOr<GroundDeliverables> ReadGroundDeliverables(const std::string& dir);

// The filled height grid of `result` as f_g at `resolution` metres (never finer than the grid's).
absl::StatusOr<FloorSurface> LoadFloorSurface(const GroundDeliverables& result, double resolution);

// The newest successful ground job of `survey_id` in `store`, its report and height grid
// downloaded into `dir`; none when the survey has no ground result.
absl::StatusOr<std::optional<GroundDeliverables>> FetchLatestGroundDeliverables(
    Store& store, absl::string_view survey_id, const std::string& dir);

// The survey's newest ground result or, when it has none, one computed now with the ground job's
// defaults (the parameters derived from the survey's spacing) into `dir`.
absl::StatusOr<GroundDeliverables> ObtainGroundDeliverables(Store& store,
                                                            const SurveyReader& survey,
                                                            const std::string& dir,
                                                            const GroundMonitor& monitor);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_DELIVERABLES_H_
