#include "tools/simulate/warehouse_options.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace scanforge::simulate {

WarehouseOptions WarehouseOptions::EmptyRoom(double length, double width, double height) {
  WarehouseOptions options;
  options.hall.length = length;
  options.hall.width = width;
  options.hall.height = height;
  options.hall.roof_rise = 0;
  options.hall.east_wall_skew_deg = options.hall.north_wall_skew_deg = 0;
  options.hall.corner_chamfer = 0;
  options.hall.column_spacing_x = options.hall.column_spacing_y = 0;
  options.floor = FloorOptions::Flat();
  options.racks.rows = 0;
  options.mezzanine.enabled = false;
  options.dock.enabled = false;
  options.clutter.count = 0;
  options.moving.count = 0;
  return options;
}

absl::Status WarehouseOptions::Validate() const {
  if (!(hall.length >= 1 && hall.width >= 1 && hall.height >= 2)) {
    return absl::InvalidArgumentError(absl::StrCat("hall ", hall.length, " x ", hall.width, " x ",
                                                   hall.height, " m: needs at least 1 x 1 x 2 m"));
  }
  if (hall.wall_thickness <= 0 || hall.roof_rise < 0 || hall.corner_chamfer < 0) {
    return absl::InvalidArgumentError(
        "hall: wall_thickness must be > 0, roof_rise and corner_chamfer >= 0");
  }
  if (std::abs(hall.east_wall_skew_deg) > 30 || std::abs(hall.north_wall_skew_deg) > 30) {
    return absl::InvalidArgumentError("hall: wall skews beyond 30 degrees are not supported");
  }
  if (racks.rows > 0 && (racks.depth <= 0 || racks.bay_width <= 2 * racks.upright_size ||
                         racks.levels < 0 || racks.level_height <= 0)) {
    return absl::InvalidArgumentError("racks: depth, bay_width and level_height must be > 0");
  }
  if (clutter.count < 0 || moving.count < 0 || machines.count < 0) {
    return absl::InvalidArgumentError("clutter, machine and moving-object counts must be >= 0");
  }
  return floor.Validate();
}

}  // namespace scanforge::simulate
