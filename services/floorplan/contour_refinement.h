#ifndef SCANFORGE_SERVICES_FLOORPLAN_CONTOUR_REFINEMENT_H_
#define SCANFORGE_SERVICES_FLOORPLAN_CONTOUR_REFINEMENT_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "Eigen/Core"
#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "common/raster/height_grid.h"
#include "services/floorplan/plan_image.h"
#include "services/floorplan/polyline.h"

namespace scanforge {

// The contours of the occupied regions of `image` (outer borders and holes alike) along the
// cracks between occupied and free pixels, in world coordinates of `frame`: a vertex at each
// turn, so a corner of the image is a vertex of its contour (a contour through the border
// pixels' centres cuts every inner corner by a diagonal). Those that touch the image's edge (the
// outline of the surveyed extent, not of anything in it) are left out.
std::vector<Polyline> TraceContours(const BinaryImage& image, const GridFrame& frame);

// The pixels within `radius_px` of a border between occupied and free pixels of `image`: where
// the points the refinement may snap to lie.
BinaryImage BorderBand(const BinaryImage& image, int radius_px);

// A^⊥ (§4.2.4): measured points projected on z = 0, deduplicated at `quantum` metres, in buckets
// of `cell` metres for the nearest-point queries of (4.3).
class ProjectedPoints {
 public:
  ProjectedPoints(double cell, double quantum) : cell_(cell), quantum_(quantum) {}

  void Add(double x, double y);
  // The nearest point within `radius` (<= cell) of (x, y), if any.
  std::optional<Eigen::Vector2d> Nearest(const Eigen::Vector2d& p, double radius) const;
  size_t size() const { return seen_.size(); }

 private:
  static uint64_t Pack(int64_t a, int64_t b) {
    return (static_cast<uint64_t>(a) << 32) ^ static_cast<uint32_t>(b);
  }
  double cell_;
  double quantum_;
  absl::flat_hash_set<uint64_t> seen_;
  absl::flat_hash_map<uint64_t, std::vector<Eigen::Vector2f>> buckets_;
};

// (4.3): `line` up-sampled to pieces of at most `step` metres, each vertex moved to its nearest
// point of A^⊥ within `radius` (kept where there is none); consecutive equal vertices merged.
Polyline RefineContour(const Polyline& line, const ProjectedPoints& points, double step,
                       double radius);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_CONTOUR_REFINEMENT_H_
