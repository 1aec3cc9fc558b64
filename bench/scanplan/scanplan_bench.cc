// The scan planner on synthetic warehouses (bench/scanplan/README.md): the thesis's sizes and
// figures (Tables 6.1, 6.2), time per phase, stations before and after the reduction, memory, and
// the thesis's exhaustive greedy as the peer. Prints figures; checks nothing.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_split.h"
#include "bench/scanplan/warehouse_plan.h"
#include "common/util/numbers.h"
#include "services/scanplan/scan_planner.h"

ABSL_FLAG(std::string, areas, "25000,67500", "Warehouse floor areas (m²), comma-separated.");
ABSL_FLAG(std::string, lines, "50,100", "R per area (lines per m²), comma-separated, as many.");
ABSL_FLAG(double, cell, 0.5, "delta (m).");
ABSL_FLAG(int, threads, 2, "Worker threads.");
ABSL_FLAG(bool, peer, true, "Also run the exhaustive (non-lazy) greedy of the thesis.");
ABSL_FLAG(std::string, write_plan, "", "Write the first area's plan.json here and exit.");

namespace scanforge {
namespace {

double PeakMiB() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

double Seconds(const ScanPlan& plan, const std::string& phase) {
  for (const PlanPhase& p : plan.phases) {
    if (p.name == phase) return p.seconds;
  }
  return 0;
}

double Total(const ScanPlan& plan) {
  double total = 0;
  for (const PlanPhase& p : plan.phases) total += p.seconds;
  return total;
}

int Run() {
  std::vector<double> areas, lines;
  for (absl::string_view a : absl::StrSplit(absl::GetFlag(FLAGS_areas), ',')) {
    double v = 0;
    if (!ParseNumber(a, &v)) return 2;
    areas.push_back(v);
  }
  for (absl::string_view a : absl::StrSplit(absl::GetFlag(FLAGS_lines), ',')) {
    double v = 0;
    if (!ParseNumber(a, &v)) return 2;
    lines.push_back(v);
  }
  if (lines.size() != areas.size()) {
    std::fprintf(stderr, "--lines needs one R per area\n");
    return 2;
  }
  if (!absl::GetFlag(FLAGS_write_plan).empty()) {
    std::ofstream(absl::GetFlag(FLAGS_write_plan)) << PlanJson(SyntheticWarehouse(areas[0]));
    return 0;
  }
  for (size_t i = 0; i < areas.size(); ++i) {
    const FloorPlan plan = SyntheticWarehouse(areas[i]);
    ScanplanOptions options;
    options.cell = absl::GetFlag(FLAGS_cell);
    options.lines_per_m2 = lines[i];
    options.threads = absl::GetFlag(FLAGS_threads);
    const auto start = std::chrono::steady_clock::now();
    absl::StatusOr<ScanPlan> lazy = PlanScanStations(plan, options);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!lazy.ok()) {
      std::fprintf(stderr, "%s\n", lazy.status().ToString().c_str());
      return 1;
    }
    const ScanPlan& p = *lazy;
    std::printf(
        "area %.0f m² (%d x %d cells, %lld floor, %zu candidates, %zu segments) delta %.2f R %.0f "
        "threads %d\n",
        areas[i], p.grid.frame.width, p.grid.frame.height,
        static_cast<long long>(p.grid.floor_cells), p.grid.candidates.size(), plan.segments.size(),
        options.cell, options.lines_per_m2, options.threads);
    std::printf(
        "  lazy: %.1f s wall (grid %.2f, visibility %.1f, greedy %.1f, reduce %.1f, route %.1f, "
        "coverage %.2f); %lld evaluations; visibility %.0f MiB (%lld runs); peak RSS %.0f MiB\n",
        wall, Seconds(p, "grid"), Seconds(p, "visibility"), Seconds(p, "greedy"),
        Seconds(p, "reduce"), Seconds(p, "route"), Seconds(p, "coverage"),
        static_cast<long long>(p.gain_evaluations), p.visibility_mib,
        static_cast<long long>(p.visible_runs), PeakMiB());
    std::printf(
        "  stations: greedy %d, reduced %d (%d removed, %d swaps, %.1f %% fewer); covered %lld of "
        "%lld coverable; route %.0f m (greedy order %.0f m)\n",
        p.stations_greedy, p.stations_reduced, p.removed, p.swaps,
        100.0 * (p.stations_greedy - p.stations_reduced) / std::max(1, p.stations_greedy),
        static_cast<long long>(p.covered_cells), static_cast<long long>(p.coverable_cells),
        p.route_length_m, p.greedy_order_length_m);
    std::fflush(stdout);
    if (!absl::GetFlag(FLAGS_peer)) continue;
    ScanplanOptions plain = options;
    plain.reduce = false;
    plain.route = false;
    absl::StatusOr<ScanPlan> exhaustive =
        PlanScanStations(plan, plain, {}, GreedySearch::kExhaustive);
    if (!exhaustive.ok()) return 1;
    const double greedy_lazy = Seconds(p, "greedy");
    const double greedy_peer = Seconds(*exhaustive, "greedy");
    bool same = exhaustive->stations.size() == static_cast<size_t>(p.stations_greedy);
    std::printf(
        "  peer (exhaustive greedy, thesis §6.3): greedy %.1f s, %lld evaluations, %zu stations; "
        "lazy/peer: greedy time %.3f, evaluations %.4f, whole run %.1f s vs %.1f s; same count: "
        "%s\n",
        greedy_peer, static_cast<long long>(exhaustive->gain_evaluations),
        exhaustive->stations.size(), greedy_lazy / greedy_peer,
        static_cast<double>(p.gain_evaluations) / exhaustive->gain_evaluations, Total(p),
        Total(*exhaustive), same ? "yes" : "no");
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace scanforge

int main(int argc, char** argv) {
  absl::ParseCommandLine(argc, argv);
  return scanforge::Run();
}
