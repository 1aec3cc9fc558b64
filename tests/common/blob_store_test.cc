#include "common/store/blob_store.h"

#include "common/util/sha256.h"
#include "gtest/gtest.h"
#include "tests/testing/fake_clock.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

class BlobStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
        RocksDatabase::Open(dir_.path() + "/db", RocksDatabaseOptions());
    ASSERT_TRUE(db.ok()) << db.status();
    db_ = *std::move(db);
    blobs_ = std::make_unique<BlobStore>(db_.get(), &clock_);
  }

  // Every key in the blobs column family.
  int CountKeys() {
    int count = 0;
    EXPECT_TRUE(db_->Scan(Column::kBlobs, "", "",
                          [&](absl::string_view, absl::string_view) {
                            ++count;
                            return true;
                          })
                    .ok());
    return count;
  }

  static std::string Pattern(size_t size) {
    std::string data(size, '\0');
    for (size_t i = 0; i < size; ++i) data[i] = static_cast<char>((i * 131 + i / 7) & 0xff);
    return data;
  }

  TempDir dir_;
  FakeClock clock_;
  std::unique_ptr<RocksDatabase> db_;
  std::unique_ptr<BlobStore> blobs_;
};

TEST_F(BlobStoreTest, RoundTripsAcrossChunks) {
  const std::string data = Pattern(BlobStore::kChunkBytes * 2 + 12345);
  BlobExpectation expect;
  expect.size_bytes = static_cast<int64_t>(data.size());
  expect.sha256_hex = Sha256::HexOf(data);
  absl::StatusOr<std::unique_ptr<BlobWriter>> writer =
      blobs_->NewWriter("scan.e57", "application/octet-stream", expect);
  ASSERT_TRUE(writer.ok());
  // Odd-sized appends that straddle chunk boundaries.
  for (size_t at = 0; at < data.size(); at += 700001) {
    ASSERT_TRUE((*writer)->Append(absl::string_view(data).substr(at, 700001)).ok());
  }
  absl::StatusOr<BlobInfo> info = (*writer)->Commit();
  ASSERT_TRUE(info.ok()) << info.status();
  EXPECT_EQ(info->size_bytes, static_cast<int64_t>(data.size()));
  EXPECT_EQ(info->sha256_hex, expect.sha256_hex);

  std::string back;
  int chunks = 0;
  ASSERT_TRUE(blobs_
                  ->Read(info->id,
                         [&](absl::string_view chunk) {
                           back.append(chunk.data(), chunk.size());
                           ++chunks;
                           return absl::OkStatus();
                         })
                  .ok());
  EXPECT_EQ(back, data);
  EXPECT_EQ(chunks, 3);
  EXPECT_EQ(blobs_->Info(info->id)->name, "scan.e57");
}

TEST_F(BlobStoreTest, WrongDigestLeavesNothing) {
  const std::string data = Pattern(3 * BlobStore::kChunkBytes);
  BlobExpectation expect;
  expect.size_bytes = static_cast<int64_t>(data.size());
  expect.sha256_hex = Sha256::HexOf("something else");
  {
    absl::StatusOr<std::unique_ptr<BlobWriter>> writer = blobs_->NewWriter("x", "", expect);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Append(data).ok());
    EXPECT_EQ((*writer)->Commit().status().code(), absl::StatusCode::kDataLoss);
  }
  EXPECT_EQ(CountKeys(), 0);
}

TEST_F(BlobStoreTest, SizeLimitsAreEnforced) {
  BlobExpectation over;
  over.size_bytes = 2000;
  over.max_bytes = 1000;
  EXPECT_EQ(blobs_->NewWriter("big", "", over).status().code(),
            absl::StatusCode::kResourceExhausted);

  BlobExpectation unknown_size;
  unknown_size.max_bytes = 1000;
  {
    absl::StatusOr<std::unique_ptr<BlobWriter>> writer =
        blobs_->NewWriter("grows", "", unknown_size);
    ASSERT_TRUE(writer.ok());
    EXPECT_TRUE((*writer)->Append(std::string(900, 'a')).ok());
    EXPECT_EQ((*writer)->Append(std::string(200, 'a')).code(),
              absl::StatusCode::kResourceExhausted);
    EXPECT_FALSE((*writer)->Commit().ok());
  }
  BlobExpectation declared;
  declared.size_bytes = 10;
  {
    absl::StatusOr<std::unique_ptr<BlobWriter>> writer = blobs_->NewWriter("short", "", declared);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->Append("12345").ok());
    EXPECT_EQ((*writer)->Commit().status().code(), absl::StatusCode::kInvalidArgument);
  }
  EXPECT_EQ(CountKeys(), 0);
}

TEST_F(BlobStoreTest, RemoveIncompleteDeletesAbandonedWrites) {
  absl::StatusOr<std::unique_ptr<BlobWriter>> writer =
      blobs_->NewWriter("crash", "", BlobExpectation());
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->Append(Pattern(BlobStore::kChunkBytes + 1)).ok());
  // Simulate a crash: the writer's destructor never runs, its chunks stay behind.
  (void)writer->release();
  EXPECT_GT(CountKeys(), 0);
  ASSERT_TRUE(blobs_->RemoveIncomplete().ok());
  EXPECT_EQ(CountKeys(), 0);
}

TEST_F(BlobStoreTest, ListPages) {
  std::vector<std::string> ids;
  for (int i = 0; i < 5; ++i) {
    clock_.Advance(1);
    absl::StatusOr<std::unique_ptr<BlobWriter>> writer =
        blobs_->NewWriter("b" + std::to_string(i), "", BlobExpectation());
    ASSERT_TRUE(writer.ok());
    ids.push_back((*writer)->Commit()->id);
  }
  std::vector<BlobInfo> page;
  std::string next;
  ASSERT_TRUE(blobs_->List("", 3, &page, &next).ok());
  ASSERT_EQ(page.size(), 3u);
  EXPECT_EQ(page[0].id, ids[0]);
  EXPECT_EQ(next, ids[2]);
  std::vector<BlobInfo> rest;
  ASSERT_TRUE(blobs_->List(next, 3, &rest, &next).ok());
  ASSERT_EQ(rest.size(), 2u);
  EXPECT_EQ(rest[1].id, ids[4]);
  EXPECT_TRUE(next.empty());
  EXPECT_EQ(blobs_->Info("bnope").status().code(), absl::StatusCode::kNotFound);
}

}  // namespace
}  // namespace scanforge
