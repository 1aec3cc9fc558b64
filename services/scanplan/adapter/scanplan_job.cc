#include "services/scanplan/adapter/scanplan_job.h"

#include <algorithm>
#include <chrono>

#include "absl/strings/str_cat.h"
#include "common/util/json.h"
#include "common/util/output_staging.h"
#include "services/scanplan/coverage_map.h"
#include "services/scanplan/plan_reader.h"
#include "services/scanplan/scan_planner.h"
#include "services/scanplan/stations_writer.h"

namespace scanforge {
namespace {

// Uncovered regions listed in the report; coverage.png shows them all.
constexpr size_t kReportedRegions = 100;

double Or(double value, double fallback) { return value != 0 ? value : fallback; }

v1::ScanplanReport Report(const FloorPlan& plan, const ScanPlan& result) {
  v1::ScanplanReport r;
  const PlanGrid& g = result.grid;
  r.set_mode(result.evaluation ? "evaluate" : "plan");
  r.set_plan_format(plan.format);
  r.set_layer_used(plan.layer_used);
  r.set_segments(static_cast<int64_t>(plan.segments.size()));
  r.set_solids(static_cast<int64_t>(plan.solids.size()));
  r.set_grid_width(g.frame.width);
  r.set_grid_height(g.frame.height);
  r.set_cells(g.floor_cells);
  r.set_candidates(static_cast<int64_t>(g.candidates.size()));
  r.set_coverable(result.coverable_cells);
  r.set_covered(result.covered_cells);
  r.set_fraction(g.floor_cells > 0 ? static_cast<double>(result.covered_cells) / g.floor_cells : 0);
  const double cell_area = g.frame.resolution * g.frame.resolution;
  r.set_uncovered_area_m2((g.floor_cells - result.covered_cells) * cell_area);
  r.set_enclosed_pocket_cells(g.pocket_cells);
  r.set_stations_greedy(result.stations_greedy);
  r.set_stations_reduced(result.stations_reduced);
  r.set_stations_removed(result.removed);
  r.set_swaps(result.swaps);
  r.set_route_length_m(result.route_length_m);
  r.set_greedy_order_length_m(result.greedy_order_length_m);
  double min_overlap = 1;
  for (size_t k = 0; k < result.stations.size(); ++k) {
    const PlannedStation& s = result.stations[k];
    v1::ScanplanStation& out = *r.add_stations();
    out.set_order(static_cast<int32_t>(k + 1));
    out.set_x(s.x);
    out.set_y(s.y);
    out.set_gain(s.gain);
    out.set_overlap(s.overlap);
    out.set_given_x(s.given_x);
    out.set_given_y(s.given_y);
    for (const std::string& v : s.violations) {
      out.add_violations(v);
      r.set_overlap_failures(r.overlap_failures() + (v == "overlap"));
      r.set_position_failures(r.position_failures() + (v.rfind("position", 0) == 0));
    }
    if (k > 0) min_overlap = std::min(min_overlap, s.overlap);
  }
  r.set_min_overlap(min_overlap);
  for (size_t i = 0; i < std::min(kReportedRegions, result.uncovered.size()); ++i) {
    const UncoveredRegion& u = result.uncovered[i];
    v1::ScanplanRegion& out = *r.add_uncovered_regions();
    out.set_min_x(g.frame.origin_x + u.min_col * g.frame.resolution);
    out.set_min_y(g.frame.origin_y + u.min_row * g.frame.resolution);
    out.set_max_x(g.frame.origin_x + (u.max_col + 1) * g.frame.resolution);
    out.set_max_y(g.frame.origin_y + (u.max_row + 1) * g.frame.resolution);
    out.set_cells(u.cells);
    out.set_area_m2(u.cells * cell_area);
    out.set_coverable(u.coverable);
  }
  r.set_visible_runs(result.visible_runs);
  r.set_visibility_mib(result.visibility_mib);
  r.set_gain_evaluations(result.gain_evaluations);
  for (const PlanPhase& p : result.phases) {
    v1::ScanplanPhase& out = *r.add_phases();
    out.set_name(p.name);
    out.set_seconds(p.seconds);
  }
  for (const std::string& w : plan.warnings) r.add_warnings(w);
  if (g.pocket_cells > 0) {
    r.add_warnings(absl::StrCat(g.pocket_cells,
                                " cells are walled in apart from the floor (no way "
                                "in) and left out; give \"floor\" to cover them"));
  }
  if (result.unconnected_pairs > 0) {
    r.add_warnings(absl::StrCat(result.unconnected_pairs,
                                " station pairs have no free path between them: the route takes "
                                "the straight line there"));
  }
  const int64_t unreached = result.coverable_cells - result.covered_cells;
  if (!result.evaluation && unreached > 0) {
    r.add_warnings(absl::StrCat(unreached,
                                " coverable cells lack lines: no station that sees them "
                                "overlaps the others by tau"));
  }
  return r;
}

}  // namespace

absl::StatusOr<ScanplanOptions> ScanplanOptionsFromParams(const v1::ScanplanParams& p) {
  ScanplanOptions o;
  o.cell = Or(p.cell(), o.cell);
  o.lines_per_m2 = Or(p.lines_per_m2(), o.lines_per_m2);
  o.overlap = Or(p.overlap(), o.overlap);
  o.scanner_height = Or(p.scanner_height(), o.scanner_height);
  o.resolution_mrad = Or(p.resolution_mrad(), o.resolution_mrad);
  o.min_range = Or(p.min_range(), o.min_range);
  o.max_range = Or(p.max_range(), o.max_range);
  o.max_incidence_deg = Or(p.max_incidence_deg(), o.max_incidence_deg);
  o.min_incidence_deg = Or(p.min_incidence_deg(), o.min_incidence_deg);
  if (!p.layer().empty()) o.layer = p.layer();
  o.reduce = !p.skip_reduction();
  o.route = !p.skip_route();
  if (p.threads() != 0) o.threads = p.threads();
  if (absl::Status s = o.Validate(); !s.ok()) return s;
  return o;
}

absl::StatusOr<v1::ScanplanReport> RunScanplanJob(const ScanplanInput& input,
                                                  const ScanplanOptions& options,
                                                  const std::string& out_dir,
                                                  const PlanMonitor& monitor) {
  const auto start = std::chrono::steady_clock::now();
  absl::StatusOr<FloorPlan> plan = ReadPlan(input.plan_name, input.plan, options.layer);
  if (!plan.ok()) return plan.status();
  absl::StatusOr<ScanPlan> result;
  if (input.stations_name.empty()) {
    result = PlanScanStations(*plan, options, monitor);
  } else {
    absl::StatusOr<std::vector<ManualStation>> stations =
        ParseStations(input.stations_name, input.stations);
    if (!stations.ok()) return stations.status();
    result = EvaluatePlacement(*plan, *stations, options, monitor);
  }
  if (!result.ok()) return result.status();

  monitor.Progress("write", 0);
  absl::StatusOr<OutputStaging> staging = OutputStaging::Create(out_dir, "scanplan");
  if (!staging.ok()) return staging.status();
  if (absl::Status s = staging->Write(kStationsJsonFile, StationsJson(*result, options)); !s.ok()) {
    return s;
  }
  if (absl::Status s = staging->Write(kStationsCsvFile, StationsCsv(*result)); !s.ok()) return s;
  if (absl::Status s = WriteStationsDxf(*result, staging->Add(kStationsDxfFile)); !s.ok()) {
    return s;
  }
  absl::StatusOr<std::string> png = RenderCoverageMap(*result);
  if (!png.ok()) return png.status();
  if (absl::Status s = staging->Write(kCoverageMapFile, *png); !s.ok()) return s;

  v1::ScanplanReport report = Report(*plan, *result);
  for (const std::string& name : staging->files()) report.add_files(name);
  report.add_files(kScanplanReportFile);
  report.set_seconds(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (absl::Status s = staging->Write(kScanplanReportFile, ToReportJson(report)); !s.ok()) return s;
  if (absl::Status s = staging->Publish(); !s.ok()) return s;
  return report;
}

}  // namespace scanforge
