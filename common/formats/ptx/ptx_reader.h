#ifndef SCANFORGE_COMMON_FORMATS_PTX_PTX_READER_H_
#define SCANFORGE_COMMON_FORMATS_PTX_PTX_READER_H_

// PTX, Leica's ASCII exchange format: any number of gridded scans, one after the other:
//
//   columns                  one integer
//   rows                     one integer
//   px py pz                 scanner position  } in Cyclone's registration frame (see below)
//   ax ay az                 scanner axis X    }
//   bx by bz                 scanner axis Y    }
//   cx cy cz                 scanner axis Z    }
//   m00 m01 m02 m03          4x4 transform, row-vector convention:
//   m10 m11 m12 m13            [X Y Z 1] = [x y z 1] * M,
//   m20 m21 m22 m23            so M = | R^T 0 |  where world = R * scan + t:
//   m30 m31 m32 m33                   | t^T 1 |  rows 0-2 are the world directions of the
//                                                scan's axes, row 3 the scanner's world position
//   x y z intensity [r g b]  columns x rows points in the scan's own frame, column by column
//                            (row index fastest); "0 0 0 ..." marks a cell with no return
//
// ScanInfo from each section:
// - pose: from the 4x4 (rotation as a quaternion); a matrix that is not a rotation and translation
//   within kPtxRigidTolerance is rejected.
// - origin: the 4x4's translation. The scanner is at its own frame's origin, and the 4x4 is what
//   maps that frame to the world the points are read into. The position and axes lines are checked
//   for syntax only: Leica documents them as the scanner pose after registration, before any user
//   coordinate system that the 4x4 may add, so they match the 4x4 only when there is none.
// - point_count: unset. The header gives the grid size (rows x columns, an upper bound) but not
//   how many cells are placeholders, which is only known once every line has been read.
// - fields: intensity (which must be in [0, 1]), row/column (from the place in the grid), colour
//   when the scan's points have 7 values.
//
// Placeholders ("0 0 0", "0 0 0 i" or "0 0 0 i r g b") are skipped, not returned as points; a
// real point exactly at the scanner cannot be told from one. Every real point of a scan has the
// same number of values (4 or 7), decided by its first real point.
//
// Errors name the input and the line: "scan.ptx: line 17: ...".

#include <cstdint>
#include <memory>

#include "absl/status/statusor.h"
#include "common/formats/byte_source.h"
#include "common/formats/point_reader.h"

namespace scanforge {

// Grid sizes the reader accepts. A dimension over kPtxMaxDimension is only credible for a
// single-row (or single-column) list of points, how unstructured clouds are written.
inline constexpr int64_t kPtxMaxDimension = 1'000'000;
inline constexpr int64_t kPtxMaxPoints = 1'000'000'000;
// How far the 4x4's rotation part may be from orthonormal (largest entry of M * M^T - I). Files
// print matrices with about 6 decimals (errors near 1e-6); 1e-4 rejects a scale off by 5e-5 or
// more, 5 mm at 100 m.
inline constexpr double kPtxRigidTolerance = 1e-4;

absl::StatusOr<std::unique_ptr<PointReader>> OpenPtxReader(std::unique_ptr<ByteSource> source);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_FORMATS_PTX_PTX_READER_H_
