#include "bench/collision/bench_survey.h"

#include <chrono>
#include <filesystem>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "scanforge/v1/ground.pb.h"
#include "services/all_services.h"
#include "services/collision/adapter/collision_rpc.h"
#include "tools/evaluate/ground_quality.h"

namespace scanforge {
namespace {

double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

BenchSurvey::~BenchSurvey() {
  if (worker) worker->Stop(absl::ZeroDuration());
  if (gateway) gateway->Shutdown();
}

absl::StatusOr<std::unique_ptr<BenchSurvey>> MakeBenchSurvey(const std::string& dir,
                                                             double step_mrad, int threads) {
  auto bench = std::make_unique<BenchSurvey>();
  // Simulated straight into the database, before the gateway opens it: a served store takes
  // writes from leased jobs only.
  auto start = std::chrono::steady_clock::now();
  {
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    absl::StatusOr<std::unique_ptr<RocksDatabase>> db =
        RocksDatabase::Open(dir + "/db", RocksDatabaseOptions());
    if (!db.ok()) return db.status();
    BlobStore blobs(db->get(), Clock::Real());
    LocalStore store(db->get(), &blobs, nullptr);
    simulate::SurveyOptions scene = QualityScene(16, 12, step_mrad);
    scene.stations.spacing = 7;
    scene.threads = threads;
    absl::StatusOr<simulate::SurveyResult> simulated =
        SimulateIntoStore(scene, &store, bench->survey_id);
    if (!simulated.ok()) return simulated.status();
    for (const simulate::ScanStats& scan : simulated->scans) bench->points += scan.points;
  }
  bench->simulate_seconds = SecondsSince(start);

  GatewayOptions options;
  options.listen = "127.0.0.1:0";
  options.data_dir = dir;
  options.insecure_no_auth = true;
  options.queue.known_kinds = AllServices().kinds();
  options.rpc_services.push_back(MakeCollisionRpcService);
  absl::StatusOr<std::unique_ptr<Gateway>> gateway = Gateway::Start(options);
  if (!gateway.ok()) return gateway.status();
  bench->gateway = *std::move(gateway);
  bench->broker = std::make_unique<LocalJobBroker>(bench->gateway->queue());
  WorkerOptions worker_options;
  worker_options.worker_id = "bench";
  worker_options.kinds = {"ground"};
  worker_options.lease_wait = absl::Milliseconds(200);
  bench->worker.emplace(worker_options, &AllServices(), bench->broker.get(),
                        bench->gateway->store());
  bench->worker->Start();

  start = std::chrono::steady_clock::now();
  v1::GroundParams params;
  params.set_survey_id(bench->survey_id);
  params.set_skip_classified_las(true);
  v1::SubmitJobRequest request;
  request.set_kind("ground");
  request.set_survey_id(bench->survey_id);
  request.mutable_params()->PackFrom(params);
  request.set_queue_unserved(true);
  absl::StatusOr<v1::SubmitJobResponse> submitted = bench->gateway->queue()->Submit(request);
  if (!submitted.ok()) return submitted.status();
  while (true) {
    absl::StatusOr<v1::Job> job = bench->gateway->queue()->Get(submitted->job().id());
    if (!job.ok()) return job.status();
    if (job->state() == v1::SUCCEEDED) break;
    if (job->state() == v1::FAILED || job->state() == v1::CANCELLED) {
      return absl::InternalError(absl::StrCat("ground job: ", job->error()));
    }
    absl::SleepFor(absl::Milliseconds(50));
  }
  bench->ground_seconds = SecondsSince(start);
  return bench;
}

}  // namespace scanforge
