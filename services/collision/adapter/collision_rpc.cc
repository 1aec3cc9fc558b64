#include "services/collision/adapter/collision_rpc.h"

#include <chrono>
#include <cmath>
#include <limits>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"
#include "absl/synchronization/mutex.h"
#include "common/rpc/status.h"
#include "common/util/scoped_directory.h"
#include "services/collision/adapter/collision_job.h"
#include "services/collision/adapter/collision_service.h"
#include "services/collision/adapter/pose_messages.h"
#include "services/collision/collisions_json.h"
#include "services/collision/exchange_json.h"

namespace scanforge {
namespace {

// A survey with its f_g, as the calls share it.
struct SurveyFloor {
  SurveyReader survey;
  FloorSurface floor;
};

// CANCELLED or DEADLINE_EXCEEDED once the call should stop.
absl::Status CallStop(grpc::ServerContext* context) {
  if (context->IsCancelled()) return absl::CancelledError("the call was cancelled");
  if (context->deadline() < std::chrono::system_clock::now()) {
    return absl::DeadlineExceededError("the call's deadline passed");
  }
  return absl::OkStatus();
}

// The corridor of every pose whose reference point lies in `region`, at any floor height the
// survey has (the region may hold ramps its corners miss).
CorridorBounds RegionCorridor(const v1::Region& region, const FloorSurface& floor,
                              const Vehicle& vehicle, const PoseCheckOptions& check) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (float z : floor.grid().values()) {
    if (!std::isfinite(z)) continue;
    low = std::min<double>(low, z);
    high = std::max<double>(high, z);
  }
  if (!std::isfinite(low)) low = high = 0;
  const std::vector<VehiclePose> corners = {
      {.position = Eigen::Vector3d(region.min_x(), region.min_y(), low)},
      {.position = Eigen::Vector3d(region.max_x(), region.max_y(), high)}};
  return SegmentCorridor(corners, 0, corners.size(), vehicle, check);
}

class CollisionRpcService final : public v1::CollisionService::Service {
 public:
  CollisionRpcService(Store* store, const Authorizer* auth) : store_(store), auth_(auth) {}

  grpc::Status LoadEnvironment(grpc::ServerContext* context,
                               const v1::LoadEnvironmentRequest* request,
                               v1::LoadEnvironmentResponse* response) override {
    const auto started = std::chrono::steady_clock::now();
    absl::StatusOr<Setup> setup = Prepare(context, request->params(), false);
    if (!setup.ok()) return ToGrpcStatus(setup.status());
    SurveyCorridors corridors(&setup->floor->survey, &setup->floor->floor, setup->options.corridor,
                              &ProcessCorridorCache());
    const size_t cached_before = ProcessCorridorCache().bytes();
    absl::StatusOr<std::shared_ptr<const CorridorIndex>> index =
        corridors.Corridor(RegionCorridor(request->region(), setup->floor->floor,
                                          setup->layout.vehicles[0], setup->options.path.check));
    if (!index.ok()) return ToGrpcStatus(index.status());
    response->set_corridor_points(static_cast<int64_t>((*index)->size()));
    response->set_cached(ProcessCorridorCache().bytes() == cached_before);
    response->set_seconds(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count());
    return grpc::Status::OK;
  }

  grpc::Status CheckPath(grpc::ServerContext* context, const v1::CheckPathRequest* request,
                         v1::CheckPathResponse* response) override {
    PathSummary summary;
    std::vector<VehiclePose> poses;
    std::vector<PoseResult> results;
    const absl::Status checked = RunPath(
        context, request->params(),
        [&](size_t, const VehiclePose& pose, const Vehicle&, const PoseResult& result) {
          poses.push_back(pose);
          results.push_back(result);
          AddToSummary(pose, result, summary);
          return absl::OkStatus();
        },
        [&](const Vehicle& vehicle, int threads) {
          FillCheckPathResponse(vehicle, poses, results, threads, response);
        });
    if (!checked.ok()) return ToGrpcStatus(checked);
    response->mutable_summary()->set_poses(summary.poses);
    response->mutable_summary()->set_poses_in_collision(summary.poses_in_collision);
    if (summary.first_collision_s) {
      response->mutable_summary()->set_first_collision_s(*summary.first_collision_s);
    }
    return grpc::Status::OK;
  }

