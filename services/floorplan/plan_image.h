#ifndef SCANFORGE_SERVICES_FLOORPLAN_PLAN_IMAGE_H_
#define SCANFORGE_SERVICES_FLOORPLAN_PLAN_IMAGE_H_

#include <cstdint>
#include <vector>

#include "services/floorplan/column_rasters.h"
#include "services/floorplan/floorplan_options.h"

namespace scanforge {

// A binary image on the voxel columns (W × L, row-major, row 0 south): 1 occupied, 0 free.
struct BinaryImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;

  uint8_t at(int col, int row) const { return pixels[static_cast<size_t>(row) * width + col]; }
};

// Closes gaps narrower than `closing_m`, then fills the free regions (4-connected) smaller than
// `fill_m2` (§4.2.2: region filling [17]). `pixel_m` is the pixel's side.
void CloseAndFill(BinaryImage& image, double pixel_m, double closing_m, double fill_m2);

// S (§4.2.2): Ĥ binarised at b_th = structural_fraction · H, closed and filled.
BinaryImage StructuralElements(const ColumnRasters& rasters, const FloorplanOptions& options);

// P for height limit `limit` (index into rasters.height_limits), closed and filled: (4.2) with
// options.unknown = kStructural, P = M for kEmpty, P = M ∨ (H̃ < e_th ⌊(Δ_h − r_v) / r_v⌋) for
// kOccupied (§4.3's two simplified variants).
BinaryImage PlanImage(const ColumnRasters& rasters, size_t limit, const BinaryImage& structural,
                      const FloorplanOptions& options);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_PLAN_IMAGE_H_
