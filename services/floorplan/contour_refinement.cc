#include "services/floorplan/contour_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace scanforge {

std::vector<Polyline> TraceContours(const BinaryImage& image, const GridFrame& frame) {
  std::vector<Polyline> lines;
  if (image.width == 0 || image.height == 0) return lines;
  // A free border around the image, so that occupied pixels on its edge get a contour there.
  cv::Mat padded(image.height + 2, image.width + 2, CV_8U, cv::Scalar(0));
  cv::Mat(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.pixels.data()))
      .copyTo(padded(cv::Rect(1, 1, image.width, image.height)));
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(padded, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  for (const std::vector<cv::Point>& contour : contours) {
    // The edge of the surveyed extent is not a contour of anything in it.
    const bool on_edge = std::any_of(contour.begin(), contour.end(), [&](const cv::Point& p) {
      return p.x == 1 || p.y == 1 || p.x == image.width || p.y == image.height;
    });
    if (on_edge) continue;
    Polyline line;
    line.points.reserve(contour.size());
    for (const cv::Point& p : contour) {
      line.points.emplace_back(frame.CenterX(p.x - 1), frame.CenterY(p.y - 1));
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

BinaryImage BorderBand(const BinaryImage& image, int radius_px) {
  BinaryImage band{.width = image.width,
                   .height = image.height,
                   .pixels = std::vector<uint8_t>(image.pixels.size(), 0)};
  if (image.width == 0 || image.height == 0) return band;
  const cv::Mat in(image.height, image.width, CV_8U, const_cast<uint8_t*>(image.pixels.data()));
  cv::Mat out(image.height, image.width, CV_8U, band.pixels.data());
  const cv::Mat cross = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::morphologyEx(in, out, cv::MORPH_GRADIENT, cross);
  if (radius_px > 0) {
    cv::dilate(out, out,
               cv::getStructuringElement(cv::MORPH_RECT, {2 * radius_px + 1, 2 * radius_px + 1}));
  }
  return band;
}

void ProjectedPoints::Add(double x, double y) {
  const int64_t qx = std::llround(x / quantum_), qy = std::llround(y / quantum_);
  if (!seen_.insert(Pack(qx, qy)).second) return;
  const double px = qx * quantum_, py = qy * quantum_;
  buckets_[Pack(static_cast<int64_t>(std::floor(px / cell_)),
                static_cast<int64_t>(std::floor(py / cell_)))]
      .emplace_back(static_cast<float>(px), static_cast<float>(py));
}

std::optional<Eigen::Vector2d> ProjectedPoints::Nearest(const Eigen::Vector2d& p,
                                                        double radius) const {
  const int64_t cx = static_cast<int64_t>(std::floor(p.x() / cell_));
  const int64_t cy = static_cast<int64_t>(std::floor(p.y() / cell_));
  double best = radius * radius;
  std::optional<Eigen::Vector2d> nearest;
  for (int64_t dy = -1; dy <= 1; ++dy) {
    for (int64_t dx = -1; dx <= 1; ++dx) {
      auto it = buckets_.find(Pack(cx + dx, cy + dy));
      if (it == buckets_.end()) continue;
      for (const Eigen::Vector2f& q : it->second) {
        const double d = (q.cast<double>() - p).squaredNorm();
        if (d <= best) {
          best = d;
          nearest = q.cast<double>();
        }
      }
    }
  }
  return nearest;
}

Polyline RefineContour(const Polyline& line, const ProjectedPoints& points, double step,
                       double radius) {
  Polyline out{.points = {}, .closed = line.closed};
  const size_t n = line.points.size();
  if (n == 0) return out;
  const size_t edges = line.closed ? n : n - 1;
  auto emit = [&](const Eigen::Vector2d& b) {
    const Eigen::Vector2d moved = points.Nearest(b, radius).value_or(b);
    if (out.points.empty() || (out.points.back() - moved).squaredNorm() > 1e-12) {
      out.points.push_back(moved);
    }
  };
  for (size_t e = 0; e < edges; ++e) {
    const Eigen::Vector2d& a = line.points[e];
    const Eigen::Vector2d& b = line.points[(e + 1) % n];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step - 1e-9)));
    for (int i = 0; i < pieces; ++i) emit(a + (b - a) * (static_cast<double>(i) / pieces));
  }
  if (!line.closed) emit(line.points.back());
  if (line.closed && out.points.size() > 1 &&
      (out.points.front() - out.points.back()).squaredNorm() <= 1e-12) {
    out.points.pop_back();
  }
  return out;
}

}  // namespace scanforge
