#include "common/survey/survey_reader.h"

#include "absl/strings/str_cat.h"
#include "common/survey/survey_writer.h"

namespace scanforge {
namespace {

void AppendPoint(const PointBlock& from, size_t i, PointBlock& to) {
  to.x.push_back(from.x[i]);
  to.y.push_back(from.y[i]);
  to.z.push_back(from.z[i]);
  if (from.has(kFieldIntensity)) to.intensity.push_back(from.intensity[i]);
  if (from.has(kFieldColor)) {
    to.red.push_back(from.red[i]);
    to.green.push_back(from.green[i]);
    to.blue.push_back(from.blue[i]);
  }
  if (from.has(kFieldRowColumn)) {
    to.row.push_back(from.row[i]);
    to.column.push_back(from.column[i]);
  }
  if (from.has(kFieldClassification)) to.classification.push_back(from.classification[i]);
}

}  // namespace

absl::StatusOr<SurveyReader> SurveyReader::Open(Store* store, absl::string_view survey_id,
                                                const SurveyReadOptions& options) {
  absl::StatusOr<std::optional<std::string>> value = store->Get(Family::kSurveys, survey_id);
  if (!value.ok()) return value.status();
  if (!value->has_value()) return absl::NotFoundError(absl::StrCat("no survey ", survey_id));
  v1::SurveyRecord record;
  if (!record.ParseFromString(**value)) {
    return absl::DataLossError(absl::StrCat("survey ", survey_id, ": corrupt record"));
  }
  absl::StatusOr<PointMask> mask = PointMask::Load(*store, survey_id);
  if (!mask.ok()) return mask.status();
  return SurveyReader(store, std::move(record), *std::move(mask), options);
}

const PointBlock& SurveyReader::Filter(uint32_t scan, TileCoord tile, const PointBlock& points,
                                       PointBlock* kept) const {
  if (options_.keep_cleaned && options_.keep_moving) return points;
  const double size = record_.tile_size();
  const Eigen::Vector2d low(tile.tx * size, tile.ty * size);
  if (!mask_.MayExclude(scan, low, low + Eigen::Vector2d::Constant(size))) return points;
  auto dropped = [&](size_t i) {
    switch (mask_.Classify(scan, points.x[i], points.y[i], points.z[i])) {
      case Exclusion::kNone:
        return false;
      case Exclusion::kCleaned:
        return !options_.keep_cleaned;
      case Exclusion::kMoving:
        return !options_.keep_moving;
    }
    return false;
  };
  size_t first = 0;
  while (first < points.size() && !dropped(first)) ++first;
  if (first == points.size()) return points;
  kept->Reset(points.fields);
  kept->Reserve(points.size());
  for (size_t i = 0; i < first; ++i) AppendPoint(points, i, *kept);
  for (size_t i = first + 1; i < points.size(); ++i) {
    if (!dropped(i)) AppendPoint(points, i, *kept);
  }
  return *kept;
}

absl::StatusOr<v1::ScanRecord> SurveyReader::Scan(uint32_t index) const {
  absl::StatusOr<std::optional<std::string>> value =
      store_->Get(Family::kScans, ScanRecordKey(record_.id(), record_.generation(), index));
  if (!value.ok()) return value.status();
  if (!value->has_value()) {
    return absl::NotFoundError(absl::StrCat("survey ", record_.id(), " has no scan ", index));
  }
  v1::ScanRecord scan;
  if (!scan.ParseFromString(**value)) {
    return absl::DataLossError(absl::StrCat("survey ", record_.id(), ": corrupt scan ", index));
  }
  return scan;
}

std::vector<TileCoord> SurveyReader::Tiles() const {
  std::vector<TileCoord> tiles;
  for (const v1::TileSummary& tile : record_.tiles()) tiles.push_back({tile.tx(), tile.ty()});
  return tiles;
}

std::vector<TileCoord> SurveyReader::TilesIn(double min_x, double min_y, double max_x, double max_y,
                                             double halo) const {
  const double size = record_.tile_size();
  const TileCoord low = TileOf(min_x - halo, min_y - halo, size);
  const TileCoord high = TileOf(max_x + halo, max_y + halo, size);
  std::vector<TileCoord> tiles;
  for (const v1::TileSummary& tile : record_.tiles()) {
    if (tile.tx() >= low.tx && tile.tx() <= high.tx && tile.ty() >= low.ty &&
        tile.ty() <= high.ty) {
      tiles.push_back(TileCoord{tile.tx(), tile.ty()});
    }
  }
  return tiles;
}

absl::Status SurveyReader::ReadRange(const std::string& begin, const std::string& end,
                                     TileCoord tile, TileColumns columns, TileBlockVisitor visit,
                                     RangeCount* count) const {
  const size_t prefix = GenerationPrefix(record_.id(), record_.generation()).size();
  const Eigen::Vector3d origin(tile.tx * record_.tile_size(), tile.ty * record_.tile_size(), 0);
  absl::Status visit_status;
  absl::Status status =
      store_->Scan(Family::kTiles, begin, end, [&](absl::string_view key, absl::string_view value) {
        std::optional<TileBlockKey> parsed = DecodeTileBlockKey(key, prefix);
        if (!parsed.has_value() || parsed->part != TilePart::kPoints) return true;
        const std::string what = absl::StrCat("survey ", record_.id(), " tile ", tile.tx, ",",
                                              tile.ty, " block ", parsed->block);
        // The scan did not verify the store's checksums: a block without its own is read again.
        std::optional<std::string> verified;
        if (!TileBlockSelfChecked(value)) {
          absl::StatusOr<std::optional<std::string>> again = store_->Get(Family::kTiles, key);
          if (!again.ok() || !again->has_value()) {
            visit_status =
                again.ok() ? absl::DataLossError(absl::StrCat(what, ": vanished")) : again.status();
            return false;
          }
          verified = **std::move(again);
        }
        absl::StatusOr<PointBlock> points =
            DecodeTileBlock(verified.has_value() ? *verified : value, origin, what, columns);
        if (!points.ok()) {
          visit_status = points.status();
          return false;
        }
        ++count->blocks;
        count->points += points->size();
        PointBlock kept;
        const PointBlock& yielded = Filter(parsed->scan, tile, *points, &kept);
        // A block cleaned away entirely is not there for the services.
        if (yielded.size() > 0) visit_status = visit(parsed->scan, yielded);
        return visit_status.ok();
      });
  if (!status.ok()) return status;
  return visit_status;
}

absl::Status SurveyReader::ReadTile(TileCoord tile, TileBlockVisitor visit,
                                    TileColumns columns) const {
  const std::string begin = TilePrefix(record_.id(), record_.generation(), tile);
  RangeCount count;
  if (absl::Status s = ReadRange(begin, PrefixEnd(begin), tile, columns, visit, &count); !s.ok()) {
    return s;
  }
  RangeCount expected;
  for (const v1::TileSummary& summary : record_.tiles()) {
    if (summary.tx() == tile.tx && summary.ty() == tile.ty) {
      expected = {summary.blocks(), summary.point_count()};
    }
  }
  if (count.blocks != expected.blocks || count.points != expected.points) {
    return absl::DataLossError(absl::StrCat("survey ", record_.id(), " tile ", tile.tx, ",",
                                            tile.ty, ": stored blocks hold ", count.blocks,
                                            " blocks and ", count.points, " points, its summary ",
                                            expected.blocks, " and ", expected.points));
  }
  return absl::OkStatus();
}

absl::Status SurveyReader::ReadScan(
    uint32_t scan, absl::FunctionRef<absl::Status(const PointBlock&)> visit) const {
  absl::StatusOr<v1::ScanRecord> record = Scan(scan);
  if (!record.ok()) return record.status();
  RangeCount count;
  for (const v1::TileSummary& summary : record_.tiles()) {
    const TileCoord tile{summary.tx(), summary.ty()};
    const std::string begin = TileScanPrefix(record_.id(), record_.generation(), tile, scan);
    absl::Status status = ReadRange(
        begin, PrefixEnd(begin), tile, TileColumns::kAll,
        [&](uint32_t, const PointBlock& points) { return visit(points); }, &count);
    if (!status.ok()) return status;
  }
  if (count.points != record->point_count()) {
    return absl::DataLossError(absl::StrCat("survey ", record_.id(), " scan ", scan,
                                            ": stored blocks hold ", count.points,
                                            " points, its record ", record->point_count()));
  }
  return absl::OkStatus();
}

}  // namespace scanforge
