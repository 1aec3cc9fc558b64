#ifndef SCANFORGE_TOOLS_SIMULATE_WAREHOUSE_OPTIONS_H_
#define SCANFORGE_TOOLS_SIMULATE_WAREHOUSE_OPTIONS_H_

#include "absl/status/status.h"
#include "tools/simulate/clutter.h"
#include "tools/simulate/floor_model.h"
#include "tools/simulate/hall.h"
#include "tools/simulate/machines.h"
#include "tools/simulate/moving_objects.h"
#include "tools/simulate/platforms.h"
#include "tools/simulate/racks.h"

namespace scanforge::simulate {

// Everything that shapes the procedural warehouse. The defaults are a 60 m x 40 m x 10 m hall
// with every feature on; each part's defaults are documented in its own header, other floor
// plans in layouts.h. Fixtures are
// laid out in zones given as fractions of the hall, so other hall sizes keep the same plan, and
// a fixture that does not fit a small hall is left out.
struct WarehouseOptions {
  HallOptions hall;
  FloorOptions floor;
  RackOptions racks;
  MezzanineOptions mezzanine;
  DockOptions dock;
  MachineOptions machines;
  ClutterOptions clutter;
  MovingObjectOptions moving;

  // A closed room with a level floor at z = 0, orthogonal walls and a flat ceiling, nothing
  // inside: for tests that need exact expectations.
  static WarehouseOptions EmptyRoom(double length, double width, double height);
  absl::Status Validate() const;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_WAREHOUSE_OPTIONS_H_
