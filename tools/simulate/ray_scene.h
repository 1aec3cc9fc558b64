#ifndef SCANFORGE_TOOLS_SIMULATE_RAY_SCENE_H_
#define SCANFORGE_TOOLS_SIMULATE_RAY_SCENE_H_

#include <embree3/rtcore.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "absl/base/thread_annotations.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "tools/simulate/labels.h"
#include "tools/simulate/triangle_mesh.h"

namespace scanforge::simulate {

// An Embree device. Its error callback keeps the last message so a failed build comes back as
// a Status rather than a line on stderr.
class RayDevice {
 public:
  // `threads` bounds Embree's own BVH-build threads.
  static absl::StatusOr<std::unique_ptr<RayDevice>> Create(int threads);
  ~RayDevice();
  RayDevice(const RayDevice&) = delete;
  RayDevice& operator=(const RayDevice&) = delete;

  RTCDevice get() const { return device_; }
  // OK, or Embree's pending error (with its message) about `what`.
  absl::Status CheckError(const std::string& what);

 private:
  explicit RayDevice(RTCDevice device) : device_(device) {}
  static void OnError(void* self, RTCError code, const char* message);

  RTCDevice device_;
  absl::Mutex mu_;
  std::string last_error_ ABSL_GUARDED_BY(mu_);
};

// Up to 16 rays from one origin (a scanner), cast together: Embree traverses a packet of
// coherent rays far faster than 16 single rays.
struct RayPacket {
  static constexpr int kSize = 16;
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  int count = 0;
  std::array<float, kSize> dir_x{}, dir_y{}, dir_z{};  // unit directions
  // In: the farthest a hit may be (the range limit). Out: the nearest hit found, with the
  // |cos| of its incidence angle and its label; label stays kUnlabelled where nothing was hit.
  std::array<float, kSize> t{};
  std::array<float, kSize> cos_incidence{};
  std::array<Label, kSize> label{};
};

// A built, immutable Embree scene of one triangle mesh. Intersect is thread-safe.
class RayScene {
 public:
  static absl::StatusOr<std::unique_ptr<RayScene>> Build(RayDevice& device,
                                                         const TriangleMesh& mesh);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // Updates the lanes of `packet` where this scene has a hit nearer than packet->t, so casting
  // one packet through several scenes keeps the nearest hit of all.
  void Intersect(RayPacket* packet) const;

 private:
  RayScene(RTCScene scene, std::vector<Label> labels) : scene_(scene), labels_(std::move(labels)) {}

  RTCScene scene_;
  std::vector<Label> labels_;  // per triangle (Embree's primID)
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_RAY_SCENE_H_
