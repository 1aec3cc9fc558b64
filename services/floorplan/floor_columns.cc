#include "services/floorplan/floor_columns.h"

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace scanforge {

absl::StatusOr<HeightGrid> FloorColumns(const FloorSurface& floor, const VoxelFrame& frame) {
  const GridFrame columns = frame.Columns();
  HeightGrid grid(columns);
  cv::Mat missing(columns.height, columns.width, CV_8U);
  int64_t known = 0;
  for (int row = 0; row < columns.height; ++row) {
    for (int col = 0; col < columns.width; ++col) {
      const std::optional<double> z = floor.HeightAt(columns.CenterX(col), columns.CenterY(row));
      if (z) grid.at(col, row) = static_cast<float>(*z);
      missing.at<uint8_t>(row, col) = z ? 0 : 1;
      known += z.has_value();
    }
  }
  if (known == 0) {
    return absl::FailedPreconditionError(
        "the ground result has no floor height inside the survey's extent");
  }
  if (known == columns.cells()) return grid;
  // Each missing column takes the value of its nearest known one (labels of the zero pixels).
  cv::Mat distance, labels;
  cv::distanceTransform(missing, distance, labels, cv::DIST_L2, cv::DIST_MASK_5,
                        cv::DIST_LABEL_PIXEL);
  std::vector<float> by_label;
  by_label.reserve(static_cast<size_t>(known) + 1);
  by_label.push_back(HeightGrid::kNoData);
  for (int row = 0; row < columns.height; ++row) {
    for (int col = 0; col < columns.width; ++col) {
      if (missing.at<uint8_t>(row, col) != 0) continue;
      const int label = labels.at<int>(row, col);
      if (label >= static_cast<int>(by_label.size()))
        by_label.resize(label + 1, HeightGrid::kNoData);
      by_label[label] = grid.at(col, row);
    }
  }
  for (int row = 0; row < columns.height; ++row) {
    for (int col = 0; col < columns.width; ++col) {
      if (missing.at<uint8_t>(row, col) == 0) continue;
      grid.at(col, row) = by_label[labels.at<int>(row, col)];
    }
  }
  return grid;
}

}  // namespace scanforge
