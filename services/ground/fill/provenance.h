#ifndef SCANFORGE_SERVICES_GROUND_FILL_PROVENANCE_H_
#define SCANFORGE_SERVICES_GROUND_FILL_PROVENANCE_H_

#include <cstdint>

namespace scanforge {

// Where a cell of the filled height grid got its height: the bytes of height_grid_provenance.u8.
enum GridProvenance : uint8_t {
  kProvenanceNoData = 0,
  // A ground point fell in the cell.
  kProvenanceMeasured = 1,
  // Filled inside a gap no wider than max_gap_width_m: a cell that a closing of the measured cells
  // with a disk of max_gap_width_m / 2 covers (scan-line gaps, a station's blind disk, shadows).
  kProvenanceInterpolated = 2,
  // Filled inside an enclosed gap, where it is wider than max_gap_width_m.
  kProvenanceFilled = 3,
};

// A cell's code from whether it held data before the fill, holds a height after it, and lies in
// the closing.
inline GridProvenance ProvenanceOf(bool measured, bool has_height, bool narrow) {
  if (measured) return kProvenanceMeasured;
  if (!has_height) return kProvenanceNoData;
  return narrow ? kProvenanceInterpolated : kProvenanceFilled;
}

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_FILL_PROVENANCE_H_
