#ifndef SCANFORGE_SERVICES_GROUND_ANALYSIS_MAP_RENDER_H_
#define SCANFORGE_SERVICES_GROUND_ANALYSIS_MAP_RENDER_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "common/raster/grid_source.h"
#include "common/raster/height_grid.h"
#include "common/raster/map_layout.h"
#include "services/ground/analysis/deviation_regions.h"

namespace scanforge {

// The PNG deliverables of thesis §2.5.1, laid out as MapLayoutOptions describes.
//
// Every function here reads its raster a band of rows at a time and never holds the whole grid:
// a render holds the image and one band (width × the smallest multiple of cells_per_pixel that is
// at least 256 rows, 4 bytes a cell); a colour range holds one 256-row band and, for a quantile, a
// histogram of at most 2^20 bins (8 MB). A quantile is the lower edge of its histogram bin: 0.01 mm
// wide while the values span up to 2^20 × 0.01 mm ≈ 10.5 m, doubled as often as a wider span needs.
struct MapRenderOptions : MapLayoutOptions {
  // Height map: colour range in metres; unset ends take the min / max of the valid heights.
  std::optional<double> min_height_m;
  std::optional<double> max_height_m;
  // Deviation map: the scale spans ±deviation_range_mm; unset: ±(the deviation_percentile
  // quantile of |deviation| over the cells with data, to within one histogram bin), or ±1 mm for a
  // perfectly flat map.
  std::optional<double> deviation_range_mm;
  double deviation_percentile = 0.99;
  // Analysis map: cells with |deviation| > tolerance_m are drawn in out_of_tolerance_rgb; use the
  // tolerance the regions were found with.
  double tolerance_m = 0.003;

  std::array<uint8_t, 3> no_data_rgb = {220, 220, 220};
  std::array<uint8_t, 3> out_of_tolerance_rgb = {128, 0, 0};
  std::array<uint8_t, 3> region_box_rgb = {255, 0, 0};
};

// The colour range the deviation map uses: r metres for the scale −r…+r. Without
// deviation_range_mm, one pass over `deviation` for the quantile (to within one histogram bin).
absl::StatusOr<double> DeviationColorRangeM(const GridSource& deviation,
                                            const MapRenderOptions& options);

// A colour range (low, high) for absolute heights that a few stray cells do not stretch: the
// low_quantile and high_quantile of the cells with data (each at most one histogram bin below the
// value of rank floor(q × (n − 1))), in one pass. (0, 1) for a grid without data;
// high = low + 1 mm where the quantiles coincide. InvalidArgument unless
// 0 <= low_quantile <= high_quantile <= 1.
absl::StatusOr<std::pair<double, double>> HeightColorRange(const GridSource& heights,
                                                           double low_quantile,
                                                           double high_quantile);

// Height map: CoolToWarm over the height range, legend ticks in mm (absolute heights); an unset
// end of the range costs one more pass over `heights`. A pixel covering several cells shows their
// mean height. PNG bytes; InvalidArgument for an empty grid or invalid options.
absl::StatusOr<std::string> RenderHeightMap(const GridSource& heights,
                                            const MapRenderOptions& options = {});

// Deviation map (see DeviationMap): CoolToWarm over ±r, legend ticks in mm; without
// deviation_range_mm, r costs one more pass over `deviation`. A pixel covering several cells shows
// the one with the largest |deviation|, so downsampling never hides a bump.
absl::StatusOr<std::string> RenderDeviationMap(const GridSource& deviation,
                                               const MapRenderOptions& options = {});

// Ground analysis: white where the floor is within tolerance, out_of_tolerance_rgb where any
// covered cell exceeds it, no_data_rgb where no covered cell has data; each region boxed in
// region_box_rgb just outside its cells (the box's inner edge is the pixel row / column next to the
// region's outermost cells) with its id above the box.
absl::StatusOr<std::string> RenderAnalysisMap(const GridSource& deviation,
                                              const std::vector<DeviationRegion>& regions,
                                              const MapRenderOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_ANALYSIS_MAP_RENDER_H_
