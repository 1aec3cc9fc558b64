#ifndef SCANFORGE_SERVICES_GROUND_GROUND_TILES_H_
#define SCANFORGE_SERVICES_GROUND_GROUND_TILES_H_

#include <map>
#include <memory>
#include <vector>

#include "common/survey/tile_key.h"
#include "services/ground/tile_bits.h"

namespace scanforge {

// What the phases after the down-sampling know of each tile's candidates, kept in memory for
// the whole survey: two bits per candidate (the candidates themselves live in CandidateCache).
struct GroundTileState {
  TileCoord coord;
  TileBits keep;    // passed the normal filter (phase 4)
  TileBits sloped;  // of keep: on a surface leaning past the thesis's θ_max (a ramp's)
  TileBits member;  // in the ground region R (phase 5, ξ of 3.11)
  // The candidates' xy extent (world), so the height grid is framed without a pass over them.
  double min_x = 0, min_y = 0, max_x = 0, max_y = 0;
};

class GroundTiles {
 public:
  GroundTileState& Add(TileCoord coord, size_t candidates) {
    auto state = std::make_unique<GroundTileState>();
    state->coord = coord;
    state->keep = TileBits(candidates);
    state->sloped = TileBits(candidates);
    state->member = TileBits(candidates);
    GroundTileState& ref = *state;
    index_[coord] = states_.size();
    states_.push_back(std::move(state));
    return ref;
  }
  // nullptr when the tile has no candidates.
  GroundTileState* Find(TileCoord coord) const {
    auto it = index_.find(coord);
    return it == index_.end() ? nullptr : states_[it->second].get();
  }
  const std::vector<std::unique_ptr<GroundTileState>>& all() const { return states_; }

 private:
  std::map<TileCoord, size_t> index_;
  std::vector<std::unique_ptr<GroundTileState>> states_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_GROUND_TILES_H_
