#ifndef SCANFORGE_TOOLS_SIMULATE_SURVEY_H_
#define SCANFORGE_TOOLS_SIMULATE_SURVEY_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "absl/status/statusor.h"
#include "common/geometry/pose.h"
#include "tools/simulate/scan_simulator.h"
#include "tools/simulate/scan_sink.h"
#include "tools/simulate/scanner_options.h"
#include "tools/simulate/stations.h"
#include "tools/simulate/warehouse.h"

namespace scanforge::simulate {

// One tripod set-up.
struct Station {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();
  double floor_z = 0;  // FloorHeight under the tripod (under the deck for a mezzanine station)
  bool on_mezzanine = false;
  double base_z = 0;  // what the tripod stands on: floor_z, or the mezzanine deck's top
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // scanner centre, world
  double yaw = 0;                                    // scan frame turn about z (radians)
  // The scanner's residual tilt (ScannerOptions::max_tilt_deg), applied after the yaw.
  Eigen::Quaterniond tilt = Eigen::Quaterniond::Identity();
  double step_mrad = 0;  // this scan's angular step
  // The pose written with the scan: the level pose (yaw, origin), off by the registration error.
  Pose registered;

  // Scan frame -> world as it really was: tilt * yaw, then the origin.
  Pose TruePose() const;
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
  // Mixed resolutions: scan i uses station_steps_mrad[i % size] instead of scanner.step_mrad.
  std::vector<double> station_steps_mrad;
  // Registration error: each scan's written pose is moved by a random shift of at most
  // max_registration_shift (m) and turned by a random rotation of at most
  // max_registration_turn_deg about a random axis; its points stay in the true scan frame, so
  // the survey as registered is slightly off, as a real registration is.
  double max_registration_shift = 0;
  double max_registration_turn_deg = 0;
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
// Finish). ScanInfo carries the registered pose (scan frame -> world: yaw about z, then the
// scanner origin, plus any registration error; never the tilt), its origin, rows and
// columns, and fields intensity + row/column. Memory does not
// grow with the number of scans: only the current scan's moving objects and a few blocks of
// points are held.
absl::StatusOr<SurveyResult> SimulateSurvey(const SurveyOptions& options, ScanSink& sink);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SURVEY_H_
