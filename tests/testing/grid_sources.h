#ifndef SCANFORGE_TESTS_TESTING_GRID_SOURCES_H_
#define SCANFORGE_TESTS_TESTING_GRID_SOURCES_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "common/raster/grid_file.h"
#include "common/raster/grid_source.h"

namespace scanforge {

// `grid` as a GridFile at `path`; null (and a test failure) when it cannot be written.
inline std::unique_ptr<GridFile> WriteGridFile(const std::string& path, const HeightGrid& grid) {
  absl::StatusOr<std::unique_ptr<GridFile>> file = GridFile::Create(path, grid.frame());
  EXPECT_TRUE(file.ok()) << file.status();
  if (!file.ok()) return nullptr;
  const absl::Status written =
      (*file)->Write(0, 0, grid.width(), grid.height(), grid.values().data(), grid.width());
  EXPECT_TRUE(written.ok()) << written;
  return *std::move(file);
}

// Reads through to a GridSource and records the largest window read: what a pass holds.
class WindowRecorder : public GridSource {
 public:
  explicit WindowRecorder(const GridSource& source) : source_(source) {}
  const GridFrame& frame() const override { return source_.frame(); }
  absl::Status Read(int col0, int row0, int cols, int rows, float* out) const override {
    largest_window_ = std::max(largest_window_, static_cast<int64_t>(cols) * rows);
    return source_.Read(col0, row0, cols, rows, out);
  }
  int64_t largest_window() const { return largest_window_; }

 private:
  const GridSource& source_;
  mutable int64_t largest_window_ = 0;
};

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_TESTING_GRID_SOURCES_H_
