#ifndef SCANFORGE_SERVICES_GROUND_VIRTUAL_POINT_FILTER_H_
#define SCANFORGE_SERVICES_GROUND_VIRTUAL_POINT_FILTER_H_

#include <string>
#include <vector>

#include "services/ground/virtual_points.h"

namespace scanforge {

// Phase 2 (thesis §3.3.1, end): outlier removal on the complete graph of virtual points.
struct VirtualPointFilterOptions {
  // I_max: an edge whose slope (3.4) exceeds it is inconsistent (thesis: 0.02).
  double max_slope = 0.02;
  // Scans whose stations lie this close in xy are one station; only its best α is kept.
  double same_station_m = 0.05;
};

struct RemovedVirtualPoint {
  VirtualPoint point;
  std::string reason;
};

struct VirtualPointSelection {
  std::vector<VirtualPoint> inliers;
  std::vector<RemovedVirtualPoint> removed;
};

// Keeps one virtual point per station (the most accurate), then removes, while any node has
// more than one inconsistent edge, the node with the most (3.5); finally drops the nodes left
// with exactly one, in a single pass. Losing an inlier costs less than keeping a wrong seed.
VirtualPointSelection FilterVirtualPoints(std::vector<VirtualPoint> points,
                                          const VirtualPointFilterOptions& options);

// I_ij (3.4); infinite for two points at the same xy and different heights.
double VirtualPointSlope(const VirtualPoint& a, const VirtualPoint& b);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_VIRTUAL_POINT_FILTER_H_
