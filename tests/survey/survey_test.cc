#include <zstd.h>

#include <cmath>
#include <cstring>

#include "absl/base/internal/endian.h"
#include "common/store/local_store.h"
#include "common/survey/survey_reader.h"
#include "common/survey/survey_writer.h"
#include "common/survey/tile_block.h"
#include "gtest/gtest.h"
#include "tests/testing/fake_clock.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

class SurveyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    db_ = *RocksDatabase::Open(dir_.path() + "/db", RocksDatabaseOptions());
    blobs_ = std::make_unique<BlobStore>(db_.get(), &clock_);
    store_ = std::make_unique<LocalStore>(db_.get(), blobs_.get(), nullptr);
  }

  // A ring of floor points around a station at height `floor` (scanner 1.5 m above it), in the
  // scan frame, with intensity and grid indices.
  static PointBlock Ring(int n, double floor_below_scanner) {
    PointBlock block;
    block.Reset(kFieldIntensity | kFieldRowColumn);
    for (int i = 0; i < n; ++i) {
      const double angle = 2 * M_PI * i / n;
      const double radius = 1.0 + 30.0 * (i % 97) / 97.0;
      block.x.push_back(radius * std::cos(angle));
      block.y.push_back(radius * std::sin(angle));
      block.z.push_back(-floor_below_scanner);
      block.intensity.push_back(static_cast<float>(i % 100) / 100.f);
      block.row.push_back(i % 1000);
      block.column.push_back(i / 1000);
    }
    return block;
  }

  v1::SurveyRecord WriteSurvey(const std::string& generation, int scans, int points_per_scan) {
    SurveyWriterOptions options;
    options.block_points = 1000;
    SurveyWriter writer(store_.get(), Fence{}, "s1", generation, options);
    for (int s = 0; s < scans; ++s) {
      ScanInfo info;
      info.name = "scan " + std::to_string(s);
      info.pose.translation = Eigen::Vector3d(20.0 * s, -5.0, 101.5);
      info.pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * s, Eigen::Vector3d::UnitZ()));
      info.origin = info.pose.translation;
      info.fields = kFieldIntensity | kFieldRowColumn;
      EXPECT_TRUE(writer.BeginScan(info, "file" + std::to_string(s)).ok());
      PointBlock ring = Ring(points_per_scan, 1.5);
      EXPECT_TRUE(writer.Add(ring).ok());
      EXPECT_TRUE(writer.EndScan().ok());
    }
    absl::StatusOr<v1::SurveyRecord> record = writer.Finish("hall", 42);
    EXPECT_TRUE(record.ok()) << record.status();
    std::string value = record->SerializeAsString();
    StoreWrite commit{Family::kSurveys, "s1", value, false};
    EXPECT_TRUE(store_->Write(Fence{}, {&commit, 1}).ok());
    return *record;
  }

  TempDir dir_;
  FakeClock clock_;
  std::unique_ptr<RocksDatabase> db_;
  std::unique_ptr<BlobStore> blobs_;
  std::unique_ptr<LocalStore> store_;
};

// A block of `n` points with every column, offsets from the origin exact in float32.
PointBlock FullBlock(int n) {
  PointBlock block;
  block.Reset(kFieldIntensity | kFieldColor | kFieldRowColumn | kFieldClassification);
  for (int i = 0; i < n; ++i) {
    block.x.push_back(120.0 + i * 0.0625);
    block.y.push_back(-40.0 + (i % 77) * 0.125);
    block.z.push_back(2.5 - (i % 13) * 0.25);
    block.intensity.push_back(static_cast<float>(i % 2));  // exact in 16 bits
    block.red.push_back(i % 256);
    block.green.push_back((i * 3) % 256);
    block.blue.push_back((i * 7) % 256);
    block.row.push_back(i);
    block.column.push_back(-i);
    block.classification.push_back(i % 3);
  }
  return block;
}

