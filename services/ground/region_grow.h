#ifndef SCANFORGE_SERVICES_GROUND_REGION_GROW_H_
#define SCANFORGE_SERVICES_GROUND_REGION_GROW_H_

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/synchronization/mutex.h"
#include "services/ground/candidate_cache.h"
#include "services/ground/ground_tiles.h"
#include "services/ground/grow_step_map.h"
#include "services/ground/virtual_point_filter.h"

namespace scanforge {

// A virtual point's measured counterpart g*_i (3.9), where the region grow starts.
struct GroundSeed {
  VirtualPoint virtual_point;
  TileCoord tile;
  uint32_t index = 0;
  Eigen::Vector3d point;     // the candidate, world
  double search_radius = 0;  // Δ_xy
  // The other kept candidates within Δ_xy and within η/2 of the virtual point's height: they
  // start the grow too. Far scans cover a blind spot with sparse lines, and a single seed on
  // one of them may connect to nothing; together they reach the dense ring the station's own
  // scan measured just outside its blind cone. (Our addition to 3.9.)
  std::vector<std::pair<TileCoord, uint32_t>> band;
};

struct SeedSearch {
  std::vector<GroundSeed> seeds;
  std::vector<RemovedVirtualPoint> unseeded;  // no kept candidate within Δ_xy
};

// Maps each inlier virtual point to the kept candidate nearest in z within Δ_xy =
// |g_z - z_station| tan(half-angle of the blind cone) horizontally (3.9) plus `reach_margin`,
// and collects the
// band of candidates beside it (GroundSeed::band). Fed tile by tile by a pass that holds the
// tiles anyway (the normal filter's), so that with a cache smaller than the survey the seeds
// cost no pass of reads of their own. The result does not depend on the order of the tiles.
class SeedFinder {
 public:
  // The station's own first floor ring lies right at the blind cone's edge, Δ_xy, and on a
  // sparse scan other scans' rings may miss the disk inside it: the search reaches one grow step
  // (`reach_margin`, τ) past the edge, as the grow itself would from a seed on the edge.
  SeedFinder(const std::vector<VirtualPoint>& inliers, double tile_size, double reach_margin);

  // Searches a tile, its `keep` bits final, for the virtual points whose Δ_xy reaches into it.
  // Each tile once; thread-safe.
  void Add(const GroundTileState& state, const CandidateTile& tile);

  SeedSearch Result() &&;

 private:
  std::vector<VirtualPoint> inliers_;
  std::vector<double> radius_;                         // Δ_xy + margin of each
  std::map<TileCoord, std::vector<size_t>> reaching_;  // per tile, the virtual points
  absl::Mutex mu_;
  std::vector<GroundSeed> found_ ABSL_GUARDED_BY(mu_);
  std::vector<double> best_dz_ ABSL_GUARDED_BY(mu_);
};

struct RegionGrowOptions {
  double radius = 0.05;  // τ
  // Where given, a member steps steps->At(x, y) instead (at least radius, at most max_step()).
  const GrowStepMap* steps = nullptr;
  double max_slope = 0.02;    // steepest step to a neighbour (I_max, 3.10)
  double floor_slope = 0.02;  // steepest step to a sloped neighbour (a ramp's), >= max_slope
  double max_step = 1e9;      // highest step to a neighbour, m
  int threads = 2;
  std::function<absl::Status()> check_stop;        // may be empty
  std::function<void(uint64_t members)> progress;  // may be empty; called now and then
};

// Phase 5 (3.10): grows R from the seeds over kept candidates, tile by tile with the halo,
// across tile borders, on `threads` threads that share the membership bits. Returns |R|.
absl::StatusOr<uint64_t> GrowRegion(const std::vector<GroundSeed>& seeds, GroundTiles& tiles,
                                    CandidateCache& cache, const RegionGrowOptions& options);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_REGION_GROW_H_
