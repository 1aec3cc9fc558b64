#ifndef SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_FLOOR_SOURCE_H_
#define SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_FLOOR_SOURCE_H_

#include "common/survey/survey_editor.h"

namespace scanforge {

// The floor of relative cleaning records: the survey's newest ground result, its filled height
// grid read at its own resolution. Each call downloads the grid.
FloorSource GroundFloorSource();

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ADAPTER_GROUND_FLOOR_SOURCE_H_