TEST(TileBlockTest, RoundTripsWithinAMicrometre) {
  PointBlock block = FullBlock(5000);
  // Coordinates and intensities that float32 offsets and 16 bits do not hold exactly.
  for (int i = 0; i < 5000; ++i) {
    block.x[i] = 120.0 + i * 0.0019;
    block.y[i] = -40.0 + i * 0.0007;
    block.z[i] = 2.5 - i * 0.0001;
    block.intensity[i] = static_cast<float>(i % 1000) / 999.f;
  }
  const Eigen::Vector3d origin(120, -40, 0);
  const std::string bytes = EncodeTileBlock(block, origin);
  EXPECT_LT(bytes.size(), block.size() * 28) << "columns should compress";
  absl::StatusOr<PointBlock> back = DecodeTileBlock(bytes, origin, "test");
  ASSERT_TRUE(back.ok()) << back.status();
  ASSERT_EQ(back->size(), block.size());
  EXPECT_EQ(back->fields, block.fields);
  for (size_t i = 0; i < block.size(); ++i) {
    ASSERT_NEAR(back->x[i], block.x[i], 1e-6);
    ASSERT_NEAR(back->y[i], block.y[i], 1e-6);
    ASSERT_NEAR(back->z[i], block.z[i], 1e-6);
    ASSERT_NEAR(back->intensity[i], block.intensity[i], 1.0 / 65535);
  }
  EXPECT_EQ(back->red, block.red);
  EXPECT_EQ(back->column, block.column);
  EXPECT_EQ(back->classification, block.classification);

  EXPECT_EQ(DecodeTileBlock("nope", origin, "t1").status().code(), absl::StatusCode::kDataLoss);
  std::string truncated = bytes.substr(0, bytes.size() / 2);
  EXPECT_EQ(DecodeTileBlock(truncated, origin, "t2").status().code(), absl::StatusCode::kDataLoss);
}

