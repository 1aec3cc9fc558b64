#ifndef SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_JOB_H_
#define SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_JOB_H_

#include <string>

#include "absl/status/statusor.h"
#include "scanforge/v1/scanplan.pb.h"
#include "services/scanplan/plan_monitor.h"
#include "services/scanplan/scanplan_options.h"

namespace scanforge {

// The options of a scanplan job from its params, every default as documented there;
// InvalidArgument names the field.
absl::StatusOr<ScanplanOptions> ScanplanOptionsFromParams(const v1::ScanplanParams& params);

// A job's input files, read: the plan, and the stations of a manual placement to evaluate.
struct ScanplanInput {
  std::string plan_name;  // its file name gives the format
  std::string plan;
  std::string stations_name = {};  // empty: plan the stations
  std::string stations = {};
};

// The deliverables a scanplan job writes, by file name.
inline constexpr char kStationsJsonFile[] = "stations.json";
inline constexpr char kStationsCsvFile[] = "stations.csv";
inline constexpr char kStationsDxfFile[] = "stations.dxf";
inline constexpr char kCoverageMapFile[] = "coverage.png";
inline constexpr char kScanplanReportFile[] = "scanplan.json";

// Plans (or, with stations, evaluates) the placement and writes the deliverables into `out_dir`:
// all of them or, on error, none (they are assembled in a staging directory inside it and moved
// in at the end). The report names the files written, in order.
absl::StatusOr<v1::ScanplanReport> RunScanplanJob(const ScanplanInput& input,
                                                  const ScanplanOptions& options,
                                                  const std::string& out_dir,
                                                  const PlanMonitor& monitor = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_ADAPTER_SCANPLAN_JOB_H_
