#ifndef SCANFORGE_COMMON_SURVEY_CLEANING_REGION_H_
#define SCANFORGE_COMMON_SURVEY_CLEANING_REGION_H_

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// f_g(x, y), or none where there is no floor. The service layer supplies it from a ground result
// (common/ knows nothing of the ground service).
using FloorLookup = std::function<std::optional<double>(double x, double y)>;

// The volume a cleaning record covers: its polygon in xy (even-odd rule) and its z range,
// inclusive, above the record's floor patch when it is relative.
class CleaningRegion {
 public:
  // `record` must outlive the region (its floor patch is read in place).
  explicit CleaningRegion(const v1::CleaningRecord& record);

  bool keep() const { return keep_; }
  const Eigen::Vector2d& min() const { return min_; }
  const Eigen::Vector2d& max() const { return max_; }
  bool Holds(double x, double y, double z) const;

 private:
  bool keep_ = false;
  std::vector<Eigen::Vector2d> polygon_;
  Eigen::Vector2d min_, max_;  // of the polygon
  double z_min_ = -std::numeric_limits<double>::infinity();
  double z_max_ = std::numeric_limits<double>::infinity();
  const v1::FloorPatch* floor_ = nullptr;  // relative records
};

// The floor of `patch` at (x, y), bilinear between its nodes; where some of the four are NaN,
// the mean of the others; none outside the patch or where all four are NaN.
std::optional<double> FloorPatchHeight(const v1::FloorPatch& patch, double x, double y);

// `floor` sampled over the polygon's bounding box (one node beyond it on every side) at
// `resolution` metres, coarsened so that the patch has at most `max_nodes` nodes.
// FAILED_PRECONDITION when the floor has no height anywhere in the box.
absl::StatusOr<v1::FloorPatch> SampleFloorPatch(const v1::CleaningRecord& record,
                                                const FloorLookup& floor, double resolution,
                                                int64_t max_nodes);

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_CLEANING_REGION_H_
