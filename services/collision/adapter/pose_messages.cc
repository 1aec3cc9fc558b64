#include "services/collision/adapter/pose_messages.h"

#include <memory>
#include <string>

#include "common/util/parallel_for.h"
#include "services/collision/collisions_json.h"

namespace scanforge {
namespace {

void FillEvent(size_t index, const Vehicle& vehicle, const CollisionEvent& event,
               v1::CollisionEventReport* e) {
  e->set_pose(static_cast<int64_t>(index));
  e->set_kind(std::string(EventKindName(event.kind)));
  if (event.kind == CollisionEvent::Kind::kSafetyZone) {
    e->set_zone(vehicle.zones[event.index].name());
  } else {
    e->set_part(vehicle.parts[event.index].name);
  }
  e->mutable_point()->Reserve(3);
  for (int i = 0; i < 3; ++i) e->add_point(event.point[i]);
}

// Poses per unit of parallel work.
constexpr size_t kChunk = 256;

}  // namespace

void FillPose(size_t index, const VehiclePose& pose, v1::CollisionPose* out) {
  out->set_index(static_cast<int64_t>(index));
  out->set_segment(pose.segment);
  out->set_s(pose.s);
  // Sized once: added one by one they reallocate up to four times a pose.
  out->mutable_position()->Reserve(3);
  for (int i = 0; i < 3; ++i) out->add_position(pose.position[i]);
  out->mutable_rotation()->Reserve(9);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out->add_rotation(pose.rotation(r, c));
  }
}

void FillEvents(size_t index, const Vehicle& vehicle, const PoseResult& result,
                google::protobuf::RepeatedPtrField<v1::CollisionEventReport>* out) {
  for (const CollisionEvent& event : result.events) FillEvent(index, vehicle, event, out->Add());
}

void FillPoseResult(size_t index, const VehiclePose& pose, const Vehicle& vehicle,
                    const PoseResult& result, v1::PoseCheckResult* out) {
  FillPose(index, pose, out->mutable_pose());
  if (result.clearance) out->mutable_pose()->set_clearance(*result.clearance);
  FillEvents(index, vehicle, result, out->mutable_events());
}

void FillCheckPathResponse(const Vehicle& vehicle, const std::vector<VehiclePose>& poses,
                           const std::vector<PoseResult>& results, int threads,
                           v1::CheckPathResponse* out) {
  // Each pose's first event, so that the threads know where theirs go.
  std::vector<size_t> first_event(poses.size() + 1, 0);
  for (size_t i = 0; i < poses.size(); ++i) {
    first_event[i + 1] = first_event[i] + results[i].events.size();
  }
  // Built apart, then handed to the response in order (a repeated field is not for threads).
  std::vector<std::unique_ptr<v1::CollisionPose>> pose_messages(poses.size());
  std::vector<std::unique_ptr<v1::CollisionEventReport>> event_messages(first_event.back());
  const size_t chunks = (poses.size() + kChunk - 1) / kChunk;
  // Nothing in it fails.
  ParallelFor(chunks, threads, [&](size_t chunk) {
    for (size_t i = chunk * kChunk; i < std::min(poses.size(), (chunk + 1) * kChunk); ++i) {
      auto pose = std::make_unique<v1::CollisionPose>();
      FillPose(i, poses[i], pose.get());
      if (results[i].clearance) pose->set_clearance(*results[i].clearance);
      pose_messages[i] = std::move(pose);
      for (size_t e = 0; e < results[i].events.size(); ++e) {
        auto event = std::make_unique<v1::CollisionEventReport>();
        FillEvent(i, vehicle, results[i].events[e], event.get());
        event_messages[first_event[i] + e] = std::move(event);
      }
    }
    return absl::OkStatus();
  }).IgnoreError();
  out->mutable_poses()->Reserve(static_cast<int>(pose_messages.size()));
  for (auto& pose : pose_messages) out->mutable_poses()->AddAllocated(pose.release());
  out->mutable_events()->Reserve(static_cast<int>(event_messages.size()));
  for (auto& event : event_messages) out->mutable_events()->AddAllocated(event.release());
}

}  // namespace scanforge