  grpc::Status StreamPath(grpc::ServerContext* context, const v1::CheckPathRequest* request,
                          grpc::ServerWriter<v1::PoseCheckResult>* writer) override {
    return ToGrpcStatus(RunPath(
        context, request->params(),
        [&](size_t i, const VehiclePose& pose, const Vehicle& vehicle, const PoseResult& result) {
          v1::PoseCheckResult message;
          FillPoseResult(i, pose, vehicle, result, &message);
          if (!writer->Write(message)) return absl::CancelledError("the client went away");
          return absl::OkStatus();
        }));
  }

  grpc::Status CheckPoses(
      grpc::ServerContext* context,
      grpc::ServerReaderWriter<v1::PoseCheckResult, v1::CheckPosesRequest>* stream) override {
    v1::CheckPosesRequest request;
    if (!stream->Read(&request)) return grpc::Status::OK;
    if (!request.has_setup()) {
      return ToGrpcStatus(absl::InvalidArgumentError("the first message must be the setup"));
    }
    const v1::CheckPosesSetup setup_message = request.setup();
    absl::StatusOr<Setup> setup = Prepare(context, setup_message.params(), false);
    if (!setup.ok()) return ToGrpcStatus(setup.status());
    const Vehicle& vehicle = setup->layout.vehicles[0];
    const SafetyZone* zone = nullptr;
    if (!setup_message.safety_zone().empty()) {
      zone = vehicle.FindZone(setup_message.safety_zone());
      if (zone == nullptr) {
        return ToGrpcStatus(absl::InvalidArgumentError(
            absl::StrCat("vehicle '", vehicle.name, "' has no safety zone '",
                         setup_message.safety_zone(), "'")));
      }
    }
    const FloorSurface& floor = setup->floor->floor;
    SurveyCorridors corridors(&setup->floor->survey, &floor, setup->options.corridor,
                              &ProcessCorridorCache());
    const v1::Region& region = setup_message.region();
    absl::StatusOr<std::shared_ptr<const CorridorIndex>> index =
        corridors.Corridor(RegionCorridor(region, floor, vehicle, setup->options.path.check));
    if (!index.ok()) return ToGrpcStatus(index.status());
    const PoseChecker checker(vehicle, **index, setup->options.path.check);
    for (size_t i = 0; stream->Read(&request); ++i) {
      if (absl::Status s = CallStop(context); !s.ok()) return ToGrpcStatus(s);
      if (!request.has_pose()) {
        return ToGrpcStatus(absl::InvalidArgumentError("after the setup, only poses"));
      }
      const v1::FloorPose& p = request.pose();
      if (p.x() < region.min_x() || p.x() > region.max_x() || p.y() < region.min_y() ||
          p.y() > region.max_y()) {
        return ToGrpcStatus(absl::OutOfRangeError(
            absl::StrCat("pose ", i, " at (", p.x(), ", ", p.y(), ") is outside the region")));
      }
      const std::optional<double> z = floor.HeightAt(p.x(), p.y());
      const std::optional<Eigen::Vector3d> up =
          floor.NormalAt(p.x(), p.y(), setup->options.path.poses.normal_baseline);
      if (!z || !up) {
        return ToGrpcStatus(absl::InvalidArgumentError(
            absl::StrCat("pose ", i, " at (", p.x(), ", ", p.y(), ") is off the surveyed floor")));
      }
      const VehiclePose pose{
          .position = Eigen::Vector3d(p.x(), p.y(), *z),
          .rotation = FrameOnFloor({std::cos(p.heading_rad()), std::sin(p.heading_rad()), 0}, *up)};
      v1::PoseCheckResult result;
      FillPoseResult(i, pose, vehicle, checker.Check(pose, zone), &result);
      if (!stream->Write(result)) break;
    }
    return grpc::Status::OK;
  }

 private:
  struct Setup {
    std::shared_ptr<const SurveyFloor> floor;
    CollisionOptions options;
    CollisionLayout layout;
  };

