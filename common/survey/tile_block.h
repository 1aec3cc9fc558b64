#ifndef SCANFORGE_COMMON_SURVEY_TILE_BLOCK_H_
#define SCANFORGE_COMMON_SURVEY_TILE_BLOCK_H_

#include <Eigen/Core>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "common/points/point_block.h"

namespace scanforge {

// The stored form of a block of one scan's points in one tile: columns of float32 offsets from
// the tile origin (micrometre precision over a 10 m tile, half the bytes of doubles), uint16
// intensity, 8-bit colour, int32 row/column, ASPRS class. The coordinates and the attributes are
// two zstd frames, each with its content checksum (XXH64), so a reader that needs only the
// coordinates decompresses only theirs and still has every byte it uses checked:
//
//   "SFTB" u8 version=2 u32 count u32 fields u32 coordinate_frame_bytes |
//   zstd( x[] y[] z[] ) | zstd( u32 fields | intensity[] | r[] g[] b[] | row[] col[] | class[] )
//
// Version 1, written before the checksums (no coordinate_frame_bytes, all the columns in one
// frame without a checksum), is still read.
std::string EncodeTileBlock(const PointBlock& world_points, const Eigen::Vector3d& tile_origin);

// Which columns a decode fills: all the block has, or x, y, z only (`fields` 0).
enum class TileColumns { kAll, kCoordinates };

// World coordinates again; DATA_LOSS naming `what` when the bytes are not a tile block or fail
// their checksum.
absl::StatusOr<PointBlock> DecodeTileBlock(absl::string_view bytes,
                                           const Eigen::Vector3d& tile_origin,
                                           absl::string_view what,
                                           TileColumns columns = TileColumns::kAll);

// Whether DecodeTileBlock checks every byte it uses of `bytes` (version 2 on): a reader that
// skips the store's own checksums must get the others from a checked read.
bool TileBlockSelfChecked(absl::string_view bytes);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_TILE_BLOCK_H_
