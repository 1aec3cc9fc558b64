#ifndef SCANFORGE_SERVICES_SCANPLAN_PLAN_GRID_H_
#define SCANFORGE_SERVICES_SCANPLAN_PLAN_GRID_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "common/raster/height_grid.h"
#include "services/scanplan/floor_plan.h"

namespace scanforge {

// What a cell of the n × m grid of §6.2 is.
enum PlanCellFlag : uint8_t {
  kFloorCell = 1,      // a cell to cover: (6.2) asks R δ² lines of it
  kSegmentCell = 2,    // Γ = 1: a segment crosses the cell
  kSolidCell = 4,      // its centre lies inside a solid
  kCandidateCell = 8,  // a station may stand here: floor, no segment within one cell
  kPocketCell = 16,    // walled in apart from the floor (no way in): left out
};

// Segment ids by square buckets of cells, each segment in every bucket its bounding box, grown
// by `margin`, touches.
class SegmentBuckets {
 public:
  SegmentBuckets() = default;
  SegmentBuckets(const GridFrame& frame, const std::vector<PlanSegment>& segments, int bucket_cells,
                 double margin);

  // The ids of the segments in the buckets that [x0, x1] × [y0, y1] touches, each once, sorted.
  void Query(double x0, double y0, double x1, double y1, std::vector<int32_t>& out) const;
  // The bucket holding point (x, y), clamped to the grid.
  const std::vector<int32_t>& At(double x, double y) const;

 private:
  GridFrame frame_;
  int bucket_cells_ = 16;
  int width_ = 0;
  int height_ = 0;
  std::vector<std::vector<int32_t>> buckets_;
};

// The plan rasterised on cells of size δ: the matrix Γ, the floor to cover, the solids, the
// candidate positions. Row 0 is the southernmost; cell (col, row) is index row × width + col.
struct PlanGrid {
  GridFrame frame;
  std::vector<uint8_t> flags;
  // For each Γ cell the segment crossing it whose line passes nearest its centre (-1 elsewhere):
  // its normal is the one of (6.8).
  std::vector<int32_t> cell_segment;
  std::vector<int32_t> candidates;  // cell indices, ascending (south to north, west to east)
  std::vector<PlanSegment> segments;
  SegmentBuckets buckets;  // margin: one cell
  int64_t floor_cells = 0;
  int64_t pocket_cells = 0;

  int64_t Index(int col, int row) const { return int64_t{row} * frame.width + col; }
  int Col(int64_t cell) const { return static_cast<int>(cell % frame.width); }
  int Row(int64_t cell) const { return static_cast<int>(cell / frame.width); }
  Eigen::Vector2d Center(int64_t cell) const {
    return {frame.CenterX(Col(cell)), frame.CenterY(Row(cell))};
  }
  bool Is(int64_t cell, uint8_t flag) const { return (flags[cell] & flag) != 0; }
};

// The grid of `plan` at cell size `cell`. The floor is the plan's outline when it has one (less
// the solids), otherwise the largest region the segments wall in, its walls' cells included;
// other walled-in regions are pockets. InvalidArgument when the walls enclose nothing (an open
// outline), when no cell is left for a station, or when the grid would be too large.
absl::StatusOr<PlanGrid> BuildPlanGrid(const FloorPlan& plan, double cell);

// Distance from `p` to segment `s`.
double DistanceToSegment(const PlanSegment& s, const Eigen::Vector2d& p);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_PLAN_GRID_H_