// A block as version 1 wrote it (one frame, no checksum), for the tiles stored before version 2.
std::string EncodeVersion1(const PointBlock& block, const Eigen::Vector3d& origin) {
  const size_t n = block.size();
  std::string raw;
  const std::vector<double>* axes[3] = {&block.x, &block.y, &block.z};
  for (int axis = 0; axis < 3; ++axis) {
    for (size_t i = 0; i < n; ++i) {
      const float offset = static_cast<float>((*axes[axis])[i] - origin[axis]);
      raw.append(reinterpret_cast<const char*>(&offset), sizeof(offset));
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const uint16_t intensity = static_cast<uint16_t>(std::lround(block.intensity[i] * 65535.f));
    raw.append(reinterpret_cast<const char*>(&intensity), sizeof(intensity));
  }
  for (const std::vector<uint8_t>* colour : {&block.red, &block.green, &block.blue}) {
    raw.append(reinterpret_cast<const char*>(colour->data()), n);
  }
  raw.append(reinterpret_cast<const char*>(block.row.data()), n * sizeof(int32_t));
  raw.append(reinterpret_cast<const char*>(block.column.data()), n * sizeof(int32_t));
  raw.append(reinterpret_cast<const char*>(block.classification.data()), n);
  std::string out(13 + ZSTD_compressBound(raw.size()), '\0');
  std::memcpy(out.data(), "SFTB", 4);
  out[4] = 1;
  absl::little_endian::Store32(out.data() + 5, static_cast<uint32_t>(n));
  absl::little_endian::Store32(out.data() + 9, block.fields);
  out.resize(13 + ZSTD_compress(out.data() + 13, out.size() - 13, raw.data(), raw.size(), 1));
  return out;
}

bool SameBlock(const PointBlock& a, const PointBlock& b) {
  return a.fields == b.fields && a.x == b.x && a.y == b.y && a.z == b.z &&
         a.intensity == b.intensity && a.red == b.red && a.green == b.green && a.blue == b.blue &&
         a.row == b.row && a.column == b.column && a.classification == b.classification;
}

// `bytes` decode to `block` (exact in float32), and to its coordinates alone with fields 0.
void ExpectDecodes(const std::string& bytes, const PointBlock& block) {
  const Eigen::Vector3d origin(120, -40, 0);
  absl::StatusOr<PointBlock> all = DecodeTileBlock(bytes, origin, "all");
  absl::StatusOr<PointBlock> xyz = DecodeTileBlock(bytes, origin, "xyz", TileColumns::kCoordinates);
  ASSERT_TRUE(all.ok()) << all.status();
  ASSERT_TRUE(xyz.ok()) << xyz.status();
  EXPECT_TRUE(SameBlock(*all, block));
  PointBlock coordinates;
  coordinates.x = block.x;
  coordinates.y = block.y;
  coordinates.z = block.z;
  EXPECT_TRUE(SameBlock(*xyz, coordinates));
  EXPECT_TRUE(xyz->ColumnsConsistent());
}

// Both versions: version 2 as written now, version 1 as the tiles stored before it.
TEST(TileBlockTest, AllColumnsOrTheCoordinatesAloneInBothVersions) {
  const PointBlock block = FullBlock(3000);
  const std::string bytes = EncodeTileBlock(block, Eigen::Vector3d(120, -40, 0));
  EXPECT_TRUE(TileBlockSelfChecked(bytes));
  ExpectDecodes(bytes, block);
  const std::string version1 = EncodeVersion1(block, Eigen::Vector3d(120, -40, 0));
  EXPECT_FALSE(TileBlockSelfChecked(version1));
  ExpectDecodes(version1, block);
}

TEST(TileBlockTest, AFlippedByteIsDataLossOrChangesNothing) {
  const PointBlock block = FullBlock(100);
  const Eigen::Vector3d origin(120, -40, 0);
  const std::string bytes = EncodeTileBlock(block, origin);
  const PointBlock all = *DecodeTileBlock(bytes, origin, "t");
  const PointBlock xyz = *DecodeTileBlock(bytes, origin, "t", TileColumns::kCoordinates);
  const size_t coordinates_end = 17 + absl::little_endian::Load32(bytes.data() + 13);
  int lost_coordinates = 0;
  for (size_t at = 0; at < bytes.size(); ++at) {
    std::string flipped = bytes;
    flipped[at] ^= 0x10;
    for (TileColumns columns : {TileColumns::kAll, TileColumns::kCoordinates}) {
      absl::StatusOr<PointBlock> back = DecodeTileBlock(flipped, origin, "t", columns);
      if (back.ok()) {
        ASSERT_TRUE(SameBlock(*back, columns == TileColumns::kAll ? all : xyz)) << "byte " << at;
      } else {
        ASSERT_EQ(back.status().code(), absl::StatusCode::kDataLoss) << back.status();
        lost_coordinates += columns == TileColumns::kCoordinates && at < coordinates_end;
      }
    }
  }
  // Nearly every byte of the coordinates is one that matters.
  EXPECT_GT(lost_coordinates, static_cast<int>(coordinates_end * 9 / 10));

  // A frame whose checksum flag is cleared would decompress unchecked: refused.
  std::string unflagged = bytes;
  unflagged[17 + 4] = static_cast<char>(unflagged[17 + 4] & ~(1 << 2));
  EXPECT_EQ(DecodeTileBlock(unflagged, origin, "t", TileColumns::kCoordinates).status().code(),
            absl::StatusCode::kDataLoss);
  // Fields that keep the attributes' length (colour for intensity and class) still disagree
  // with the checked copy.
  PointBlock uncoloured = FullBlock(100);
  uncoloured.fields = kFieldIntensity | kFieldRowColumn | kFieldClassification;
  uncoloured.red.clear();
  uncoloured.green.clear();
  uncoloured.blue.clear();
  std::string refielded = EncodeTileBlock(uncoloured, origin);
  absl::little_endian::Store32(refielded.data() + 9, kFieldColor | kFieldRowColumn);
  EXPECT_EQ(DecodeTileBlock(refielded, origin, "t").status().code(), absl::StatusCode::kDataLoss);
}

TEST(TileKeyTest, OrdersTilesScansAndBlocks) {
  const std::string a = EncodeTileBlockKey("s", "g", {{-1, 5}, 0, 9, TilePart::kPoints});
  const std::string b = EncodeTileBlockKey("s", "g", {{0, -3}, 0, 0, TilePart::kPoints});
  const std::string c = EncodeTileBlockKey("s", "g", {{0, -3}, 1, 0, TilePart::kPoints});
  EXPECT_LT(a, b);
  EXPECT_LT(b, c);
  std::optional<TileBlockKey> parsed = DecodeTileBlockKey(a, GenerationPrefix("s", "g").size());
  ASSERT_TRUE(parsed.has_value());
  EXPECT_EQ(parsed->tile, (TileCoord{-1, 5}));
  EXPECT_EQ(parsed->block, 9u);
  EXPECT_EQ(TileOf(-0.001, 10.0, 10.0), (TileCoord{-1, 1}));
}

TEST_F(SurveyTest, TilesScansAndReadsThemBack) {
  v1::SurveyRecord record = WriteSurvey("g1", 3, 20000);
  EXPECT_EQ(record.point_count(), 60000u);
  EXPECT_EQ(record.scan_count(), 3u);
  EXPECT_TRUE(record.has_origins());
  EXPECT_GT(record.tiles_size(), 10);

  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_.get(), "s1");
  ASSERT_TRUE(reader.ok()) << reader.status();
  uint64_t by_tile = 0;
  for (const v1::TileSummary& summary : reader->record().tiles()) {
    const TileCoord tile{summary.tx(), summary.ty()};
    uint64_t in_tile = 0;
    ASSERT_TRUE(reader
                    ->ReadTile(tile,
                               [&](uint32_t scan, const PointBlock& points) {
                                 EXPECT_LT(scan, 3u);
                                 for (size_t i = 0; i < points.size(); ++i) {
                                   // float32 offsets: a point on a tile edge may round onto it.
                                   EXPECT_GE(points.x[i], tile.tx * 10.0 - 1e-5);
                                   EXPECT_LE(points.x[i], (tile.tx + 1) * 10.0 + 1e-5);
                                   EXPECT_GE(points.y[i], tile.ty * 10.0 - 1e-5);
                                   EXPECT_LE(points.y[i], (tile.ty + 1) * 10.0 + 1e-5);
                                   EXPECT_NEAR(points.z[i], 100.0, 1e-5);
                                 }
                                 in_tile += points.size();
                                 return absl::OkStatus();
                               })
                    .ok());
    EXPECT_EQ(in_tile, summary.point_count());
    by_tile += in_tile;
  }
  EXPECT_EQ(by_tile, 60000u);

  // One scan back, in world coordinates: the ring around station 1.
  uint64_t in_scan = 0;
  ASSERT_TRUE(reader
                  ->ReadScan(1,
                             [&](const PointBlock& points) {
                               for (size_t i = 0; i < points.size(); ++i) {
                                 const double r = std::hypot(points.x[i] - 20.0, points.y[i] + 5.0);
                                 EXPECT_GE(r, 1.0 - 1e-5);
                                 EXPECT_LE(r, 31.0 + 1e-5);
                               }
                               in_scan += points.size();
                               return absl::OkStatus();
                             })
                  .ok());
  EXPECT_EQ(in_scan, 20000u);

  absl::StatusOr<v1::ScanRecord> scan = reader->Scan(2);
  ASSERT_TRUE(scan.ok());
  EXPECT_EQ(scan->name(), "scan 2");
  EXPECT_EQ(scan->point_count(), 20000u);
  EXPECT_NEAR(scan->origin().x(), 40.0, 1e-12);
  EXPECT_NEAR(scan->bounds().min().z(), 100.0, 1e-9);
  // The floor 1.5 m below the scanner: every near-station return lands in the bin of z = 100.
  uint64_t total = 0, at_floor = 0;
  const int32_t floor_bin = static_cast<int32_t>(std::floor(100.0 / 0.005));
  for (const auto& band : scan->near_heights().bands()) {
    EXPECT_LT(band.elevation_deg(), -20);
    for (int i = 0; i < band.bins_size(); ++i) {
      total += band.counts(i);
      if (std::abs(band.bins(i) - floor_bin) <= 1) at_floor += band.counts(i);
    }
  }
  EXPECT_GT(total, 1000u);
  EXPECT_EQ(at_floor, total);
  EXPECT_EQ(reader->Scan(7).status().code(), absl::StatusCode::kNotFound);
}

