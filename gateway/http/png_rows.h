#ifndef SCANFORGE_GATEWAY_HTTP_PNG_ROWS_H_
#define SCANFORGE_GATEWAY_HTTP_PNG_ROWS_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/types/span.h"

namespace scanforge::http {

// Decodes a PNG fed in pieces of any size (a blob's chunks) and hands out its rows one at a
// time as 8-bit RGBA, so a 20 000 x 20 000 map is never held whole. Interlaced PNGs are refused
// (our maps are never interlaced; their rows would come in seven passes).
class PngRowReader {
 public:
  // `header(width, height)` once the size is known; `row(y, rgba)` for each row, top first.
  // An error from either stops the decode with it.
  using HeaderFn = std::function<absl::Status(int width, int height)>;
  using RowFn = std::function<absl::Status(int y, absl::Span<const uint8_t> rgba)>;

  static absl::StatusOr<std::unique_ptr<PngRowReader>> Create(HeaderFn header, RowFn row);
  ~PngRowReader();

  absl::Status Feed(absl::string_view data);
  // DATA_LOSS if the image ended early.
  absl::Status Finish();

  struct State;  // libpng's structures and the callbacks' state

 private:
  PngRowReader() = default;
  std::unique_ptr<State> state_;
};

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_PNG_ROWS_H_
