#include "tools/simulate/ray_scene.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "absl/strings/str_cat.h"

namespace scanforge::simulate {

absl::StatusOr<std::unique_ptr<RayDevice>> RayDevice::Create(int threads) {
  const std::string config = absl::StrCat("threads=", std::max(1, threads));
  RTCDevice device = rtcNewDevice(config.c_str());
  if (device == nullptr) {
    return absl::InternalError(absl::StrCat("embree: cannot create a device (error ",
                                            static_cast<int>(rtcGetDeviceError(nullptr)), ")"));
  }
  std::unique_ptr<RayDevice> out(new RayDevice(device));
  rtcSetDeviceErrorFunction(device, &RayDevice::OnError, out.get());
  return out;
}

RayDevice::~RayDevice() { rtcReleaseDevice(device_); }

void RayDevice::OnError(void* self, RTCError code, const char* message) {
  auto* device = static_cast<RayDevice*>(self);
  absl::MutexLock lock(&device->mu_);
  device->last_error_ = absl::StrCat("error ", static_cast<int>(code), ": ", message);
}

absl::Status RayDevice::CheckError(const std::string& what) {
  if (rtcGetDeviceError(device_) == RTC_ERROR_NONE) return absl::OkStatus();
  absl::MutexLock lock(&mu_);
  return absl::InternalError(absl::StrCat("embree: ", what, ": ", last_error_));
}

absl::StatusOr<std::unique_ptr<RayScene>> RayScene::Build(RayDevice& device,
                                                          const TriangleMesh& mesh) {
  RTCScene scene = rtcNewScene(device.get());
  // Robust traversal: scanner rays graze the floor at millimetre-thin joints and shared edges,
  // and must not slip through between triangles.
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  if (mesh.triangle_count() > 0) {
    RTCGeometry geometry = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.vertices.size()));
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), mesh.triangles.size()));
    if (vertices != nullptr && indices != nullptr) {
      for (size_t i = 0; i < mesh.vertices.size(); ++i) {
        std::memcpy(vertices + 3 * i, mesh.vertices[i].data(), 3 * sizeof(float));
      }
      std::memcpy(indices, mesh.triangles.data(), mesh.triangles.size() * 3 * sizeof(uint32_t));
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene);
  if (absl::Status status = device.CheckError(
          absl::StrCat("building a scene of ", mesh.triangle_count(), " triangles"));
      !status.ok()) {
    rtcReleaseScene(scene);
    return status;
  }
  return std::unique_ptr<RayScene>(new RayScene(scene, mesh.labels));
}

RayScene::~RayScene() { rtcReleaseScene(scene_); }

void RayScene::Intersect(RayPacket* packet) const {
  if (labels_.empty()) return;
  alignas(64) int valid[RayPacket::kSize];
  alignas(64) RTCRayHit16 rays;
  for (int i = 0; i < RayPacket::kSize; ++i) {
    valid[i] = i < packet->count ? -1 : 0;
    rays.ray.org_x[i] = packet->origin.x();
    rays.ray.org_y[i] = packet->origin.y();
    rays.ray.org_z[i] = packet->origin.z();
    rays.ray.dir_x[i] = packet->dir_x[i];
    rays.ray.dir_y[i] = packet->dir_y[i];
    rays.ray.dir_z[i] = packet->dir_z[i];
    rays.ray.tnear[i] = 0;
    rays.ray.tfar[i] = packet->t[i];
    rays.ray.time[i] = 0;
    rays.ray.mask[i] = std::numeric_limits<unsigned>::max();
    rays.ray.id[i] = static_cast<unsigned>(i);
    rays.ray.flags[i] = 0;
    rays.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect16(valid, scene_, &context, &rays);
  for (int i = 0; i < packet->count; ++i) {
    if (rays.hit.geomID[i] == RTC_INVALID_GEOMETRY_ID) continue;
    const Eigen::Vector3f normal(rays.hit.Ng_x[i], rays.hit.Ng_y[i], rays.hit.Ng_z[i]);
    const Eigen::Vector3f direction(packet->dir_x[i], packet->dir_y[i], packet->dir_z[i]);
    const float norm = normal.norm();
    packet->t[i] = rays.ray.tfar[i];
    packet->cos_incidence[i] = norm > 0 ? std::abs(normal.dot(direction)) / norm : 0.0f;
    packet->label[i] = labels_[rays.hit.primID[i]];
  }
}

}  // namespace scanforge::simulate
