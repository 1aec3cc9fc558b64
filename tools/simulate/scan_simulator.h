#ifndef SCANFORGE_TOOLS_SIMULATE_SCAN_SIMULATOR_H_
#define SCANFORGE_TOOLS_SIMULATE_SCAN_SIMULATOR_H_

#include <Eigen/Core>
#include <cstdint>

#include "absl/status/statusor.h"
#include "common/points/point_block.h"
#include "tools/simulate/ray_scene.h"
#include "tools/simulate/return_model.h"
#include "tools/simulate/scan_grid.h"
#include "tools/simulate/scan_sink.h"
#include "tools/simulate/scanner_options.h"

namespace scanforge::simulate {

// Where and how one scan is taken.
struct ScanSetup {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // scanner centre in the world
  double yaw = 0;  // turn of the scan frame about z relative to the world (radians)
  // The scanner's residual tilt, applied after the yaw: scan frame -> world is tilt * yaw.
  Eigen::Matrix3d tilt = Eigen::Matrix3d::Identity();
  uint64_t seed = 0;  // for the noise and the artefacts
};

struct ScanStats {
  int64_t rays = 0;
  int64_t points = 0;
};

// Casts the rays of one scan and streams the returns, column by column (a TLS sweeps vertical
// lines), in blocks of whole columns. Rays are cast on `threads` threads; the output order and
// noise are the same for any thread count. Artefacts (mixed pixels, outliers) draw from streams
// of their own, so the points they leave alone are the same as in a scan without them.
class ScanSimulator {
 public:
  ScanSimulator(const ScannerOptions& options, const RayScene& scene, int threads);

  const ScanGrid& grid() const { return grid_; }
  // BeginScan(info), the points, EndScan() into `sink`. `moving` (may be null) holds the moving
  // objects present during this scan only.
  absl::StatusOr<ScanStats> Scan(const ScanSetup& setup, const RayScene* moving,
                                 const ScanInfo& info, ScanSink& sink) const;

 private:
  ScannerOptions options_;
  ScanGrid grid_;
  ReturnModel returns_;
  const RayScene& scene_;
  int threads_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SCAN_SIMULATOR_H_
