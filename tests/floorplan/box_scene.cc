#include "tests/floorplan/box_scene.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>

#include "common/survey/survey_writer.h"

namespace scanforge {
namespace {

// Where the ray o + t d first enters `box` (t > 0), if it does.
std::optional<double> Hit(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& o,
                          const Eigen::Vector3d& d) {
  double t0 = 1e-9, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < box.min()[a] || o[a] > box.max()[a]) return std::nullopt;
      continue;
    }
    double lo = (box.min()[a] - o[a]) / d[a], hi = (box.max()[a] - o[a]) / d[a];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

}  // namespace

void AddRoom(BoxScene& scene, double length, double width, double height) {
  const double t = 0.2;
  scene.boxes.emplace_back(Eigen::Vector3d(-t, -t, -t), Eigen::Vector3d(length + t, width + t, 0));
  scene.boxes.emplace_back(Eigen::Vector3d(-t, -t, height),
                           Eigen::Vector3d(length + t, width + t, height + t));
  scene.boxes.emplace_back(Eigen::Vector3d(-t, -t, 0), Eigen::Vector3d(0, width + t, height));
  scene.boxes.emplace_back(Eigen::Vector3d(length, -t, 0),
                           Eigen::Vector3d(length + t, width + t, height));
  scene.boxes.emplace_back(Eigen::Vector3d(0, -t, 0), Eigen::Vector3d(length, 0, height));
  scene.boxes.emplace_back(Eigen::Vector3d(0, width, 0),
                           Eigen::Vector3d(length, width + t, height));
}

absl::StatusOr<v1::SurveyRecord> WriteBoxSurvey(const BoxScene& scene, Store* store,
                                                const std::string& survey_id) {
  SurveyWriter writer(store, Fence{}, survey_id, "g", SurveyWriterOptions());
  std::mt19937_64 random(7);
  std::normal_distribution<double> noise(0.0, scene.range_noise);
  const int azimuths = static_cast<int>(std::round(2 * std::numbers::pi / scene.step_rad));
  const int elevations = static_cast<int>(std::round(std::numbers::pi / scene.step_rad));
  for (size_t s = 0; s < scene.stations.size(); ++s) {
    const Eigen::Vector3d& o = scene.stations[s];
    ScanInfo info;
    info.name = "station" + std::to_string(s);
    if (scene.write_origins) info.origin = o;
    info.pose.translation = o;
    if (absl::Status st = writer.BeginScan(info, "box scene"); !st.ok()) return st;
    std::vector<const Eigen::AlignedBox3d*> boxes;
    for (const Eigen::AlignedBox3d& b : scene.boxes) boxes.push_back(&b);
    for (const auto& [scan, box] : scene.transient) {
      if (scan == static_cast<int>(s)) boxes.push_back(&box);
    }
    PointBlock block;
    block.Reset(0);
    for (int e = 1; e < elevations; ++e) {
      const double el = -std::numbers::pi / 2 + e * scene.step_rad;
      for (int a = 0; a < azimuths; ++a) {
        const double az = a * scene.step_rad;
        const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
        double best = std::numeric_limits<double>::infinity();
        for (const Eigen::AlignedBox3d* b : boxes) {
          if (std::optional<double> t = Hit(*b, o, d); t && *t < best) best = *t;
        }
        if (!std::isfinite(best)) continue;
        // In the scan's frame: the pose adds the origin.
        const Eigen::Vector3d p = d * (best + noise(random));
        block.x.push_back(p.x());
        block.y.push_back(p.y());
        block.z.push_back(p.z());
      }
    }
    if (absl::Status st = writer.Add(block); !st.ok()) return st;
    if (absl::Status st = writer.EndScan(); !st.ok()) return st;
  }
  absl::StatusOr<v1::SurveyRecord> record = writer.Finish(survey_id, 0);
  if (!record.ok()) return record.status();
  const StoreWrite commit = SurveyWriter::Commit(*record);
  if (absl::Status st = store->Write(Fence{}, {&commit, 1}); !st.ok()) return st;
  return record;
}

}  // namespace scanforge