  absl::StatusOr<Setup> Prepare(grpc::ServerContext* context, const v1::CollisionParams& params,
                                bool need_path) {
    if (auth_ != nullptr) {
      if (absl::Status s = auth_->Check(context, Role::kViewer); !s.ok()) return s;
    }
    if (params.survey_id().empty()) return absl::InvalidArgumentError("survey_id: required");
    Setup setup;
    absl::StatusOr<CollisionOptions> options = CollisionOptionsFromParams(params);
    if (!options.ok()) return options.status();
    setup.options = *std::move(options);
    setup.options.path.check_stop = [context] { return CallStop(context); };
    if (params.vehicle().empty()) return absl::InvalidArgumentError("vehicle: required");
    absl::StatusOr<VehicleDocument> document = ParseVehicleJson(params.vehicle());
    if (!document.ok()) return document.status();
    absl::StatusOr<Vehicle> vehicle =
        LoadVehicle(*document, MeshFromParams(params), setup.options.decomposition);
    if (!vehicle.ok()) return vehicle.status();
    setup.layout.vehicles.push_back(*std::move(vehicle));
    if (need_path) {
      absl::StatusOr<PathDocument> path = ParsePathJson(params.path());
      if (!path.ok()) return path.status();
      setup.layout.routes.push_back({.name = "path", .path = *std::move(path)});
    }
    absl::StatusOr<std::shared_ptr<const SurveyFloor>> floor =
        FloorOf(params.survey_id(), setup.options.floor_resolution);
    if (!floor.ok()) return floor.status();
    setup.floor = *std::move(floor);
    return setup;
  }

  // The survey and its f_g, loaded once per (survey, newest ground job, resolution).
  absl::StatusOr<std::shared_ptr<const SurveyFloor>> FloorOf(const std::string& survey_id,
                                                             double resolution) {
    absl::StatusOr<SurveyReader> survey = SurveyReader::Open(store_, survey_id);
    if (!survey.ok()) return survey.status();
    absl::StatusOr<ScopedDirectory> dir = ScopedDirectory::CreateTemporary("scanforge-floor-");
    if (!dir.ok()) return dir.status();
    const std::string key =
        absl::StrCat(survey_id, "/", survey->record().generation(), "/", resolution);
    {
      absl::MutexLock lock(&mu_);
      auto it = floors_.find(key);
      if (it != floors_.end()) return it->second;
    }
    absl::StatusOr<std::optional<GroundDeliverables>> ground =
        FetchLatestGroundDeliverables(*store_, survey_id, dir->Path("ground"));
    if (!ground.ok()) return ground.status();
    if (!ground->has_value()) {
      return absl::FailedPreconditionError(absl::StrCat(
          "survey ", survey_id, " has no ground result: run a ground job on it first"));
    }
    absl::StatusOr<FloorSurface> floor = LoadFloorSurface(**ground, resolution);
    if (!floor.ok()) return floor.status();
    auto loaded =
        std::make_shared<const SurveyFloor>(SurveyFloor{*std::move(survey), *std::move(floor)});
    absl::MutexLock lock(&mu_);
    floors_[key] = loaded;
    return loaded;
  }

  // Checks the path of `params`, each pose to `emit` in path order, then (all checked) calls
  // `finish` with the vehicle and the call's threads.
  absl::Status RunPath(grpc::ServerContext* context, const v1::CollisionParams& params,
                       const std::function<absl::Status(size_t, const VehiclePose&, const Vehicle&,
                                                        const PoseResult&)>& emit,
                       const std::function<void(const Vehicle&, int threads)>& finish = nullptr) {
    absl::StatusOr<Setup> setup = Prepare(context, params, true);
    if (!setup.ok()) return setup.status();
    const Vehicle& vehicle = setup->layout.vehicles[0];
    SurveyCorridors corridors(&setup->floor->survey, &setup->floor->floor, setup->options.corridor,
                              &ProcessCorridorCache());
    PathCheck totals;
    absl::Status checked = CheckPathPoses(
        vehicle, setup->layout.routes[0].path, setup->floor->floor, corridors, setup->options.path,
        [&](size_t i, const VehiclePose& pose, const PoseResult& result) {
          return emit(i, pose, vehicle, result);
        },
        &totals);
    if (checked.ok() && finish) finish(vehicle, setup->options.path.threads);
    return checked;
  }

  Store* const store_;
  const Authorizer* const auth_;
  absl::Mutex mu_;
  absl::flat_hash_map<std::string, std::shared_ptr<const SurveyFloor>> floors_ ABSL_GUARDED_BY(mu_);
};

}  // namespace

std::unique_ptr<grpc::Service> MakeCollisionRpcService(Store* store, const Authorizer* auth) {
  return std::make_unique<CollisionRpcService>(store, auth);
}

}  // namespace scanforge
