#ifndef SCANFORGE_SERVICES_COLLISION_LAYOUT_MAP_H_
#define SCANFORGE_SERVICES_COLLISION_LAYOUT_MAP_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "services/collision/path_check.h"
#include "services/ground/floor_surface.h"

namespace scanforge {

// layout.png: the floor f_g in grey (lighter is higher), every checked path in blue, and each
// event's witness point marked in its kind's colour, with a legend and a scale bar.
absl::StatusOr<std::string> RenderLayoutMap(const FloorSurface& floor,
                                            const std::vector<const PathCheck*>& paths);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_LAYOUT_MAP_H_
