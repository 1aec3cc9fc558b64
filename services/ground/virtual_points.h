#ifndef SCANFORGE_SERVICES_GROUND_VIRTUAL_POINTS_H_
#define SCANFORGE_SERVICES_GROUND_VIRTUAL_POINTS_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "scanforge/v1/survey.pb.h"

namespace scanforge {

// Phase 1 of the ground segmentation (thesis §3.3.1): one "virtual point" on the floor below
// each station, from the height histogram of the returns just outside the blind cone.
struct VirtualPointOptions {
  // The elevation band [phi1, phi2] (scanner frame, degrees). With auto_band, phi1 is the lowest
  // elevation the scan has returns at (the edge of its blind cone) and phi2 = phi1 + band_width.
  bool auto_band = true;
  double phi1_deg = -55;
  double band_width_deg = 10;
  // A bin joins the peak when it holds more than beta times the peak bin (thesis β ∈ [0, 1]).
  double beta = 0.25;
  // The recursive neighbour search looks this many bins past the peak's current edge, so a
  // secondary peak separated by a short dip joins the main one (thesis Fig. 3.2).
  int neighbour_bins = 2;
};

struct VirtualPoint {
  uint32_t scan = 0;  // ScanRecord::index
  std::string scan_name;
  Eigen::Vector3d point =
      Eigen::Vector3d::Zero();  // [x_j, y_j, e_j]: the station's xy, the floor height (3.1, 3.2)
  double station_z = 0;         // z_j, the scanner centre's height
  double band_low_deg = 0;      // φ1 used, scanner-frame elevation: the blind cone's edge (3.9)
  double accuracy = 0;          // α_j (3.3)
  uint64_t peak_count = 0;      // b_pj
  int peak_width = 0;           // w_j, in bins
  double peak_span = 0;         // η_j = w_j Δh (m), the virtual point's height uncertainty (3.7)
  uint64_t band_count = 0;      // returns in the band
  // The horizontal radius of the band's outer ring on the floor, (z_j - e_j) / tan|φ2|: e_j is a
  // height measured that far from the station, not under it (0 when the band reaches the
  // horizon).
  double ring_radius = 0;
};

// The virtual point of one scan; NOT_FOUND (naming the scan) when it has no origin or no returns
// in its band, FAILED_PRECONDITION when its histogram has no clear peak. Accuracy is left 0: it
// needs every scan's peak (ScoreVirtualPoints).
absl::StatusOr<VirtualPoint> ExtractVirtualPoint(const v1::ScanRecord& scan,
                                                 const VirtualPointOptions& options);

// α_j = ½ b_pj / b* + ½ w* / w_j over the given points (3.3).
void ScoreVirtualPoints(std::vector<VirtualPoint>& points);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_VIRTUAL_POINTS_H_
