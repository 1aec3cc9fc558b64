#include "services/floorplan/plan_image.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace scanforge {

void CloseAndFill(BinaryImage& image, double pixel_m, double closing_m, double fill_m2) {
  if (image.width == 0 || image.height == 0) return;
  cv::Mat mat(image.height, image.width, CV_8U, image.pixels.data());
  // A square element one pixel wider than κ closes every gap up to κ wide; square, not round,
  // so the right-angled corners of walls and racks are kept.
  const int half = static_cast<int>(std::ceil(closing_m / pixel_m / 2 - 1e-9));
  if (half > 0) {
    const cv::Mat element = cv::getStructuringElement(cv::MORPH_RECT, {2 * half + 1, 2 * half + 1});
    // Outside the image counts as occupied, so closing does not eat into the border.
    cv::morphologyEx(mat, mat, cv::MORPH_CLOSE, element, {-1, -1}, 1, cv::BORDER_CONSTANT,
                     cv::Scalar(1));
  }
  const double fill_pixels = fill_m2 / (pixel_m * pixel_m);
  if (fill_pixels <= 0) return;
  cv::Mat free = (mat == 0) / 255;
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(free, labels, stats, centroids, 4, CV_32S);
  std::vector<uint8_t> fill(static_cast<size_t>(count), 0);
  for (int label = 1; label < count; ++label) {
    fill[label] = stats.at<int>(label, cv::CC_STAT_AREA) < fill_pixels;
  }
  for (int row = 0; row < image.height; ++row) {
    const int* line = labels.ptr<int>(row);
    uint8_t* out = mat.ptr<uint8_t>(row);
    for (int col = 0; col < image.width; ++col) {
      if (fill[line[col]]) out[col] = 1;
    }
  }
}

BinaryImage StructuralElements(const ColumnRasters& rasters, const FloorplanOptions& options) {
  const VoxelFrame& f = rasters.frame;
  BinaryImage s{.width = f.nx,
                .height = f.ny,
                .pixels = std::vector<uint8_t>(rasters.structural_count.size())};
  const double threshold = options.structural_fraction * f.nz;
  for (size_t i = 0; i < s.pixels.size(); ++i) {
    s.pixels[i] = rasters.structural_count[i] >= threshold;
  }
  CloseAndFill(s, f.size, options.closing_m, options.region_fill_m2);
  return s;
}

BinaryImage PlanImage(const ColumnRasters& rasters, size_t limit, const BinaryImage& structural,
                      const FloorplanOptions& options) {
  const VoxelFrame& f = rasters.frame;
  const double levels = (rasters.height_limits[limit] - f.size) / f.size;
  // (4.2) rounds the column's level count up; the "unknown = occupied" variant (§4.3) down.
  const double empty_enough = options.empty_fraction * std::ceil(levels - 1e-9);
  const double empty_occupied = options.empty_fraction * std::floor(levels + 1e-9);
  const std::vector<uint16_t>& empty = rasters.empty_count[limit];
  const std::vector<uint8_t>& full = rasters.full_below_limit[limit];
  BinaryImage p{.width = f.nx, .height = f.ny, .pixels = std::vector<uint8_t>(full.size())};
  for (size_t i = 0; i < p.pixels.size(); ++i) {
    switch (options.unknown) {
      case UnknownSpace::kStructural:
        p.pixels[i] = full[i] ? 1 : (empty[i] >= empty_enough ? 0 : structural.pixels[i]);
        break;
      case UnknownSpace::kEmpty:
        p.pixels[i] = full[i];
        break;
      case UnknownSpace::kOccupied:
        p.pixels[i] = full[i] || empty[i] < empty_occupied;
        break;
    }
  }
  CloseAndFill(p, f.size, options.closing_m, options.region_fill_m2);
  return p;
}

}  // namespace scanforge
