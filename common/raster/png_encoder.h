#ifndef SCANFORGE_COMMON_RASTER_PNG_ENCODER_H_
#define SCANFORGE_COMMON_RASTER_PNG_ENCODER_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "absl/status/statusor.h"

namespace scanforge {

// 8-bit pixels, rows `stride` bytes apart (a crop of a larger image has a stride wider than
// its rows).
struct PngPixels {
  enum class Order { kRgb, kBgr, kRgba };
  int width = 0;
  int height = 0;
  Order order = Order::kRgb;
  size_t stride = 0;
  const uint8_t* data = nullptr;
};

struct PngEncoderOptions {
  // zlib's level, 0 (store) to 9. Maps are written once per job and read by people: the fastest
  // level keeps them small enough, since most of a map is runs of one colour.
  int compression_level = 1;
  // zlib's run-length strategy: those runs are all it finds on maps, at a fraction of the cost.
  bool run_length = true;
};

// The pixels as a PNG file, with libpng: the process links no image-codec framework, so it
// starts without loading one (OpenCV's codecs pull in GDAL, DICOM and video libraries).
absl::StatusOr<std::string> EncodePng(const PngPixels& pixels,
                                      const PngEncoderOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_RASTER_PNG_ENCODER_H_
