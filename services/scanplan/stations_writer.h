#ifndef SCANFORGE_SERVICES_SCANPLAN_STATIONS_WRITER_H_
#define SCANFORGE_SERVICES_SCANPLAN_STATIONS_WRITER_H_

#include <string>

#include "absl/status/status.h"
#include "services/scanplan/scan_planner.h"
#include "services/scanplan/scanplan_options.h"

namespace scanforge {

// stations.json: {"params": {...}, "stations": [{"order": 1, "x": .., "y": ..}, ...],
// "coverage": {"cells": .., "covered": .., "fraction": ..}}, the parameters the plan was made with.
std::string StationsJson(const ScanPlan& plan, const ScanplanOptions& options);

// stations.csv: "order,x,y" and a line per station.
std::string StationsCsv(const ScanPlan& plan);

// stations.dxf: a layer SCAN_STATIONS with a POINT per station and its number beside it (TEXT),
// for CAD. UNAVAILABLE if the file cannot be written.
absl::Status WriteStationsDxf(const ScanPlan& plan, const std::string& path);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_SCANPLAN_STATIONS_WRITER_H_
