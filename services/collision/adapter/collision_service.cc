#include "services/collision/adapter/collision_service.h"

#include "absl/strings/str_cat.h"
#include "common/util/scoped_directory.h"
#include "scanforge/v1/collision.grpc.pb.h"
#include "services/collision/adapter/collision_command.h"
#include "services/collision/adapter/collision_job.h"
#include "services/collision/adapter/collision_rpc.h"
#include "services/collision/collision_options.h"

namespace scanforge {
namespace {

absl::Status RunCollision(JobContext& context) {
  absl::StatusOr<v1::CollisionParams> params = context.Params<v1::CollisionParams>();
  if (!params.ok()) return params.status();
  if (params->survey_id().empty()) return absl::InvalidArgumentError("survey_id: required");
  absl::StatusOr<CollisionOptions> options = CollisionOptionsFromParams(*params);
  if (!options.ok()) return options.status();
  absl::StatusOr<CollisionLayout> layout =
      CollisionLayoutFromParams(*params, MeshFromParams(*params), *options);
  if (!layout.ok()) return layout.status();
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(&context.store(), params->survey_id());
  if (!survey.ok()) return survey.status();

  absl::StatusOr<ScopedDirectory> spool = ScopedDirectory::CreateTemporary(absl::StrCat(
      "scanforge-collision-", context.job().id(), "-", context.job().lease_epoch(), "-"));
  if (!spool.ok()) return spool.status();
  GroundMonitor monitor;
  monitor.progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    context.SetProgress(phase, fraction, message);
  };
  monitor.check_stop = [&] { return context.CheckStop(); };
  // A survey without ground gets one computed with the ground job's defaults.
  absl::StatusOr<GroundDeliverables> ground =
      ObtainGroundDeliverables(context.store(), *survey, spool->Path("ground"), monitor);
  if (!ground.ok()) return ground.status();
  absl::StatusOr<v1::CollisionReport> report = RunCollisionJob(
      *survey, *ground, *layout, *options, ProcessCorridorCache(), spool->Path("out"), monitor);
  if (!report.ok()) return report.status();
  for (const std::string& name : report->files()) {
    context.SetProgress("publish", 0, name);
    const std::string path = absl::StrCat(spool->Path("out"), "/", name);
    if (absl::Status s = context.AddResultFile(name, path); !s.ok()) return s;
  }
  return absl::OkStatus();
}

}  // namespace

CorridorCache& ProcessCorridorCache() {
  static CorridorCache* cache = new CorridorCache(size_t{1} << 30);
  return *cache;
}

ServiceDefinition CollisionService() {
  return {
      .name = "collision",
      .summary = "vehicles along paths against the survey: collisions, clearances, layout map",
      .kinds = {{.kind = "collision",
                 .params = v1::CollisionParams::descriptor(),
                 .run = RunCollision,
                 .check_params = CheckParamsWith<v1::CollisionParams, CollisionOptionsFromParams>}},
      .command = ServiceCommand{.name = "collision",
                                .summary = "check vehicles along paths against a survey (offline)",
                                .run = RunCollisionCommand},
      .rpc_service = MakeCollisionRpcService,
      .rpc_service_name = v1::CollisionService::service_full_name()};
}

}  // namespace scanforge
