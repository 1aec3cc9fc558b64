#ifndef SCANFORGE_TOOLS_SIMULATE_LAYOUTS_H_
#define SCANFORGE_TOOLS_SIMULATE_LAYOUTS_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "tools/simulate/warehouse_options.h"

namespace scanforge::simulate {

// Floor plans unlike each other, so a robustness matrix does not test every method on one:
// - warehouse: the defaults (racks in one half, mezzanine, dock and truck, clutter);
// - high_bay: a narrow-aisle high-bay store, long rack rows over nearly the whole hall, 1.8 m
//   aisles, six beam levels, no mezzanine;
// - production: an open production hall, machines with conveyors, one rack pair along the north
//   wall, the mezzanine (an office deck) and the dock;
// - empty: the hall, its columns and its floor with nothing on it.
enum class Layout { kWarehouse, kHighBay, kProduction, kEmpty };

absl::StatusOr<Layout> ParseLayout(absl::string_view name);
absl::string_view LayoutName(Layout layout);
// "warehouse, high_bay, ..." for help texts.
std::string LayoutNames();

// Sets the fixtures of `options` (racks, mezzanine, dock, machines, clutter, moving objects) to
// the layout's; the hall and the floor stay as they are, so sizes and floor features combine
// with any layout.
void ApplyLayout(Layout layout, WarehouseOptions* options);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_LAYOUTS_H_
