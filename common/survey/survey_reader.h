#ifndef SCANFORGE_COMMON_SURVEY_SURVEY_READER_H_
#define SCANFORGE_COMMON_SURVEY_SURVEY_READER_H_

#include <string>
#include <vector>

#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "common/points/point_block.h"
#include "common/store/store.h"
#include "common/survey/point_mask.h"
#include "common/survey/tile_block.h"
#include "common/survey/tile_key.h"
#include "scanforge/v1/survey.pb.h"

namespace scanforge {

// Called with each stored block: the scan it belongs to and its points in world coordinates.
using TileBlockVisitor = absl::FunctionRef<absl::Status(uint32_t scan, const PointBlock& points)>;

// Which of the survey's exclusions (common/survey/README.md) a reader leaves in.
struct SurveyReadOptions {
  // Points cleaning records remove (an export that classifies them, tests).
  bool keep_cleaned = false;
  // Points of the moving-objects record: the floor plan job, which makes that record, must see
  // them to find them again.
  bool keep_moving = false;
};

// Reads a committed survey tile by tile, the way every service consumes one: only the tiles it
// needs (with a halo where a neighbourhood is), block by block, never the whole survey. The
// points the survey's exclusions drop are not yielded, so every service honours cleaning and
// moving objects without code of its own.
//
// Integrity: the store does not verify its own checksums on tile scans (rocks_database.cc);
// each block's checksums (tile_block.h) cover its bytes, a block without them is read again
// with the store's verified, and the blocks and points a tile or scan yields are checked
// against its summary or record, so a lost or damaged block is DATA_LOSS, never points quietly
// missing.
class SurveyReader {
 public:
  static absl::StatusOr<SurveyReader> Open(Store* store, absl::string_view survey_id,
                                           const SurveyReadOptions& options = {});

  const v1::SurveyRecord& record() const { return record_; }
  absl::StatusOr<v1::ScanRecord> Scan(uint32_t index) const;
  // The survey's exclusions, whether or not this reader applies them.
  const PointMask& mask() const { return mask_; }

  // Every tile of the survey, in key order.
  std::vector<TileCoord> Tiles() const;
  // The survey's tiles that intersect [min, max] grown by `halo` metres, in key order.
  std::vector<TileCoord> TilesIn(double min_x, double min_y, double max_x, double max_y,
                                 double halo = 0) const;
  // Every block of one tile, scan by scan, less the excluded points; `columns`: which of each
  // block's columns are decoded (the coordinates alone cost half as much).
  absl::Status ReadTile(TileCoord tile, TileBlockVisitor visit,
                        TileColumns columns = TileColumns::kAll) const;
  // Every block of one scan, tile by tile, less the excluded points.
  absl::Status ReadScan(uint32_t scan,
                        absl::FunctionRef<absl::Status(const PointBlock&)> visit) const;

 private:
  SurveyReader(Store* store, v1::SurveyRecord record, PointMask mask, SurveyReadOptions options)
      : store_(store), record_(std::move(record)), mask_(std::move(mask)), options_(options) {}
  // What a range held, for checking it against the survey's records.
  struct RangeCount {
    uint64_t blocks = 0, points = 0;
  };
  absl::Status ReadRange(const std::string& begin, const std::string& end, TileCoord tile,
                         TileColumns columns, TileBlockVisitor visit, RangeCount* count) const;
  // `points` less what this reader drops: `points` itself when nothing is, else `*kept`.
  const PointBlock& Filter(uint32_t scan, TileCoord tile, const PointBlock& points,
                           PointBlock* kept) const;

  Store* store_;
  v1::SurveyRecord record_;
  PointMask mask_;
  SurveyReadOptions options_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_SURVEY_READER_H_
