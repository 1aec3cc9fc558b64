#ifndef SCANFORGE_SERVICES_COLLISION_ADAPTER_POSE_MESSAGES_H_
#define SCANFORGE_SERVICES_COLLISION_ADAPTER_POSE_MESSAGES_H_

#include <vector>

#include "scanforge/v1/collision.pb.h"
#include "services/collision/path_poses.h"
#include "services/collision/pose_checker.h"
#include "services/collision/vehicle.h"

namespace scanforge {

// The CollisionService's messages of checked poses (scanforge/v1/collision.proto).
void FillPose(size_t index, const VehiclePose& pose, v1::CollisionPose* out);
void FillEvents(size_t index, const Vehicle& vehicle, const PoseResult& result,
                google::protobuf::RepeatedPtrField<v1::CollisionEventReport>* out);
void FillPoseResult(size_t index, const VehiclePose& pose, const Vehicle& vehicle,
                    const PoseResult& result, v1::PoseCheckResult* out);

// CheckPath's poses (with their clearances) and events, in path order, pose i being index i.
// Messages are built on `threads` threads: for a long path the response costs as much as the
// check (two or more allocations per pose and per event).
void FillCheckPathResponse(const Vehicle& vehicle, const std::vector<VehiclePose>& poses,
                           const std::vector<PoseResult>& results, int threads,
                           v1::CheckPathResponse* out);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_ADAPTER_POSE_MESSAGES_H_
