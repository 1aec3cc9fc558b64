#ifndef SCANFORGE_SERVICES_FLOORPLAN_RANGE_IMAGES_H_
#define SCANFORGE_SERVICES_FLOORPLAN_RANGE_IMAGES_H_

#include <cstdint>
#include <vector>

#include "Eigen/Core"

namespace scanforge {

// Every scan's nearest return per direction, in bins of `bin_rad` azimuth × elevation around its
// origin: what a scan saw, to ask whether it saw through a place another scan found occupied.
// A bin keeps its nearest return, so a bin that a silhouette edge crosses answers with the
// object, never with what lies behind it. Add may be called from several threads.
class RangeImages {
 public:
  // `steps`: each scan's angular step (rad), which bounds what it can vouch for.
  RangeImages(std::vector<Eigen::Vector3d> origins, std::vector<double> steps, double bin_rad);

  double bin_rad() const { return bin_; }
  size_t bytes() const { return ranges_.size() * sizeof(uint16_t); }

  void Add(uint32_t scan, const Eigen::Vector3d& point);
  // Whether `scan` measured beyond `point` by at least `margin` metres in every bin within one
  // of the point's direction: it saw through it. False where it has no return there, and where
  // its rays lie farther apart than `max_spacing` at the point's range: an object thinner than
  // that (a rack's upright, a beam) may fall between them and look seen through.
  bool SawThrough(uint32_t scan, const Eigen::Vector3d& point, double margin,
                  double max_spacing) const;

 private:
  static constexpr uint16_t kNone = 0xffff;
  static constexpr double kUnit = 0.01;  // m a count: 655 m at most

  size_t Bin(uint32_t scan, int az, int el) const {
    return (static_cast<size_t>(scan) * elevations_ + el) * azimuths_ + az;
  }
  void Direction(uint32_t scan, const Eigen::Vector3d& point, int* az, int* el,
                 double* range) const;

  std::vector<Eigen::Vector3d> origins_;
  std::vector<double> steps_;
  double bin_;
  int azimuths_, elevations_;
  std::vector<uint16_t> ranges_;  // per scan, row-major by elevation; centimetres
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_RANGE_IMAGES_H_
