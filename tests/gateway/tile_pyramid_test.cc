// Map tiles: a PNG streamed through PngRowReader into TilePyramidBuilder comes out as tiles
// that put the image back together at level 0, and as the 2 x 2 means at the next level.
#include "gateway/http/tile_pyramid.h"

#include <map>
#include <tuple>
#include <vector>

#include "common/raster/png_encoder.h"
#include "gateway/http/png_rows.h"
#include "gtest/gtest.h"

namespace scanforge::http {
namespace {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
  uint8_t at(int x, int y, int c) const {
    return rgba[(static_cast<size_t>(y) * width + x) * 4 + c];
  }
};

Image Decode(const std::string& png) {
  Image image;
  absl::StatusOr<std::unique_ptr<PngRowReader>> reader = PngRowReader::Create(
      [&](int width, int height) {
        image.width = width;
        image.height = height;
        return absl::OkStatus();
      },
      [&](int, absl::Span<const uint8_t> row) {
        image.rgba.insert(image.rgba.end(), row.begin(), row.end());
        return absl::OkStatus();
      });
  EXPECT_TRUE(reader.ok());
  // In pieces of 7 bytes, as a blob's chunks end anywhere.
  for (size_t i = 0; i < png.size(); i += 7) {
    EXPECT_TRUE((*reader)->Feed(absl::string_view(png).substr(i, 7)).ok());
  }
  EXPECT_TRUE((*reader)->Finish().ok());
  return image;
}

TEST(TilePyramidTest, TilesPutTheImageBackTogether) {
  const int width = 300, height = 170, tile = 64;
  Image source{width, height, std::vector<uint8_t>(static_cast<size_t>(width) * height * 4)};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = &source.rgba[(static_cast<size_t>(y) * width + x) * 4];
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(y);
      p[2] = static_cast<uint8_t>(x * 7 + y * 3);
      p[3] = 255;
    }
  }
  absl::StatusOr<std::string> png = EncodePng(PngPixels{.width = width,
                                                        .height = height,
                                                        .order = PngPixels::Order::kRgba,
                                                        .stride = static_cast<size_t>(width) * 4,
                                                        .data = source.rgba.data()});
  ASSERT_TRUE(png.ok()) << png.status();

  std::map<std::tuple<int, int, int>, Image> tiles;
  TilePyramidBuilder builder(width, height, tile,
                             [&](int level, int x, int y, const std::string& t) {
                               tiles[{level, x, y}] = Decode(t);
                               return absl::OkStatus();
                             });
  EXPECT_EQ(builder.info().levels, 4);  // 300 -> 150 -> 75 -> 38
  absl::StatusOr<std::unique_ptr<PngRowReader>> reader =
      PngRowReader::Create([](int, int) { return absl::OkStatus(); },
                           [&](int, absl::Span<const uint8_t> row) { return builder.AddRow(row); });
  ASSERT_TRUE(reader.ok());
  ASSERT_TRUE((*reader)->Feed(*png).ok());
  ASSERT_TRUE((*reader)->Finish().ok());
  ASSERT_TRUE(builder.Finish().ok());

  // Level 0: every pixel where it was, the edge tiles cut short.
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const Image& t = tiles.at({0, x / tile, y / tile});
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(t.at(x % tile, y % tile, c), source.at(x, y, c)) << x << "," << y;
      }
    }
  }
  EXPECT_EQ(tiles.at({0, 4, 2}).width, 300 - 4 * 64);
  EXPECT_EQ(tiles.at({0, 4, 2}).height, 170 - 2 * 64);
  // Level 1: the means of 2 x 2 blocks.
  const Image& l1 = tiles.at({1, 0, 0});
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const int sum = source.at(2 * x, 2 * y, 2) + source.at(2 * x + 1, 2 * y, 2) +
                      source.at(2 * x, 2 * y + 1, 2) + source.at(2 * x + 1, 2 * y + 1, 2);
      ASSERT_EQ(l1.at(x, y, 2), (sum + 2) / 4) << x << "," << y;
    }
  }
  // The last level is one tile holding the whole image.
  EXPECT_EQ(tiles.count({3, 0, 0}), 1u);
  EXPECT_EQ(tiles.count({3, 1, 0}), 0u);
  EXPECT_EQ(tiles.at({3, 0, 0}).width, 38);
  EXPECT_EQ(tiles.at({3, 0, 0}).height, 22);
}

TEST(TilePyramidTest, ATruncatedPngIsAnError) {
  std::vector<uint8_t> pixels(16 * 16 * 4, 100);
  absl::StatusOr<std::string> png = EncodePng(PngPixels{.width = 16,
                                                        .height = 16,
                                                        .order = PngPixels::Order::kRgba,
                                                        .stride = 16 * 4,
                                                        .data = pixels.data()});
  ASSERT_TRUE(png.ok());
  absl::StatusOr<std::unique_ptr<PngRowReader>> reader =
      PngRowReader::Create([](int, int) { return absl::OkStatus(); },
                           [](int, absl::Span<const uint8_t>) { return absl::OkStatus(); });
  ASSERT_TRUE(reader.ok());
  (*reader)->Feed(absl::string_view(*png).substr(0, png->size() / 2)).IgnoreError();
  EXPECT_FALSE((*reader)->Finish().ok());
  absl::StatusOr<std::unique_ptr<PngRowReader>> garbage =
      PngRowReader::Create([](int, int) { return absl::OkStatus(); },
                           [](int, absl::Span<const uint8_t>) { return absl::OkStatus(); });
  ASSERT_TRUE(garbage.ok());
  EXPECT_FALSE((*garbage)->Feed("not a png at all").ok());
}

}  // namespace
}  // namespace scanforge::http
