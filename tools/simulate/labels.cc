#include "tools/simulate/labels.h"

#include <array>

namespace scanforge::simulate {

absl::string_view LabelName(Label label) {
  static constexpr std::array<absl::string_view, kLabelCount> kNames = {
      "unlabelled", "floor",   "ramp",          "wall",        "column",
      "ceiling",    "rack",    "pallet",        "mezzanine",   "dock",
      "truck_bed",  "clutter", "moving_object", "mixed_pixel", "outlier"};
  const auto index = static_cast<size_t>(label);
  return index < kNames.size() ? kNames[index] : "unknown";
}

}  // namespace scanforge::simulate
