#ifndef SCANFORGE_GATEWAY_HTTP_MAP_TILES_H_
#define SCANFORGE_GATEWAY_HTTP_MAP_TILES_H_

#include <string>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "common/store/blob_store.h"
#include "gateway/http/tile_pyramid.h"

namespace scanforge::http {

// PNG maps (blobs) served to the dashboard as tiles, so that a 20 000 x 20 000 height map is
// panned and zoomed without ever being sent, or decoded, whole. A blob's tiles are cut on the
// first request, streaming its chunks through the decoder, and kept in `cache_dir/<blob id>/`
// (a blob never changes; delete the folder to reclaim the space).
class MapTiles {
 public:
  MapTiles(BlobStore* blobs, std::string cache_dir)
      : blobs_(blobs), cache_dir_(std::move(cache_dir)) {}

  // The blob's levels, cutting its tiles if this is the first request. INVALID_ARGUMENT for a
  // blob that is not a PNG.
  absl::StatusOr<PyramidInfo> Info(const std::string& blob_id);
  // Tile (x, y) of `level` as PNG; NOT_FOUND outside the image.
  absl::StatusOr<std::string> Tile(const std::string& blob_id, int level, int x, int y);

  static constexpr int kTileSize = 256;

 private:
  absl::StatusOr<PyramidInfo> Build(const std::string& blob_id, const std::string& dir);

  BlobStore* const blobs_;
  const std::string cache_dir_;
  // One blob is cut at a time: it is a burst of CPU, and two requests of a new map's tiles
  // must not cut it twice.
  absl::Mutex build_mu_;
};

}  // namespace scanforge::http

#endif  // SCANFORGE_GATEWAY_HTTP_MAP_TILES_H_
