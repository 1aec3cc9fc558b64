#include "services/ground/adapter/ground_floor_source.h"

#include <memory>

#include "common/util/scoped_directory.h"
#include "services/ground/adapter/ground_deliverables.h"

namespace scanforge {

FloorSource GroundFloorSource() {
  return [](Store& store,
            absl::string_view survey_id) -> absl::StatusOr<std::optional<FloorReference>> {
    absl::StatusOr<ScopedDirectory> dir = ScopedDirectory::CreateTemporary("scanforge-floor-");
    if (!dir.ok()) return dir.status();
    absl::StatusOr<std::optional<GroundDeliverables>> ground =
        FetchLatestGroundDeliverables(store, survey_id, dir->path());
    if (!ground.ok()) return ground.status();
    if (!ground->has_value()) return std::nullopt;
    absl::StatusOr<FloorSurface> surface =
        LoadFloorSurface(**ground, (*ground)->report.grid().resolution());
    if (!surface.ok()) return surface.status();
    auto floor = std::make_shared<const FloorSurface>(*std::move(surface));
    return FloorReference{.height = [floor](double x, double y) { return floor->HeightAt(x, y); },
                          .ground_job_id = (*ground)->job_id};
  };
}

}  // namespace scanforge
