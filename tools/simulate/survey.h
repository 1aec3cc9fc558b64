#ifndef SCANFORGE_TOOLS_SIMULATE_SURVEY_H_
#define SCANFORGE_TOOLS_SIMULATE_SURVEY_H_

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

#include "absl/status/statusor.h"
#include "tools/simulate/scan_simulator.h"
#include "tools/simulate/scan_sink.h"
#include "tools/simulate/scanner_options.h"
#include "tools/simulate/stations.h"
#include "tools/simulate/warehouse.h"

namespace scanforge::simulate {

// One tripod set-up.
struct Station {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double floor_z = 0;                                // FloorHeight under the tripod
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // scanner centre, world
  double yaw = 0;                                    // scan frame turn about z (radians)
};

struct ScanReport {
  int index = 0;  // of `count` scans
  int count = 0;
  Station station;
  ScanStats stats;
  int moving_objects = 0;  // present in this scan
  double seconds = 0;      // casting and writing
};

struct SurveyOptions {
  WarehouseOptions scene;
  ScannerOptions scanner;
  StationOptions stations;
  // Drives everything random: the scene, station yaws, moving-object scans, noise. The same
  // options and seed give the same survey, bit for bit, whatever the thread count.
  uint64_t seed = 1;
  int threads = 2;  // ray-casting threads (and Embree build threads)
  // Called after each scan, e.g. to report progress; may be empty.
  std::function<void(const ScanReport&)> on_scan;
};

struct SurveyResult {
  Warehouse warehouse;
  std::vector<Station> stations;  // scan i was taken at stations[i]
  // For each warehouse.moving_objects[j], the one scan it is present in, or -1 for none.
  std::vector<int> moving_object_scan;
  std::vector<ScanStats> scans;
  double seconds = 0;
};

// Generates the warehouse and streams its scans to `sink` (BeginScan ... EndScan per scan, then
// Finish). ScanInfo carries the pose (scan frame -> world: yaw about z, then the scanner
// origin), the origin, rows and columns, and fields intensity + row/column. Memory does not
// grow with the number of scans: only the current scan's moving objects and a few blocks of
// points are held.
absl::StatusOr<SurveyResult> SimulateSurvey(const SurveyOptions& options, ScanSink& sink);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SURVEY_H_
