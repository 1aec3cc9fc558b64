#include "common/raster/png_encoder.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <vector>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace scanforge {
namespace {

struct EncodeState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::vector<png_bytep> rows;
  std::string out;
  char error_message[256] = {};
};

void OnError(png_structp png, png_const_charp message) {
  auto* state = static_cast<EncodeState*>(png_get_error_ptr(png));
  std::snprintf(state->error_message, sizeof(state->error_message), "%s", message);
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

void Append(png_structp png, png_bytep data, size_t size) {
  static_cast<EncodeState*>(png_get_io_ptr(png))->out.append(reinterpret_cast<char*>(data), size);
}

void Flush(png_structp) {}

// libpng reports errors by longjmp: the jump lands here, in a frame with nothing to destroy.
bool Encode(EncodeState* state, const PngPixels& pixels, const PngEncoderOptions& options) {
  if (setjmp(png_jmpbuf(state->png))) return false;
  png_set_write_fn(state->png, state, Append, Flush);
  const bool alpha = pixels.order == PngPixels::Order::kRgba;
  png_set_IHDR(state->png, state->info, pixels.width, pixels.height, 8,
               alpha ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(state->png, options.compression_level);
  if (options.run_length) png_set_compression_strategy(state->png, Z_RLE);
  png_set_rows(state->png, state->info, state->rows.data());
  const int transforms =
      pixels.order == PngPixels::Order::kBgr ? PNG_TRANSFORM_BGR : PNG_TRANSFORM_IDENTITY;
  png_write_png(state->png, state->info, transforms, nullptr);
  return true;
}

}  // namespace

absl::StatusOr<std::string> EncodePng(const PngPixels& pixels, const PngEncoderOptions& options) {
  const size_t row_bytes =
      static_cast<size_t>(pixels.width) * (pixels.order == PngPixels::Order::kRgba ? 4 : 3);
  if (pixels.width <= 0 || pixels.height <= 0 || pixels.data == nullptr ||
      pixels.stride < row_bytes) {
    return absl::InvalidArgumentError(
        absl::StrCat("EncodePng: ", pixels.width, " x ", pixels.height, " pixels with rows ",
                     pixels.stride, " bytes apart (need ", row_bytes, ")"));
  }
  if (options.compression_level < 0 || options.compression_level > 9) {
    return absl::InvalidArgumentError(
        absl::StrCat("EncodePng: compression level ", options.compression_level, " not in 0-9"));
  }
  EncodeState state;
  state.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, OnError, OnWarning);
  if (state.png == nullptr) return absl::ResourceExhaustedError("cannot start a PNG encoder");
  state.info = png_create_info_struct(state.png);
  state.rows.reserve(pixels.height);
  for (int y = 0; y < pixels.height; ++y) {
    // libpng takes non-const rows but only reads them when writing.
    state.rows.push_back(const_cast<png_bytep>(pixels.data) +
                         static_cast<size_t>(y) * pixels.stride);
  }
  const bool ok = state.info != nullptr && Encode(&state, pixels, options);
  png_destroy_write_struct(&state.png, state.info != nullptr ? &state.info : nullptr);
  if (!ok) return absl::InternalError(absl::StrCat("PNG encoding: ", state.error_message));
  return std::move(state.out);
}

}  // namespace scanforge
