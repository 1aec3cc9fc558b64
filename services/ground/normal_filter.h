#ifndef SCANFORGE_SERVICES_GROUND_NORMAL_FILTER_H_
#define SCANFORGE_SERVICES_GROUND_NORMAL_FILTER_H_

#include <cstdint>

#include "services/ground/tile_bits.h"
#include "services/ground/tile_window.h"

namespace scanforge {

struct NormalFilterOptions {
  double radius = 0.05;
  double max_angle_rad = 0;  // θ_max (3.8)
  // Surfaces leaning more than this but at most max_angle_rad are kept as sloped (a ramp's):
  // only they let the region grow step as steeply as the floor's slope. At or above
  // max_angle_rad, or 0: no surface is sloped.
  double level_angle_rad = 0;
  int min_neighbours = 5;
  // Noise allowance (m) of the crease refit: neighbours this far above or below the level cone
  // still count as level.
  double crease_margin = 0.002;
};

struct NormalFilterCounts {
  uint64_t kept = 0;
  uint64_t dropped = 0;
  uint64_t without_normal = 0;  // too few or collinear neighbours: kept, for the region grow
  uint64_t creases = 0;  // of `kept`: level once the points of an adjoining wall were left out
  uint64_t sloped = 0;   // of `kept`: leaning past level_angle_rad
};

// Phase 4 (thesis §3.3.3) for the window's centre tile: sets `keep` for each candidate whose
// local plane (a fit over `radius`, across the tile border) leans at most θ_max from z. A point
// whose fit leans more is refitted over the neighbours within θ_max of level (a robust fit at
// creases: floor next to a wall, a box, a rack foot) before it is dropped.
// `sloped` gets the kept candidates whose plane leans past level_angle_rad; a crease point is
// never sloped (its neighbours beside it are what it is level with).
NormalFilterCounts FilterNormals(const TileWindow& window, const NormalFilterOptions& options,
                                 TileBits& keep, TileBits& sloped);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_NORMAL_FILTER_H_
