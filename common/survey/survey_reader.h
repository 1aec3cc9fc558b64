#ifndef SCANFORGE_COMMON_SURVEY_SURVEY_READER_H_
#define SCANFORGE_COMMON_SURVEY_SURVEY_READER_H_

#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "common/points/point_block.h"
#include "common/store/store.h"
#include "common/survey/tile_key.h"
#include "scanforge/v1/survey.pb.h"

namespace scanforge {

// Called with each stored block: the scan it belongs to and its points in world coordinates.
using TileBlockVisitor = absl::FunctionRef<absl::Status(uint32_t scan, const PointBlock& points)>;

// Reads a committed survey tile by tile, the way every service consumes one: only the tiles it
// needs (with a halo where a neighbourhood is), block by block, never the whole survey.
class SurveyReader {
 public:
  static absl::StatusOr<SurveyReader> Open(Store* store, absl::string_view survey_id);

  const v1::SurveyRecord& record() const { return record_; }
  absl::StatusOr<v1::ScanRecord> Scan(uint32_t index) const;

  // Every tile of the survey, in key order.
  std::vector<TileCoord> Tiles() const;
  // The survey's tiles that intersect [min, max] grown by `halo` metres, in key order.
  std::vector<TileCoord> TilesIn(double min_x, double min_y, double max_x, double max_y,
                                 double halo = 0) const;
  // Every block of one tile, scan by scan.
  absl::Status ReadTile(TileCoord tile, TileBlockVisitor visit) const;
  // Every block of one scan, tile by tile.
  absl::Status ReadScan(uint32_t scan,
                        absl::FunctionRef<absl::Status(const PointBlock&)> visit) const;

 private:
  SurveyReader(Store* store, v1::SurveyRecord record) : store_(store), record_(std::move(record)) {}
  absl::Status ReadRange(const std::string& begin, const std::string& end, TileCoord tile,
                         TileBlockVisitor visit) const;

  Store* store_;
  v1::SurveyRecord record_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_SURVEY_READER_H_
