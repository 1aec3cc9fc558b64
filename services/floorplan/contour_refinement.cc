#include "services/floorplan/contour_refinement.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "absl/container/inlined_vector.h"

namespace scanforge {

std::vector<Polyline> TraceContours(const BinaryImage& image, const GridFrame& frame) {
  // The cracks between occupied and free pixels, each directed with the occupied pixel on its
  // left, keyed by their start corner; corners are (x, y) = pixel corner indices.
  const int64_t stride = static_cast<int64_t>(image.width) + 1;
  struct Crack {
    int64_t end;
    int direction;  // 0 +x, 1 +y, 2 -x, 3 -y
    bool used = false;
  };
  absl::flat_hash_map<int64_t, absl::InlinedVector<Crack, 1>> cracks;
  auto occupied = [&](int col, int row) {
    return col >= 0 && row >= 0 && col < image.width && row < image.height && image.at(col, row);
  };
  auto corner = [&](int x, int y) { return static_cast<int64_t>(y) * stride + x; };
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      if (!image.at(col, row)) continue;
      if (!occupied(col, row - 1)) cracks[corner(col, row)].push_back({corner(col + 1, row), 0});
      if (!occupied(col + 1, row)) {
        cracks[corner(col + 1, row)].push_back({corner(col + 1, row + 1), 1});
      }
      if (!occupied(col, row + 1)) {
        cracks[corner(col + 1, row + 1)].push_back({corner(col, row + 1), 2});
      }
      if (!occupied(col - 1, row)) cracks[corner(col, row + 1)].push_back({corner(col, row), 3});
    }
  }
  // Loops are followed from their first corner in raster order, not in the map's order (which
  // differs from table to table): where pixels touch diagonally the start decides how the
  // cracks split into loops, and a loop's start is its first vertex, where the simplification
  // anchors; the same image must give the same polylines on every run.
  std::vector<int64_t> starts;
  starts.reserve(cracks.size());
  for (const auto& [start, outgoing] : cracks) starts.push_back(start);
  std::sort(starts.begin(), starts.end());
  std::vector<Polyline> lines;
  for (const int64_t start : starts) {
    for (Crack& first : cracks[start]) {
      if (first.used) continue;
      // Follow the loop; where two cracks leave a corner (occupied pixels touching diagonally)
      // turn left, which keeps such pixels in one region.
      std::vector<int64_t> turns;
      bool on_edge = false;
      int64_t at = start;
      Crack* crack = &first;
      int previous = -1;
      while (crack != nullptr && !crack->used) {
        crack->used = true;
        if (crack->direction != previous) turns.push_back(at);
        const int x = static_cast<int>(at % stride), y = static_cast<int>(at / stride);
        on_edge |= x == 0 || y == 0 || x == image.width || y == image.height;
        previous = crack->direction;
        at = crack->end;
        Crack* next = nullptr;
        for (int turn : {1, 0, 3}) {
          for (Crack& c : cracks[at]) {
            if (!c.used && c.direction == (previous + turn) % 4) next = &c;
          }
          if (next != nullptr) break;
        }
        crack = next;
      }
      // The edge of the surveyed extent is not a contour of anything in it.
      if (on_edge || turns.size() < 3) continue;
      Polyline line;
      for (int64_t t : turns) {
        line.points.emplace_back(
            frame.origin_x + static_cast<double>(t % stride) * frame.resolution,
            frame.origin_y + static_cast<double>(t / stride) * frame.resolution);
      }
      lines.push_back(std::move(line));
    }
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
        // Points lie on a lattice, so ties happen: the lowest (x, y) wins, whatever order the
        // threads added them in.
        if (d < best ||
            (d == best && nearest &&
             std::pair(q.x(), q.y()) < std::pair<float, float>(nearest->x(), nearest->y()))) {
          best = d;
          nearest = q.cast<double>();
        } else if (d == best && !nearest) {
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
