#include "common/survey/tile_key.h"

#include "absl/base/internal/endian.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

void AppendU32(std::string* out, uint32_t value) {
  char be[4];
  absl::big_endian::Store32(be, value);
  out->append(be, 4);
}

uint32_t Flip(int32_t value) { return static_cast<uint32_t>(value) ^ 0x80000000u; }

}  // namespace

std::string GenerationPrefix(absl::string_view survey_id, absl::string_view generation) {
  return absl::StrCat(survey_id, "/", generation, "/");
}

std::string TilePrefix(absl::string_view survey_id, absl::string_view generation, TileCoord tile) {
  std::string key = GenerationPrefix(survey_id, generation);
  AppendU32(&key, Flip(tile.tx));
  AppendU32(&key, Flip(tile.ty));
  return key;
}

std::string TileScanPrefix(absl::string_view survey_id, absl::string_view generation,
                           TileCoord tile, uint32_t scan) {
  std::string key = TilePrefix(survey_id, generation, tile);
  AppendU32(&key, scan);
  return key;
}

std::string EncodeTileBlockKey(absl::string_view survey_id, absl::string_view generation,
                               const TileBlockKey& key) {
  std::string out = TileScanPrefix(survey_id, generation, key.tile, key.scan);
  AppendU32(&out, key.block);
  out.push_back(static_cast<char>(key.part));
  return out;
}

std::optional<TileBlockKey> DecodeTileBlockKey(absl::string_view key, size_t prefix_size) {
  if (key.size() != prefix_size + 17) return std::nullopt;
  const char* p = key.data() + prefix_size;
  TileBlockKey out;
  out.tile.tx = static_cast<int32_t>(absl::big_endian::Load32(p) ^ 0x80000000u);
  out.tile.ty = static_cast<int32_t>(absl::big_endian::Load32(p + 4) ^ 0x80000000u);
  out.scan = absl::big_endian::Load32(p + 8);
  out.block = absl::big_endian::Load32(p + 12);
  if (p[16] != 'p' && p[16] != 'f') return std::nullopt;
  out.part = static_cast<TilePart>(p[16]);
  return out;
}

}  // namespace scanforge
