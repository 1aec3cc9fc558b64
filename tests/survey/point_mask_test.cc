// The per-point exclusions: cleaning records (polygon, z range, relative to a floor, KEEP against
// older REMOVEs, undo) and the moving-objects record drop exactly the points they name, from the
// records and through a SurveyReader on a real store; regions that are not regions are refused
// naming the field.
#include "common/survey/point_mask.h"

#include <set>

#include "common/survey/cleaning_records.h"
#include "common/survey/moving_voxels.h"
#include "common/survey/survey_reader.h"
#include "gtest/gtest.h"
#include "tests/survey/cleaning_fixtures.h"
#include "tests/testing/test_store.h"

namespace scanforge {
namespace {

v1::CleaningRecord UndoneVersion(v1::CleaningRecord record, int64_t version) {
  record.set_version(version);
  record.set_undone(true);
  return record;
}

TEST(PointMaskTest, EmptyWithoutRecords) {
  const PointMask mask = PointMask::Create({}, std::nullopt);
  EXPECT_TRUE(mask.empty());
  EXPECT_FALSE(mask.MayExclude(0, {-1e9, -1e9}, {1e9, 1e9}));
  EXPECT_EQ(mask.Classify(0, 1, 2, 3), Exclusion::kNone);
}

TEST(PointMaskTest, RemoveDropsThePolygonWithinItsHeights) {
  v1::CleaningRecord record = Box(1, 0, 0, 2, 1);
  record.set_z_min(0.5);
  record.set_z_max(1.5);
  const PointMask mask = PointMask::Create({record}, std::nullopt);
  EXPECT_EQ(mask.Classify(0, 1, 0.5, 1.0), Exclusion::kCleaned);
  EXPECT_EQ(mask.Classify(7, 1, 0.5, 0.5), Exclusion::kCleaned) << "z range is inclusive";
  EXPECT_EQ(mask.Classify(0, 1, 0.5, 1.6), Exclusion::kNone) << "above z_max";
  EXPECT_EQ(mask.Classify(0, 1, 0.5, 0.4), Exclusion::kNone) << "below z_min";
  EXPECT_EQ(mask.Classify(0, 2.1, 0.5, 1.0), Exclusion::kNone) << "outside in x";
  EXPECT_TRUE(mask.MayExclude(0, {1.5, 0.5}, {11.5, 10.5}));
  EXPECT_FALSE(mask.MayExclude(0, {10, 10}, {20, 20}));
}

TEST(PointMaskTest, ConcavePolygonFollowsItsNotch) {
  // A U: the notch between x 1..2 above y 1 is outside.
  v1::CleaningRecord record;
  record.set_id("c1");
  record.set_version(1);
  for (auto [x, y] : {std::pair{0.0, 0.0},
                      {3.0, 0.0},
                      {3.0, 3.0},
                      {2.0, 3.0},
                      {2.0, 1.0},
                      {1.0, 1.0},
                      {1.0, 3.0},
                      {0.0, 3.0}}) {
    v1::Point2* p = record.add_polygon();
    p->set_x(x);
    p->set_y(y);
  }
  ASSERT_TRUE(ValidateCleaningRegion(record).ok());
  const PointMask mask = PointMask::Create({record}, std::nullopt);
  EXPECT_EQ(mask.Classify(0, 0.5, 2.5, 0), Exclusion::kCleaned);
  EXPECT_EQ(mask.Classify(0, 1.5, 2.5, 0), Exclusion::kNone);
  EXPECT_EQ(mask.Classify(0, 1.5, 0.5, 0), Exclusion::kCleaned);
}

TEST(PointMaskTest, NewestRegionDecidesAndUndoRestores) {
  const v1::CleaningRecord remove = Box(1, 0, 0, 4, 4);
  const v1::CleaningRecord keep = Box(2, 1, 1, 2, 2, v1::CleaningRecord::KEEP);
  const v1::CleaningRecord remove_again = Box(3, 1.5, 1.5, 3, 3);
  PointMask mask = PointMask::Create({remove, keep, remove_again}, std::nullopt);
  EXPECT_EQ(mask.Classify(0, 0.5, 0.5, 0), Exclusion::kCleaned);
  EXPECT_EQ(mask.Classify(0, 1.2, 1.2, 0), Exclusion::kNone) << "KEEP beats the older REMOVE";
  EXPECT_EQ(mask.Classify(0, 1.8, 1.8, 0), Exclusion::kCleaned) << "the newer REMOVE wins";
  EXPECT_EQ(mask.Classify(0, 5, 5, 0), Exclusion::kNone);

  // Undoing the KEEP (version 4) gives its points back to the first REMOVE; undoing that one
  // (version 5) leaves only the newest REMOVE.
  mask = PointMask::Create({remove, keep, remove_again, UndoneVersion(keep, 4)}, std::nullopt);
  EXPECT_EQ(mask.Classify(0, 1.2, 1.2, 0), Exclusion::kCleaned);
  mask = PointMask::Create(
      {remove, keep, remove_again, UndoneVersion(keep, 4), UndoneVersion(remove, 5)}, std::nullopt);
  EXPECT_EQ(mask.Classify(0, 0.5, 0.5, 0), Exclusion::kNone);
  EXPECT_EQ(mask.Classify(0, 1.2, 1.2, 0), Exclusion::kNone);
  EXPECT_EQ(mask.Classify(0, 2.5, 2.5, 0), Exclusion::kCleaned);
  EXPECT_TRUE(PointMask::Create({remove, UndoneVersion(remove, 2)}, std::nullopt).empty());
}

TEST(PointMaskTest, RelativeHeightsAreAboveTheSampledFloor) {
  // A 6 % ramp: f_g = 0.06 x, with no floor known beyond x = 3.
  const FloorLookup ramp = [](double x, double) -> std::optional<double> {
    if (x > 3) return std::nullopt;
    return 0.06 * x;
  };
  v1::CleaningRecord record = Box(1, 0, 0, 4, 1);
  record.set_relative_to_floor(true);
  record.set_z_min(0.05);
  record.set_z_max(1.0);
  absl::StatusOr<v1::FloorPatch> patch = SampleFloorPatch(record, ramp, 0.05, 1 << 16);
  ASSERT_TRUE(patch.ok()) << patch.status();
  *record.mutable_floor() = *patch;
  const PointMask mask = PointMask::Create({record}, std::nullopt);
  // At x = 2.5 the floor is 0.15: 0.18 is 3 cm above it, 0.25 is 10 cm above.
  EXPECT_EQ(mask.Classify(0, 2.5, 0.5, 0.18), Exclusion::kNone);
  EXPECT_EQ(mask.Classify(0, 2.5, 0.5, 0.25), Exclusion::kCleaned);
  EXPECT_EQ(mask.Classify(0, 2.5, 0.5, 1.16), Exclusion::kNone);
  // Bilinear on a plane is exact.
  EXPECT_NEAR(*FloorPatchHeight(*patch, 1.234, 0.5), 0.06 * 1.234, 1e-6);
  // Where the floor is unknown (x > 3 plus half a node), nothing is relative to anything.
  EXPECT_EQ(mask.Classify(0, 3.9, 0.5, 0.5), Exclusion::kNone);

  // No floor anywhere under the polygon: refused.
  const FloorLookup none = [](double, double) -> std::optional<double> { return std::nullopt; };
  EXPECT_EQ(SampleFloorPatch(record, none, 0.05, 1 << 16).status().code(),
            absl::StatusCode::kFailedPrecondition);
  // A large region gets a coarser patch, within the node budget.
  absl::StatusOr<v1::FloorPatch> coarse =
      SampleFloorPatch(Box(1, 0, 0, 100, 100), ramp, 0.05, 1 << 12);
  ASSERT_TRUE(coarse.ok());
  EXPECT_LE(coarse->heights_size(), 1 << 12);
  EXPECT_EQ(coarse->heights_size(), coarse->width() * coarse->height());
}

v1::MovingVoxels Grid() {
  v1::MovingVoxels moving;
  moving.set_job_id("j1");
  moving.set_origin_x(-1);
  moving.set_origin_y(-1);
  moving.set_origin_z(0);
  moving.set_voxel_size(0.5);
  moving.set_nx(20);
  moving.set_ny(10);
  moving.set_nz(4);
  return moving;
}

uint64_t KeyOf(const v1::MovingVoxels& grid, int i, int j, int k) {
  return (static_cast<uint64_t>(k) * grid.ny() + j) * grid.nx() + i;
}

TEST(PointMaskTest, MovingVoxelsFlagOnlyTheirScan) {
  v1::MovingVoxels moving = Grid();
  moving.add_voxel_keys(KeyOf(moving, 4, 2, 1));  // x 1..1.5, y 0..0.5, z 0.5..1
  moving.add_scans(3);
  const PointMask mask = PointMask::Create({}, moving);
  EXPECT_EQ(mask.Classify(3, 1.2, 0.2, 0.7), Exclusion::kMoving);
  EXPECT_EQ(mask.Classify(2, 1.2, 0.2, 0.7), Exclusion::kNone) << "another scan saw it there";
  EXPECT_EQ(mask.Classify(3, 1.2, 0.2, 1.1), Exclusion::kNone) << "the voxel above";
  EXPECT_EQ(mask.Classify(3, 100, 0.2, 0.7), Exclusion::kNone) << "outside the grid";
  EXPECT_TRUE(mask.MayExclude(3, {0, 0}, {10, 10}));
  EXPECT_FALSE(mask.MayExclude(2, {0, 0}, {10, 10}));
  EXPECT_FALSE(mask.MayExclude(3, {2, 2}, {10, 10}));
  // A KEEP region overrides the automatic detection; a REMOVE makes the point cleaned.
  EXPECT_EQ(PointMask::Create({Box(1, 1, 0, 1.5, 0.5, v1::CleaningRecord::KEEP)}, moving)
                .Classify(3, 1.2, 0.2, 0.7),
            Exclusion::kNone);
  EXPECT_EQ(PointMask::Create({Box(1, 1, 0, 1.5, 0.5)}, moving).Classify(3, 1.2, 0.2, 0.7),
            Exclusion::kCleaned);
}

TEST(PointMaskTest, MovingVoxelsWriteRefusesAMalformedRecord) {
  v1::MovingVoxels moving = Grid();
  moving.add_voxel_keys(1);
  EXPECT_EQ(MovingVoxelsWrite("s", moving).status().code(), absl::StatusCode::kInvalidArgument);
  moving.add_scans(0);
  moving.set_voxel_size(0);
  EXPECT_EQ(MovingVoxelsWrite("s", moving).status().code(), absl::StatusCode::kInvalidArgument);
}

absl::StatusCode CodeOf(const v1::CleaningRecord& record, std::string* message = nullptr) {
  const absl::Status status = ValidateCleaningRegion(record);
  if (message != nullptr) *message = std::string(status.message());
  return status.code();
}

TEST(CleaningRecordsTest, BadRegionsAreRefusedNamingTheField) {
  std::string message;
  v1::CleaningRecord two = Box(1, 0, 0, 1, 1);
  two.mutable_polygon()->DeleteSubrange(2, 2);
  EXPECT_EQ(CodeOf(two, &message), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(message.rfind("polygon:", 0), 0u) << message;

  v1::CleaningRecord bowtie = Box(1, 0, 0, 1, 1);
  std::swap(*bowtie.mutable_polygon(1), *bowtie.mutable_polygon(2));
  EXPECT_EQ(CodeOf(bowtie, &message), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(message.find("intersect"), std::string::npos) << message;

  v1::CleaningRecord flat = Box(1, 0, 0, 1, 1);
  flat.set_z_min(2);
  flat.set_z_max(1);
  EXPECT_EQ(CodeOf(flat, &message), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(message.rfind("z_min:", 0), 0u) << message;

  v1::CleaningRecord repeated = Box(1, 0, 0, 1, 1);
  *repeated.mutable_polygon(2) = repeated.polygon(1);
  EXPECT_EQ(CodeOf(repeated), absl::StatusCode::kInvalidArgument);

  v1::CleaningRecord line = Box(1, 0, 0, 2, 1);
  line.mutable_polygon()->DeleteSubrange(3, 1);
  line.mutable_polygon(2)->set_x(1);
  line.mutable_polygon(2)->set_y(0);
  EXPECT_EQ(CodeOf(line), absl::StatusCode::kInvalidArgument) << "folds back on itself";

  v1::CleaningRecord nan = Box(1, 0, 0, 1, 1);
  nan.mutable_polygon(0)->set_x(std::nan(""));
  EXPECT_EQ(CodeOf(nan, &message), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(message.rfind("polygon[0]:", 0), 0u) << message;

  EXPECT_EQ(CodeOf(Box(1, 0, 0, 1, 1)), absl::StatusCode::kOk);
}

TEST(CleaningRecordsTest, HistoryRoundTripsInVersionOrder) {
  TestStore test;
  Store& store = *test.store;
  const v1::CleaningRecord a = Box(1, 0, 0, 1, 1);
  const v1::CleaningRecord b = Box(2, 2, 2, 3, 3, v1::CleaningRecord::KEEP);
  const v1::CleaningRecord undo = UndoneVersion(a, 300);  // past one byte: big-endian order
  for (const v1::CleaningRecord* record : {&undo, &b, &a}) {
    const StoreWrite write = CleaningWrite("s", *record);
    ASSERT_TRUE(store.Write(Fence{}, {&write, 1}).ok());
  }
  // Another survey whose id extends this one's is not part of its history.
  const StoreWrite other = CleaningWrite("s2", Box(1, 5, 5, 6, 6));
  ASSERT_TRUE(store.Write(Fence{}, {&other, 1}).ok());
  absl::StatusOr<std::vector<v1::CleaningRecord>> history = ReadCleaningHistory(store, "s");
  ASSERT_TRUE(history.ok()) << history.status();
  ASSERT_EQ(history->size(), 3u);
  EXPECT_EQ((*history)[0].version(), 1);
  EXPECT_EQ((*history)[1].version(), 2);
  EXPECT_EQ((*history)[2].version(), 300);
  EXPECT_EQ((*history)[1].polygon_size(), 4);
  const std::vector<v1::CleaningRecord> current = CurrentCleanings(*history);
  ASSERT_EQ(current.size(), 2u);
  EXPECT_EQ(current[0].id(), "c1");
  EXPECT_TRUE(current[0].undone());
  EXPECT_EQ(current[1].id(), "c2");
}

// The grid survey of cleaning_fixtures.h: scan 1 is the z = 1 layer.
class MaskedReaderTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(WriteGridSurvey(store_, "s").ok()); }

  void Put(const StoreWrite& write) { ASSERT_TRUE(store_->Write(Fence{}, {&write, 1}).ok()); }

  // Points the reader yields, per scan, through ReadTile and through ReadScan (which must agree).
  std::vector<uint64_t> Count(const SurveyReadOptions& options = {}) {
    absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_, "s", options);
    EXPECT_TRUE(reader.ok()) << reader.status();
    std::vector<uint64_t> by_tile(2), by_scan(2);
    for (const TileCoord& tile : reader->Tiles()) {
      EXPECT_TRUE(reader
                      ->ReadTile(tile,
                                 [&](uint32_t scan, const PointBlock& points) {
                                   EXPECT_TRUE(points.ColumnsConsistent());
                                   by_tile[scan] += points.size();
                                   return absl::OkStatus();
                                 })
                      .ok());
    }
    for (uint32_t scan = 0; scan < 2; ++scan) {
      EXPECT_TRUE(reader
                      ->ReadScan(scan,
                                 [&](const PointBlock& points) {
                                   by_scan[scan] += points.size();
                                   return absl::OkStatus();
                                 })
                      .ok());
    }
    EXPECT_EQ(by_tile, by_scan);
    return by_tile;
  }

  TestStore test_;
  LocalStore* store_ = test_.store.get();
};

TEST_F(MaskedReaderTest, CleaningAndMovingRecordsDropExactlyTheirPoints) {
  EXPECT_EQ(Count(), (std::vector<uint64_t>{14400, 14400}));
  // 2 x 3 m across a tile corner (x 4..6, y 4..7), the lower layer only: 20 x 30 points.
  v1::CleaningRecord clean = Box(1, 4, 4, 6, 7);
  clean.set_z_max(0.5);
  Put(CleaningWrite("s", clean));
  EXPECT_EQ(Count(), (std::vector<uint64_t>{14400 - 600, 14400}));

  // Scan 1's points in two voxels of 0.5 m (5 x 5 points each); scan 0 there is not moving.
  v1::MovingVoxels moving = Grid();               // origin (-1, -1, 0)
  moving.add_voxel_keys(KeyOf(moving, 2, 2, 2));  // x 0..0.5, y 0..0.5, z 1..1.5
  moving.add_scans(1);
  moving.add_voxel_keys(KeyOf(moving, 19, 9, 2));  // x 8.5..9, y 3.5..4
  moving.add_scans(1);
  absl::StatusOr<StoreWrite> write = MovingVoxelsWrite("s", moving);
  ASSERT_TRUE(write.ok());
  Put(*write);
  EXPECT_EQ(Count(), (std::vector<uint64_t>{14400 - 600, 14400 - 50}));
  // The floor plan job reads the moving points; an export with classes reads them all.
  EXPECT_EQ(Count({.keep_moving = true}), (std::vector<uint64_t>{14400 - 600, 14400}));
  EXPECT_EQ(Count({.keep_cleaned = true, .keep_moving = true}),
            (std::vector<uint64_t>{14400, 14400}));

  // Undone, the cleaning gives its points back.
  Put(CleaningWrite("s", UndoneVersion(clean, 2)));
  EXPECT_EQ(Count(), (std::vector<uint64_t>{14400, 14400 - 50}));
}

TEST_F(MaskedReaderTest, ABlockCleanedAwayIsNotYielded) {
  Put(CleaningWrite("s", Box(1, -1, -1, 13, 13)));
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_, "s");
  ASSERT_TRUE(reader.ok());
  int blocks = 0;
  for (const TileCoord& tile : reader->Tiles()) {
    ASSERT_TRUE(reader
                    ->ReadTile(tile,
                               [&](uint32_t, const PointBlock&) {
                                 ++blocks;
                                 return absl::OkStatus();
                               })
                    .ok());
  }
  EXPECT_EQ(blocks, 0);
}

TEST_F(MaskedReaderTest, ACorruptRecordFailsTheOpenNamingTheSurvey) {
  Put(StoreWrite{Family::kSurveys, MovingVoxelsKey("s"), "not a record", false});
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_, "s");
  EXPECT_EQ(reader.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(reader.status().message().find("survey s"), std::string::npos);
}

}  // namespace
}  // namespace scanforge
