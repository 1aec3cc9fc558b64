#ifndef SCANFORGE_SERVICES_SCANPLAN_VISIBILITY_H_
#define SCANFORGE_SERVICES_SCANPLAN_VISIBILITY_H_

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "services/scanplan/coverage_model.h"
#include "services/scanplan/plan_grid.h"

namespace scanforge {

// Floor cells (row + dy, col + x0 .. col + x0 + length - 1) seen from the station in (row, col).
struct VisibilityRun {
  int16_t dy;
  int16_t x0;
  int16_t length;
};

// What one station sees, by (6.5) and (6.11): v = W A^H A^V D. The runs hold exactly the floor
// cells with v = 1 (and c > 0), in order of dy then x0.
//
// W (6.7): a cell is occluded when its centre lies in the intersection of the three half planes
// of some segment γ (beyond γ's line, between the rays through its ends), which is to say when
// the straight beam from the station's foot to the centre crosses γ. The union over γ of those
// regions is the complement of the visibility polygon of the segments around the station, so
// each station sweeps the segments within reach by angle once (nearest segment per angular
// interval), builds that star-shaped polygon and fills it row by row: exact per cell centre, and
// proportional to the segments near the station and the cells it sees, not to cells × segments.
// Segments aligned with the station (zero angular width) occlude nothing.
// A^H (6.8): a Γ cell is seen only if the beam meets its segment at α <= θmax from the normal.
// A^V, D (6.9, 6.10): the model's annulus.
class VisibilityComputer {
 public:
  VisibilityComputer(const PlanGrid& grid, const CoverageModel& model);

  // The runs of the station in `cell` into `runs` (cleared first); returns Σ c over them, the
  // denominator of (6.3) and (6.13).
  double Compute(int64_t cell, std::vector<VisibilityRun>& runs);

 private:
  struct Piece {
    Eigen::Vector2d p, q;  // relative to the station, p to q counter-clockwise
    double a0, a1;         // their angles, a0 < a1 within [-π, π]
  };
  void AddPiece(const Eigen::Vector2d& p, const Eigen::Vector2d& q);
  void BuildPolygon();
  void FillRows(int64_t cell, std::vector<VisibilityRun>& runs, double* total);

  const PlanGrid& grid_;
  const CoverageModel& model_;
  std::vector<int32_t> nearby_;
  std::vector<Piece> pieces_;
  std::vector<double> angles_;
  std::vector<int32_t> by_start_;
  std::vector<int32_t> active_;
  std::vector<Eigen::Vector2d> polygon_;
  std::vector<std::vector<double>> crossings_;  // per row offset + reach
};

// The runs of many stations, stored in chunks filled in parallel: about 6 bytes per run, a few
// hundred runs per station, never a cells × stations matrix.
class VisibilitySet {
 public:
  size_t size() const { return totals_.size(); }
  int64_t cell(size_t i) const { return cells_[i]; }
  absl::Span<const VisibilityRun> Runs(size_t i) const {
    const std::vector<VisibilityRun>& chunk = chunks_[i / kChunk];
    return absl::MakeConstSpan(chunk.data() + begin_[i], count_[i]);
  }
  double Total(size_t i) const { return totals_[i]; }
  int64_t run_count() const;
  double MiB() const;
  // The visibility of the stations in `cells`, on `threads` threads.
  static absl::StatusOr<VisibilitySet> Compute(const PlanGrid& grid, const CoverageModel& model,
                                               const std::vector<int64_t>& cells, int threads);

 private:
  static constexpr size_t kChunk = 512;
  std::vector<int64_t> cells_;
  std::vector<std::vector<VisibilityRun>> chunks_;
  std::vector<uint32_t> begin_;  // per station, into its chunk
  std::vector<uint32_t> count_;
  std::vector<double> totals_;
};

// c of (6.4) from the station in `station_cell` at `cell` (0 where not visible): a look-up in
// its runs.
float CoverageAt(const PlanGrid& grid, const CoverageModel& model, int64_t station_cell,
                 absl::Span<const VisibilityRun> runs, int64_t cell);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_VISIBILITY_H_
