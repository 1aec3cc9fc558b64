#ifndef SCANFORGE_TESTS_FLOORPLAN_BOX_SCENE_H_
#define SCANFORGE_TESTS_FLOORPLAN_BOX_SCENE_H_

#include <string>
#include <vector>

#include "Eigen/Geometry"
#include "absl/status/statusor.h"
#include "common/store/store.h"
#include "scanforge/v1/survey.pb.h"

namespace scanforge {

// A scene of axis-aligned boxes scanned by ideal scanners: for tests that need known geometry
// and exact occlusion (what a scanner cannot see, it has no point of).
struct BoxScene {
  std::vector<Eigen::AlignedBox3d> boxes;
  std::vector<Eigen::Vector3d> stations;
  double step_rad = 0.008;
  double range_noise = 0.001;  // 1 σ, metres: keeps points off the voxels' faces, as real ones are
  bool write_origins = true;
  // Boxes present in one scan only (a person walking through it): scan index, box.
  std::vector<std::pair<int, Eigen::AlignedBox3d>> transient;
};

// A room of `length` × `width` × `height` m: floor slab (top at z = 0), four walls and a ceiling.
void AddRoom(BoxScene& scene, double length, double width, double height);

// Scans `scene` (each station a full sphere, nearest hit per ray) into survey `survey_id` of
// `store`, committed.
absl::StatusOr<v1::SurveyRecord> WriteBoxSurvey(const BoxScene& scene, Store* store,
                                                const std::string& survey_id);

}  // namespace scanforge

#endif  // SCANFORGE_TESTS_FLOORPLAN_BOX_SCENE_H_
