#ifndef SCANFORGE_COMMON_SURVEY_TILE_KEY_H_
#define SCANFORGE_COMMON_SURVEY_TILE_KEY_H_

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

#include "absl/strings/string_view.h"

namespace scanforge {

// A cell of the survey's regular xy grid; tile (tx, ty) covers
// [tx * size, (tx + 1) * size) x [ty * size, (ty + 1) * size).
struct TileCoord {
  int32_t tx = 0;
  int32_t ty = 0;
  bool operator==(const TileCoord&) const = default;
  auto operator<=>(const TileCoord&) const = default;
};

inline TileCoord TileOf(double x, double y, double tile_size) {
  return TileCoord{static_cast<int32_t>(std::floor(x / tile_size)),
                   static_cast<int32_t>(std::floor(y / tile_size))};
}

// What a key in the tiles family holds.
enum class TilePart : char { kPoints = 'p', kFlags = 'f' };

// Key layout of the tiles family, ordered so that a prefix scan yields one survey generation,
// one tile, or one scan of one tile:
//   <survey>/<generation>/ tx ty scan block part
// with tx, ty as sign-flipped big-endian int32 (so negative tiles sort first) and scan, block as
// big-endian uint32.
struct TileBlockKey {
  TileCoord tile;
  uint32_t scan = 0;
  uint32_t block = 0;
  TilePart part = TilePart::kPoints;
};

std::string GenerationPrefix(absl::string_view survey_id, absl::string_view generation);
std::string TilePrefix(absl::string_view survey_id, absl::string_view generation, TileCoord tile);
std::string TileScanPrefix(absl::string_view survey_id, absl::string_view generation,
                           TileCoord tile, uint32_t scan);
std::string EncodeTileBlockKey(absl::string_view survey_id, absl::string_view generation,
                               const TileBlockKey& key);
// The parts after the generation prefix; nullopt when `key` is not a tile block key.
std::optional<TileBlockKey> DecodeTileBlockKey(absl::string_view key, size_t prefix_size);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_TILE_KEY_H_
