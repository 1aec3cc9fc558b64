#ifndef SCANFORGE_TOOLS_SIMULATE_LABELS_H_
#define SCANFORGE_TOOLS_SIMULATE_LABELS_H_

#include <cstdint>

#include "absl/strings/string_view.h"

namespace scanforge::simulate {

// Ground-truth class of a simulated surface: stored per triangle, written per point. The values
// are part of the labels.bin format (README.md), so new labels are appended, never renumbered.
enum class Label : uint8_t {
  kUnlabelled = 0,  // never written: zeroed memory must not read as floor
  kFloor = 1,
  kRamp = 2,  // part of the floor surface (FloorHeight covers it), only steeper than the slab
  kWall = 3,
  kColumn = 4,
  kCeiling = 5,
  kRack = 6,       // uprights, beams, frame braces
  kPallet = 7,     // pallets and their loads, in racks or on the floor
  kMezzanine = 8,  // deck, posts, railings, stairs
  kDock = 9,       // loading-dock platform
  kTruckBed = 10,  // trailer at the dock: bed, box, wheels
  kClutter = 11,
  kMovingObject = 12,  // people and forklifts, each present in one scan only
  // Not surfaces but scanner artefacts (ScannerOptions): a return blended from two surfaces, and
  // a spurious return at a random range. Labels of their own, because a point between two
  // surfaces is neither, and an evaluation must be able to count them apart.
  kMixedPixel = 13,
  kOutlier = 14,
};
inline constexpr int kLabelCount = 15;

// Lower-case name used in JSON files ("floor", "truck_bed", ...).
absl::string_view LabelName(Label label);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_LABELS_H_
