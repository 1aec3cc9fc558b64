#ifndef SCANFORGE_SERVICES_SCANPLAN_COVERAGE_MODEL_H_
#define SCANFORGE_SERVICES_SCANPLAN_COVERAGE_MODEL_H_

#include <vector>

#include "services/scanplan/scanplan_options.h"

namespace scanforge {

// The laser model of §6.2.1 and the parts of visibility that depend on the distance alone.
//
// F_δ (6.6): the horizontal scan lines falling in a cell of size δ at horizontal distance ρ from
// the scanner, read as the vertical angle between the beams through the cell's near and far edges
// (ρ - δ/2 and ρ + δ/2 from the foot of a laser at height h) over the angular resolution r:
//     F_δ(ρ) = [atan((2ρ + δ) / 2h) - atan((2ρ - δ) / 2h)] / r.
// (The transcription's "2√(x² + y² ± δ)" puts δ under the root, which is not a length; the
// thesis's own words, "the difference of the vertical angles of the outer beams that hit the
// cell", give the form above.)
//
// c of (6.4) is min(F_δ, R δ²) wherever A^V (6.9) and D (6.10) hold: θmin < β < θmax with
// β = atan(ρ / h) the vertical incidence on the floor, and d- < √(ρ² + h²) < d+. Both are
// conditions on ρ alone, so they make an annulus lo < ρ < hi around the station.
class CoverageModel {
 public:
  explicit CoverageModel(const ScanplanOptions& options);

  // (6.6) at horizontal distance rho (m).
  double F(double rho) const;
  // c = min(F, R δ²) × A^V × D for the cell dx, dy cells from the station's (|dx|, |dy| <= reach).
  float c(int dy, int dx) const { return table_[(dy + reach_) * stride_ + dx + reach_]; }
  // The row dy of that table, indexed by dx + reach().
  const float* Row(int dy) const { return table_.data() + (dy + reach_) * stride_; }
  // A^V × D for the offset (the annulus, in cells²).
  bool InRange(int dy, int dx) const {
    const double d2 = static_cast<double>(dx) * dx + static_cast<double>(dy) * dy;
    return d2 > lo2_ && d2 < hi2_;
  }
  // No cell farther than this (cells, either axis) is in range.
  int reach() const { return reach_; }
  double target() const { return target_; }  // R δ²
  double cell() const { return cell_; }
  // cos θmax: (6.8) lets a beam hit a segment's cell when |cos α| >= this.
  double cos_max_incidence() const { return cos_max_incidence_; }
  double max_distance_m() const { return max_distance_m_; }

 private:
  double cell_;
  double height_;
  double resolution_;  // rad
  double target_;
  double lo2_;  // cells²
  double hi2_;
  double cos_max_incidence_;
  double max_distance_m_;
  int reach_;
  int stride_;
  std::vector<float> table_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_COVERAGE_MODEL_H_
