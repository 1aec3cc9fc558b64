#include "services/collision/path_poses.h"

#include <cmath>

#include "Eigen/Geometry"
#include "absl/strings/str_format.h"

namespace scanforge {

std::vector<Eigen::Vector2d> SegmentSamples(const PathSegmentSpec& segment, double step) {
  if (segment.type == PathSegmentSpec::Type::kCurve) return segment.points;
  const Eigen::Vector2d from = segment.points[0], to = segment.points[1];
  const double length = (to - from).norm();
  std::vector<Eigen::Vector2d> samples;
  const auto steps = static_cast<int64_t>(std::floor(length / step));
  for (int64_t k = 0; k <= steps; ++k) {
    samples.push_back(from + (to - from) * (static_cast<double>(k) * step / length));
  }
  // The end, unless the last step landed on it.
  if (length - static_cast<double>(steps) * step > 1e-9) samples.push_back(to);
  return samples;
}

Eigen::Matrix3d FrameOnFloor(const Eigen::Vector3d& heading, const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = up.normalized();
  const Eigen::Vector3d x = (heading - heading.dot(z) * z).normalized();
  Eigen::Matrix3d frame;
  frame.col(0) = x;
  frame.col(1) = z.cross(x);
  frame.col(2) = z;
  return frame;
}

absl::StatusOr<std::vector<VehiclePose>> PathPoses(const PathDocument& path,
                                                   const FloorSurface& floor,
                                                   const PoseOptions& options) {
  const double step = path.step > 0 ? path.step : options.step;
  std::vector<VehiclePose> poses;
  double s = 0;
  for (size_t seg = 0; seg < path.segments.size(); ++seg) {
    const PathSegmentSpec& segment = path.segments[seg];
    const std::vector<Eigen::Vector2d> samples = SegmentSamples(segment, step);
    bool moves = false;
    for (size_t i = 1; i < samples.size(); ++i) moves |= samples[i] != samples[i - 1];
    if (!moves) {
      return absl::InvalidArgumentError(
          absl::StrFormat("path segment %d: its samples do not move", seg));
    }
    std::vector<Eigen::Vector3d> points;  // on the floor
    std::vector<Eigen::Vector3d> ups;
    for (size_t i = 0; i < samples.size(); ++i) {
      const Eigen::Vector2d& p = samples[i];
      const std::optional<double> z = floor.HeightAt(p.x(), p.y());
      const std::optional<Eigen::Vector3d> up =
          floor.NormalAt(p.x(), p.y(), options.normal_baseline);
      if (!z.has_value() || !up.has_value()) {
        return absl::InvalidArgumentError(
            absl::StrFormat("path segment %d: sample %d at (%.3f, %.3f) is off the surveyed floor",
                            seg, i, p.x(), p.y()));
      }
      points.emplace_back(p.x(), p.y(), *z);
      ups.push_back(*up);
    }
    Eigen::Vector3d heading = Eigen::Vector3d::UnitX();
    for (size_t i = 0; i < samples.size(); ++i) {
      if (i > 0) s += (samples[i] - samples[i - 1]).norm();
      // Towards the next sample that lies elsewhere, on the floor; the last keeps the heading.
      for (size_t j = i + 1; j < samples.size(); ++j) {
        if (samples[j] != samples[i]) {
          heading = points[j] - points[i];
          break;
        }
      }
      const Eigen::Vector3d forward =
          segment.direction == TravelDirection::kBackward ? -heading : heading;
      poses.push_back({.segment = static_cast<int>(seg),
                       .sample = static_cast<int>(i),
                       .s = s,
                       .position = points[i],
                       .rotation = FrameOnFloor(forward, ups[i])});
    }
  }
  return poses;
}

}  // namespace scanforge
