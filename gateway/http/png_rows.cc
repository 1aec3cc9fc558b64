#include "gateway/http/png_rows.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>

#include "absl/strings/str_cat.h"

namespace scanforge::http {

struct PngRowReader::State {
  png_structp png = nullptr;
  png_infop info = nullptr;
  HeaderFn header;
  RowFn row;
  absl::Status status;  // the first error of a callback or of libpng
  int height = 0;
  int rows = 0;
  bool done = false;
  char error_message[256] = {};
};

namespace {

void OnError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngRowReader::State*>(png_get_error_ptr(png));
  std::snprintf(state->error_message, sizeof(state->error_message), "%s", message);
  png_longjmp(png, 1);
}

void OnWarning(png_structp, png_const_charp) {}

void OnInfo(png_structp png, png_infop info) {
  auto* state = static_cast<PngRowReader::State*>(png_get_progressive_ptr(png));
  if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) {
    state->status = absl::UnimplementedError("interlaced PNG maps are not tiled");
    return;
  }
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_add_alpha(png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  state->height = static_cast<int>(png_get_image_height(png, info));
  state->status = state->header(static_cast<int>(png_get_image_width(png, info)), state->height);
}

void OnRow(png_structp png, png_bytep row, png_uint_32 y, int) {
  auto* state = static_cast<PngRowReader::State*>(png_get_progressive_ptr(png));
  if (!state->status.ok() || row == nullptr) return;
  const size_t bytes = png_get_rowbytes(png, state->info);
  state->status = state->row(static_cast<int>(y), absl::Span<const uint8_t>(row, bytes));
  ++state->rows;
}

void OnEnd(png_structp png, png_infop) {
  static_cast<PngRowReader::State*>(png_get_progressive_ptr(png))->done = true;
}

// libpng reports errors by longjmp: the jump lands here, in a frame with nothing to destroy.
bool ProcessData(PngRowReader::State* state, png_bytep data, size_t size) {
  if (setjmp(png_jmpbuf(state->png))) return false;
  png_process_data(state->png, state->info, data, size);
  return true;
}

}  // namespace

absl::StatusOr<std::unique_ptr<PngRowReader>> PngRowReader::Create(HeaderFn header, RowFn row) {
  std::unique_ptr<PngRowReader> reader(new PngRowReader());
  reader->state_ = std::make_unique<State>();
  State* state = reader->state_.get();
  state->header = std::move(header);
  state->row = std::move(row);
  state->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, state, OnError, OnWarning);
  if (state->png == nullptr) return absl::ResourceExhaustedError("cannot start a PNG decoder");
  state->info = png_create_info_struct(state->png);
  if (state->info == nullptr) return absl::ResourceExhaustedError("cannot start a PNG decoder");
  png_set_progressive_read_fn(state->png, state, OnInfo, OnRow, OnEnd);
  return reader;
}

PngRowReader::~PngRowReader() {
  if (state_ != nullptr && state_->png != nullptr) {
    png_destroy_read_struct(&state_->png, state_->info != nullptr ? &state_->info : nullptr,
                            nullptr);
  }
}

absl::Status PngRowReader::Feed(absl::string_view data) {
  if (!state_->status.ok()) return state_->status;
  // libpng takes a non-const pointer but only reads the bytes.
  auto* bytes = reinterpret_cast<png_bytep>(const_cast<char*>(data.data()));
  if (!ProcessData(state_.get(), bytes, data.size())) {
    return absl::InvalidArgumentError(absl::StrCat("not a readable PNG: ", state_->error_message));
  }
  return state_->status;
}

absl::Status PngRowReader::Finish() {
  if (!state_->status.ok()) return state_->status;
  if (!state_->done || state_->rows != state_->height) {
    return absl::DataLossError(
        absl::StrCat("the PNG ended after ", state_->rows, " of ", state_->height, " rows"));
  }
  return absl::OkStatus();
}

}  // namespace scanforge::http
