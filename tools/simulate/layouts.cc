#include "tools/simulate/layouts.h"

#include <array>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace scanforge::simulate {
namespace {

constexpr std::array<std::pair<Layout, absl::string_view>, 4> kLayouts = {{
    {Layout::kWarehouse, "warehouse"},
    {Layout::kHighBay, "high_bay"},
    {Layout::kProduction, "production"},
    {Layout::kEmpty, "empty"},
}};

}  // namespace

absl::StatusOr<Layout> ParseLayout(absl::string_view name) {
  for (const auto& [layout, layout_name] : kLayouts) {
    if (name == layout_name) return layout;
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown layout '", name, "': expected one of ", LayoutNames()));
}

absl::string_view LayoutName(Layout layout) {
  for (const auto& [candidate, name] : kLayouts) {
    if (candidate == layout) return name;
  }
  return "unknown";
}

std::string LayoutNames() {
  return absl::StrJoin(kLayouts, ", ", [](std::string* out, const auto& entry) {
    absl::StrAppend(out, entry.second);
  });
}

void ApplyLayout(Layout layout, WarehouseOptions* options) {
  const WarehouseOptions defaults;
  options->racks = defaults.racks;
  options->mezzanine = defaults.mezzanine;
  options->dock = defaults.dock;
  options->machines = defaults.machines;
  options->clutter = defaults.clutter;
  options->moving = defaults.moving;
  switch (layout) {
    case Layout::kWarehouse:
      return;
    case Layout::kHighBay: {
      RackOptions& racks = options->racks;
      racks.rows = 40;  // as many as the zone holds
      racks.zone_x0 = 0.04;
      racks.zone_x1 = 0.92;
      // Clear of the dock along the south wall.
      racks.zone_y0 = 0.15;
      racks.zone_y1 = 0.96;
      racks.aisle = 1.8;  // a very-narrow-aisle truck's
      racks.levels = 6;
      racks.pallet_fill = 0.85;
      options->mezzanine.enabled = false;
      options->clutter.count = 15;
      options->moving.person_fraction = 0.3;
      return;
    }
    case Layout::kProduction: {
      RackOptions& racks = options->racks;
      racks.rows = 2;
      racks.zone_x0 = 0.05;
      racks.zone_x1 = 0.45;
      racks.zone_y0 = 0.78;
      racks.zone_y1 = 0.98;
      options->machines.count = 14;
      options->clutter.count = 25;
      options->moving.count = 10;
      options->moving.person_fraction = 0.8;
      return;
    }
    case Layout::kEmpty:
      options->racks.rows = 0;
      options->mezzanine.enabled = false;
      options->dock.enabled = false;
      options->clutter.count = 0;
      options->moving.count = 0;
      return;
  }
}

}  // namespace scanforge::simulate
