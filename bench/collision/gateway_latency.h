#ifndef SCANFORGE_BENCH_COLLISION_GATEWAY_LATENCY_H_
#define SCANFORGE_BENCH_COLLISION_GATEWAY_LATENCY_H_

#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "scanforge/v1/collision.pb.h"

namespace scanforge {

// The seconds of one CheckPath of `params` through the gateway at `target` (`poses`: how many
// came back).
absl::StatusOr<double> TimeCheckPath(const std::string& target, const v1::CollisionParams& params,
                                     int64_t* poses);

struct StreamLatency {
  int64_t poses = 0;  // answered, over all clients
  double p50_ms = 0, p99_ms = 0, max_ms = 0;
};

// `clients` plugins at once, each a CheckPoses stream of `setup` sending `rate` poses a second
// for `seconds`, walking `poses` from its own offset. Latency: a pose written to its result
// read. Each stream's first pose is left out: it waits for the setup (f_g, the region's index).
absl::StatusOr<StreamLatency> StreamClients(const std::string& target,
                                            const v1::CheckPosesSetup& setup,
                                            const std::vector<v1::FloorPose>& poses, int clients,
                                            double rate, double seconds);

}  // namespace scanforge

#endif  // SCANFORGE_BENCH_COLLISION_GATEWAY_LATENCY_H_