// The stored tile blocks of the committed survey, key and value.
std::vector<std::pair<std::string, std::string>> StoredBlocks(Store& store) {
  std::vector<std::pair<std::string, std::string>> blocks;
  EXPECT_TRUE(store
                  .Scan(Family::kTiles, "", "",
                        [&](absl::string_view key, absl::string_view value) {
                          blocks.emplace_back(key, value);
                          return true;
                        })
                  .ok());
  return blocks;
}

absl::Status ReadEveryTile(const SurveyReader& reader, uint64_t* points) {
  for (const TileCoord& tile : reader.Tiles()) {
    absl::Status s = reader.ReadTile(tile, [&](uint32_t, const PointBlock& block) {
      *points += block.size();
      return absl::OkStatus();
    });
    if (!s.ok()) return s;
  }
  return absl::OkStatus();
}

TEST_F(SurveyTest, ALostOrDamagedBlockIsDataLoss) {
  WriteSurvey("g1", 2, 5000);
  const std::vector<std::pair<std::string, std::string>> blocks = StoredBlocks(*store_);
  ASSERT_GT(blocks.size(), 2u);
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_.get(), "s1");
  ASSERT_TRUE(reader.ok());
  uint64_t points = 0;
  ASSERT_TRUE(ReadEveryTile(*reader, &points).ok());
  EXPECT_EQ(points, 10000u);

  StoreWrite lose{Family::kTiles, blocks[1].first, "", true};
  ASSERT_TRUE(store_->Write(Fence{}, {&lose, 1}).ok());
  absl::Status lost = ReadEveryTile(*reader, &points);
  EXPECT_EQ(lost.code(), absl::StatusCode::kDataLoss) << lost;
  EXPECT_NE(lost.message().find("summary"), std::string::npos) << lost;
  absl::Status scans = absl::OkStatus();
  for (uint32_t scan = 0; scan < 2 && scans.ok(); ++scan) {
    scans = reader->ReadScan(scan, [](const PointBlock&) { return absl::OkStatus(); });
  }
  EXPECT_EQ(scans.code(), absl::StatusCode::kDataLoss) << scans;

  std::string damaged = blocks[1].second;
  damaged[damaged.size() / 3] ^= 0x01;
  StoreWrite damage{Family::kTiles, blocks[1].first, damaged, false};
  ASSERT_TRUE(store_->Write(Fence{}, {&damage, 1}).ok());
  absl::Status bad = ReadEveryTile(*reader, &points);
  EXPECT_EQ(bad.code(), absl::StatusCode::kDataLoss) << bad;
  EXPECT_NE(bad.message().find("corrupt tile block"), std::string::npos) << bad;
}

