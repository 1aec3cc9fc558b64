#include "services/ground/virtual_point_filter.h"

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace scanforge {

double VirtualPointSlope(const VirtualPoint& a, const VirtualPoint& b) {
  const double dz = std::abs(a.point.z() - b.point.z());
  const double d = std::hypot(a.point.x() - b.point.x(), a.point.y() - b.point.y());
  if (d == 0) return dz == 0 ? 0 : std::numeric_limits<double>::infinity();
  return dz / d;
}

VirtualPointSelection FilterVirtualPoints(std::vector<VirtualPoint> points,
                                          const VirtualPointFilterOptions& options) {
  VirtualPointSelection selection;
  // One point per station: the most accurate of the scans taken from it.
  std::sort(points.begin(), points.end(),
            [](const VirtualPoint& a, const VirtualPoint& b) { return a.accuracy > b.accuracy; });
  std::vector<VirtualPoint> nodes;
  for (VirtualPoint& p : points) {
    const VirtualPoint* same = nullptr;
    for (const VirtualPoint& kept : nodes) {
      if (std::hypot(kept.point.x() - p.point.x(), kept.point.y() - p.point.y()) <=
          options.same_station_m) {
        same = &kept;
        break;
      }
    }
    if (same != nullptr) {
      selection.removed.push_back(
          {p, absl::StrFormat("scan %d from the same station is more accurate (α %.3f vs %.3f)",
                              same->scan, same->accuracy, p.accuracy)});
    } else {
      nodes.push_back(std::move(p));
    }
  }

  const size_t n = nodes.size();
  std::vector<std::vector<bool>> inconsistent(n, std::vector<bool>(n, false));
  std::vector<int> degree(n, 0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (VirtualPointSlope(nodes[i], nodes[j]) > options.max_slope) {
        inconsistent[i][j] = inconsistent[j][i] = true;
        ++degree[i];
        ++degree[j];
      }
    }
  }
  std::vector<bool> alive(n, true);
  auto remove = [&](size_t i, const std::string& reason) {
    alive[i] = false;
    for (size_t j = 0; j < n; ++j) {
      if (alive[j] && inconsistent[i][j]) --degree[j];
    }
    selection.removed.push_back({nodes[i], reason});
  };
  while (true) {
    size_t worst = n;
    for (size_t i = 0; i < n; ++i) {
      // Ties go to the less accurate point (nodes are sorted by accuracy, best first).
      if (alive[i] && degree[i] > 1 && (worst == n || degree[i] >= degree[worst])) worst = i;
    }
    if (worst == n) break;
    remove(worst, absl::StrFormat("slope above I_max = %.3f to %d other virtual points",
                                  options.max_slope, degree[worst]));
  }
  std::vector<size_t> last;
  for (size_t i = 0; i < n; ++i) {
    if (alive[i] && degree[i] == 1) last.push_back(i);
  }
  for (size_t i : last) {
    alive[i] = false;
    selection.removed.push_back(
        {nodes[i], absl::StrFormat("one residual inconsistent edge (slope above I_max = %.3f)",
                                   options.max_slope)});
  }
  for (size_t i = 0; i < n; ++i) {
    if (alive[i]) selection.inliers.push_back(nodes[i]);
  }
  return selection;
}

}  // namespace scanforge
