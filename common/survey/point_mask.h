#ifndef SCANFORGE_COMMON_SURVEY_POINT_MASK_H_
#define SCANFORGE_COMMON_SURVEY_POINT_MASK_H_

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "absl/container/flat_hash_map.h"
#include "absl/container/flat_hash_set.h"
#include "absl/status/statusor.h"
#include "common/store/store.h"
#include "common/survey/cleaning_region.h"
#include "scanforge/v1/survey_edit.pb.h"

namespace scanforge {

// Why a point is excluded, if it is.
enum class Exclusion : uint8_t {
  kNone,     // in no region and not moving, or the newest region holding it keeps it
  kCleaned,  // the newest cleaning region holding it removes it
  kMoving,   // the moving-objects record flags it and no cleaning region holds it
};

// The survey's per-point exclusions (its cleaning records and its moving-objects record), which
// the reader applies as it yields points. A survey without records has an empty mask, which
// costs nothing. Cheap to copy: the records are shared.
class PointMask {
 public:
  PointMask() = default;

  // From the survey's cleaning history, every version (undone and superseded versions decide
  // nothing), and its moving-objects record, if any.
  static PointMask Create(std::vector<v1::CleaningRecord> history,
                          std::optional<v1::MovingVoxels> moving);
  // The records of `survey_id` in `store`.
  static absl::StatusOr<PointMask> Load(Store& store, absl::string_view survey_id);

  bool empty() const { return state_ == nullptr; }
  // Whether any point of `scan` inside the xy box [min, max] may be excluded: when not, a block
  // there passes as it is.
  bool MayExclude(uint32_t scan, const Eigen::Vector2d& min, const Eigen::Vector2d& max) const;
  Exclusion Classify(uint32_t scan, double x, double y, double z) const;

 private:
  struct ScanVoxels {
    absl::flat_hash_set<uint64_t> keys;
    Eigen::Vector2d min, max;  // xy bounds of the voxels
  };
  struct State {
    std::vector<v1::CleaningRecord> current;  // the regions read their floor patches here
    std::vector<CleaningRegion> regions;      // oldest first: the last holding a point decides
    v1::MovingVoxels grid;                    // the moving record without its entries
    absl::flat_hash_map<uint32_t, ScanVoxels> moving;
  };
  std::optional<uint64_t> VoxelKey(double x, double y, double z) const;

  std::shared_ptr<const State> state_;
};

}  // namespace scanforge

#endif  // SCANFORGE_COMMON_SURVEY_POINT_MASK_H_
