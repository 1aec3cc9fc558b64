#include "common/raster/grid_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "common/raster/grid_blocks.h"
#include "common/raster/grid_source.h"
#include "tests/testing/temp_dir.h"

namespace scanforge {
namespace {

GridFrame Frame(int width, int height) {
  GridFrame frame;
  frame.origin_x = 10;
  frame.origin_y = -5;
  frame.resolution = 0.01;
  frame.width = width;
  frame.height = height;
  return frame;
}

TEST(GridFileTest, NewFileIsNoDataWithTheDeliverableLayout) {
  TempDir dir;
  const std::string path = dir.path() + "/g.f32";
  absl::StatusOr<std::unique_ptr<GridFile>> file = GridFile::Create(path, Frame(7, 5));
  ASSERT_TRUE(file.ok()) << file.status();
  EXPECT_EQ(std::filesystem::file_size(path), 7u * 5u * 4u);
  std::vector<float> cells(35);
  ASSERT_TRUE((*file)->Read(0, 0, 7, 5, cells.data()).ok());
  for (float z : cells) EXPECT_TRUE(std::isnan(z));
}

TEST(GridFileTest, WindowsRoundTripAndReadNoDataOutsideTheFrame) {
  TempDir dir;
  const GridFrame frame = Frame(9, 6);
  absl::StatusOr<std::unique_ptr<GridFile>> file = GridFile::Create(dir.path() + "/g.f32", frame);
  ASSERT_TRUE(file.ok());
  // A 3 x 2 block at (4, 1), then a write that hangs over the east edge (clipped).
  const std::vector<float> block = {1, 2, 3, 4, 5, 6};
  ASSERT_TRUE((*file)->Write(4, 1, 3, 2, block.data(), 3).ok());
  const std::vector<float> edge = {7, 8, 9, 10};
  ASSERT_TRUE((*file)->Write(7, 4, 4, 1, edge.data(), 4).ok());

  absl::StatusOr<HeightGrid> window = ReadWindow(**file, 3, 0, 5, 3);
  ASSERT_TRUE(window.ok());
  EXPECT_DOUBLE_EQ(window->frame().origin_x, 10.03);
  EXPECT_TRUE(std::isnan(window->at(0, 1)));
  EXPECT_EQ(window->at(1, 1), 1);
  EXPECT_EQ(window->at(3, 1), 3);
  EXPECT_EQ(window->at(1, 2), 4);
  EXPECT_EQ(window->at(3, 2), 6);
  EXPECT_TRUE(std::isnan(window->at(4, 2)));

  std::vector<float> row(4);
  ASSERT_TRUE((*file)->Read(7, 4, 4, 1, row.data()).ok());
  EXPECT_EQ(row[0], 7);
  EXPECT_EQ(row[1], 8);
  EXPECT_TRUE(std::isnan(row[2]));  // column 9 is outside the frame
  ASSERT_TRUE((*file)->Read(-2, -1, 2, 2, row.data()).ok());
  for (float z : row) EXPECT_TRUE(std::isnan(z));

  // The bytes are the row-major float32 deliverable.
  HeightGrid whole(frame);
  ASSERT_TRUE((*file)->Read(0, 0, 9, 6, whole.values().data()).ok());
  EXPECT_EQ(whole.at(5, 2), 5);
  EXPECT_EQ(whole.at(8, 4), 8);
}

TEST(GridFileTest, OpenChecksTheSize) {
  TempDir dir;
  const std::string path = dir.path() + "/g.f32";
  ASSERT_TRUE(GridFile::Create(path, Frame(4, 4)).ok());
  EXPECT_TRUE(GridFile::Open(path, Frame(4, 4)).ok());
  absl::StatusOr<std::unique_ptr<GridFile>> wrong = GridFile::Open(path, Frame(4, 5));
  ASSERT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.status().code(), absl::StatusCode::kDataLoss);
  EXPECT_NE(wrong.status().message().find("64 bytes, expected 80"), std::string::npos);
  EXPECT_EQ(GridFile::Open(dir.path() + "/missing.f32", Frame(1, 1)).status().code(),
            absl::StatusCode::kUnavailable);
}

TEST(GridBlocksTest, CoverTheFrameOnceAndHalosClip) {
  const GridFrame frame = Frame(10, 7);
  const std::vector<GridBlock> blocks = GridBlocks(frame, 4);
  ASSERT_EQ(blocks.size(), 6u);
  std::vector<int> covered(70, 0);
  for (const GridBlock& b : blocks) {
    for (int r = b.row0; r < b.row0 + b.rows; ++r) {
      for (int c = b.col0; c < b.col0 + b.cols; ++c) ++covered[r * 10 + c];
    }
  }
  for (int n : covered) EXPECT_EQ(n, 1);
  EXPECT_EQ(blocks.back(), (GridBlock{8, 4, 2, 3}));
  EXPECT_EQ(WithHalo(blocks[1], 2, frame), (GridBlock{2, 0, 8, 6}));
}

}  // namespace
}  // namespace scanforge
