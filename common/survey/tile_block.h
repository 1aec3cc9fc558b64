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
// intensity, 8-bit colour, int32 row/column, ASPRS class, zstd-compressed as a whole.
//
//   "SFTB" u8 version u32 count u32 fields | zstd( x[] y[] z[] | intensity[] | r[] g[] b[] |
//   row[] col[] | class[] )
std::string EncodeTileBlock(const PointBlock& world_points, const Eigen::Vector3d& tile_origin);
// World coordinates again; DATA_LOSS naming `what` when the bytes are not a tile block.
absl::StatusOr<PointBlock> DecodeTileBlock(absl::string_view bytes,
                                           const Eigen::Vector3d& tile_origin,
                                           absl::string_view what);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_TILE_BLOCK_H_
