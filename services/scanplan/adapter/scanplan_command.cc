#include "services/scanplan/adapter/scanplan_command.h"

#include <cstdio>

#include "common/cli/command_errors.h"
#include "common/cli/flag_set.h"
#include "common/cli/params_flags.h"
#include "common/cli/terminal.h"
#include "common/util/file.h"
#include "services/scanplan/adapter/scanplan_job.h"

namespace scanforge {
namespace {

constexpr char kCommand[] = "scanplan";

void PrintReport(const std::string& out, const v1::ScanplanReport& r) {
  for (const std::string& warning : r.warnings()) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  for (const v1::ScanplanPhase& phase : r.phases()) {
    std::fprintf(stderr, "%-12s %8.2f s\n", phase.name().c_str(), phase.seconds());
  }
  if (r.mode() == "evaluate") {
    std::printf(
        "%s: %d stations evaluated, %lld of %lld cells covered (%.2f %%), %.1f m² uncovered, "
        "%lld below the overlap, %lld badly placed\n",
        out.c_str(), r.stations_size(), static_cast<long long>(r.covered()),
        static_cast<long long>(r.cells()), 100 * r.fraction(), r.uncovered_area_m2(),
        static_cast<long long>(r.overlap_failures()),
        static_cast<long long>(r.position_failures()));
    return;
  }
  std::printf(
      "%s: %d stations (greedy %d), %lld of %lld cells covered (%.2f %%), route %.0f m, %.1f s\n",
      out.c_str(), r.stations_reduced(), r.stations_greedy(), static_cast<long long>(r.covered()),
      static_cast<long long>(r.cells()), 100 * r.fraction(), r.route_length_m(), r.seconds());
}

}  // namespace

int RunScanplanCommand(int argc, char** argv) {
  std::string out;
  v1::ScanplanParams params;
  cli::FlagSet flags(
      {.name = "scanforge scanplan",
       .summary = "plans where to set up the laser scanner on a floor plan (thesis ch. 6).",
       .usage = "--plan=FILE --out=DIR [--stations=FILE] [flags]",
       .details = "Reads a DXF (LINE, LWPOLYLINE, POLYLINE, CIRCLE, ARC; closed polylines are "
                  "solids) or plan.json.\nWrites into DIR: stations.json, stations.csv, "
                  "stations.dxf (layer SCAN_STATIONS), coverage.png\nand scanplan.json (counts "
                  "before and after the reduction, coverage, overlaps, route, phases).\nWith "
                  "--stations, evaluates that placement instead of planning one.",
       .example = "scanforge scanplan --plan=warehouse.dxf --out=plan --lines_per_m2=50"});
  flags.Add("out", &out, "Directory for the deliverables (created; all or none are written).");
  flags.Group("Scan planning (scanforge.v1.ScanplanParams)");
  if (absl::Status s = cli::BindParamsFlags(flags, params); !s.ok()) {
    return cli::Fail(kCommand, s);
  }
  const cli::ParsedCommandLine line = flags.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (!line.args().empty()) return cli::UsageError(kCommand, "unexpected arguments");
  if (out.empty()) return cli::UsageError(kCommand, "--out is required");
  if (params.plan_path().empty()) return cli::UsageError(kCommand, "--plan is required");
  absl::StatusOr<ScanplanOptions> options = ScanplanOptionsFromParams(params);
  if (!options.ok()) return cli::UsageError(kCommand, options.status().message());

  ScanplanInput input;
  absl::StatusOr<std::string> plan = ReadFileToString(params.plan_path(), "--plan");
  if (!plan.ok()) return cli::UsageError(kCommand, plan.status().message());
  input.plan_name = params.plan_path();
  input.plan = *std::move(plan);
  if (!params.stations_path().empty()) {
    absl::StatusOr<std::string> stations = ReadFileToString(params.stations_path(), "--stations");
    if (!stations.ok()) return cli::UsageError(kCommand, stations.status().message());
    input.stations_name = params.stations_path();
    input.stations = *std::move(stations);
  }

  cli::PhaseProgress progress;
  PlanMonitor monitor;
  monitor.progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    progress(phase, fraction, message);
  };
  absl::StatusOr<v1::ScanplanReport> report = RunScanplanJob(input, *options, out, monitor);
  progress.End();
  if (!report.ok()) {
    // A plan or a placement the planner cannot take is bad input, as a bad flag is.
    if (absl::IsInvalidArgument(report.status())) {
      return cli::UsageError(kCommand, report.status().message());
    }
    return cli::Fail(kCommand, report.status());
  }
  PrintReport(out, *report);
  return 0;
}

}  // namespace scanforge
