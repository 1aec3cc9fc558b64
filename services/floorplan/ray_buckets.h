#ifndef SCANFORGE_SERVICES_FLOORPLAN_RAY_BUCKETS_H_
#define SCANFORGE_SERVICES_FLOORPLAN_RAY_BUCKETS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "Eigen/Core"
#include "absl/base/thread_annotations.h"
#include "absl/functional/function_ref.h"
#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "services/floorplan/voxel_frame.h"

namespace scanforge {

// One measured point as the ray tracing sees it: where its ray ends (metres from the voxel
// frame's minimum corner) and which scan's origin it starts from.
struct TracedRay {
  float x, y, z;
  uint32_t scan;
};

// The rays of a survey sorted by the sub-grids they cross, spilled to one file a sub-grid in a
// scratch directory, so the tracing holds one sub-grid's rays and voxels at a time however
// large the building ("the algorithm is able to work transparently through the sub-grids").
// Add may be called from several threads.
class RayBuckets {
 public:
  // `origins`: each scan's origin, metres from the frame's minimum corner.
  RayBuckets(const SubgridLayout& layout, std::vector<Eigen::Vector3f> origins, std::string dir);
  ~RayBuckets();
  RayBuckets(const RayBuckets&) = delete;
  RayBuckets& operator=(const RayBuckets&) = delete;

  const SubgridLayout& layout() const { return layout_; }
  const std::vector<Eigen::Vector3f>& origins() const { return origins_; }

  // Files `ray` with every sub-grid its segment from the scan's origin crosses in plan view.
  absl::Status Add(const TracedRay& ray);
  // Writes out what is still buffered; call once every ray is added.
  absl::Status Flush();
  // Calls visit(rays) with the rays that cross sub-grid `index`, at most `batch_rays` at a time
  // in the order they were filed (the buffer is visit's to reorder); stops at visit's error.
  absl::Status ReadBatches(int index, size_t batch_rays,
                           absl::FunctionRef<absl::Status(std::vector<TracedRay>&)> visit) const;

  uint64_t rays() const { return rays_; }
  uint64_t records() const { return records_; }  // rays × sub-grids crossed

 private:
  struct Bucket {
    absl::Mutex mu;
    std::vector<TracedRay> buffer ABSL_GUARDED_BY(mu);
  };
  absl::Status Append(int index, const TracedRay& ray);
  absl::Status WriteOut(int index, std::vector<TracedRay>& buffer);
  std::string PathOf(int index) const;

  SubgridLayout layout_;
  std::vector<Eigen::Vector3f> origins_;
  std::string dir_;
  std::vector<Bucket> buckets_;
  std::atomic<uint64_t> rays_{0};
  std::atomic<uint64_t> records_{0};
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_RAY_BUCKETS_H_
