#ifndef SCANFORGE_BENCH_COLLISION_BENCH_SURVEY_H_
#define SCANFORGE_BENCH_COLLISION_BENCH_SURVEY_H_

#include <memory>
#include <optional>
#include <string>

#include "absl/status/statusor.h"
#include "gateway/gateway.h"
#include "gateway/local_job_broker.h"
#include "worker/worker.h"

namespace scanforge {

// The benchmark's plant: `scanforge serve` in this process (a gateway hosting the
// CollisionService, no auth, one in-process worker for the ground job) with a simulated warehouse
// survey and its ground job done.
struct BenchSurvey {
  std::unique_ptr<Gateway> gateway;
  std::unique_ptr<LocalJobBroker> broker;
  std::optional<Worker> worker;
  std::string survey_id = "warehouse";
  int64_t points = 0;
  double simulate_seconds = 0, ground_seconds = 0;

  ~BenchSurvey();
};

// The ground bench's 10M scene (16 x 12 m, 7 m station grid, `step_mrad`) simulated into a
// gateway in `dir`, then segmented by a ground job.
absl::StatusOr<std::unique_ptr<BenchSurvey>> MakeBenchSurvey(const std::string& dir,
                                                             double step_mrad, int threads);

}  // namespace scanforge

#endif  // SCANFORGE_BENCH_COLLISION_BENCH_SURVEY_H_