TEST_F(SurveyTest, ReadsBlocksStoredWithoutChecksums) {
  WriteSurvey("g1", 1, 4000);
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_.get(), "s1");
  ASSERT_TRUE(reader.ok());
  uint64_t before = 0;
  ASSERT_TRUE(ReadEveryTile(*reader, &before).ok());
  // Every block rewritten as version 1 wrote it (the blocks are whole tiles' worth of a scan:
  // decoded and encoded again about their tile's origin).
  const double size = reader->record().tile_size();
  for (const auto& [key, value] : StoredBlocks(*store_)) {
    const size_t prefix = GenerationPrefix("s1", "g1").size();
    std::optional<TileBlockKey> parsed = DecodeTileBlockKey(key, prefix);
    ASSERT_TRUE(parsed.has_value());
    const Eigen::Vector3d origin(parsed->tile.tx * size, parsed->tile.ty * size, 0);
    absl::StatusOr<PointBlock> block = DecodeTileBlock(value, origin, "test");
    ASSERT_TRUE(block.ok());
    block->classification.assign(block->size(), 0);
    block->red = block->green = block->blue = block->classification;
    block->fields |= kFieldColor | kFieldClassification;
    StoreWrite legacy{Family::kTiles, key, EncodeVersion1(*block, origin), false};
    ASSERT_TRUE(store_->Write(Fence{}, {&legacy, 1}).ok());
  }
  uint64_t after = 0;
  ASSERT_TRUE(ReadEveryTile(*reader, &after).ok());
  EXPECT_EQ(after, before);
}

TEST_F(SurveyTest, OnlyTheCommittedGenerationIsTheSurvey) {
  WriteSurvey("old", 2, 5000);
  WriteSurvey("new", 1, 3000);
  absl::StatusOr<SurveyReader> reader = SurveyReader::Open(store_.get(), "s1");
  ASSERT_TRUE(reader.ok());
  EXPECT_EQ(reader->record().generation(), "new");
  uint64_t points = 0;
  for (const TileCoord& tile : reader->TilesIn(-1000, -1000, 1000, 1000)) {
    ASSERT_TRUE(reader
                    ->ReadTile(tile,
                               [&](uint32_t, const PointBlock& block) {
                                 points += block.size();
                                 return absl::OkStatus();
                               })
                    .ok());
  }
  EXPECT_EQ(points, 3000u);
  EXPECT_EQ(SurveyReader::Open(store_.get(), "nope").status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace scanforge
