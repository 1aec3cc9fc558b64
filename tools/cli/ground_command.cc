// `scanforge ground (--survey=ID | --input=FILE,...) --out=DIR`: the ground service run offline.
#include <cstdio>

#include "absl/flags/declare.h"
#include "absl/flags/flag.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "common/util/file.h"
#include "services/ground/analysis/flatness.h"
#include "services/ground/job/ground_job.h"
#include "tools/cli/command.h"
#include "tools/cli/commands.h"
#include "tools/cli/job_flags.h"
#include "tools/cli/local_ingest.h"
#include "tools/cli/terminal.h"

ABSL_FLAG(std::string, input, "",
          "Point-cloud files to ingest first, comma-separated (instead of --survey).");
ABSL_FLAG(double, max_slope, 0.02, "I_max: the steepest floor slope (thesis 3.4, 3.7, 3.10).");
ABSL_FLAG(double, beta, 0.25, "Peak threshold of the height histograms, in [0, 1].");
ABSL_FLAG(double, phi1, 0,
          "Start of the elevation band below each station (degrees, < 0); 0: the blind cone's "
          "edge, found per scan.");
ABSL_FLAG(double, band_width, 10, "Width of that band (degrees).");
ABSL_FLAG(double, voxel_size, 0.005, "Down-sampling voxel (m).");
ABSL_FLAG(double, normal_radius, 0.05, "Radius of the normal plane fits (m).");
ABSL_FLAG(double, nu, 5, "theta_max = atan(nu * I_max) for the normal filter.");
ABSL_FLAG(double, grow_radius, 0.05, "tau: the region grow's step (m).");
ABSL_FLAG(double, range_noise_mm, 1,
          "The scanner's range noise (1 sigma, constant part, mm): decides a wall's foot.");
ABSL_FLAG(double, range_noise_ppm, 10, "The scanner's range noise per range (ppm).");
ABSL_FLAG(double, grid_resolution, 0.01, "Cell of the height grid and the maps (m).");
ABSL_FLAG(double, max_hole_area, 0, "Gaps larger than this (m^2) stay empty; 0: fill all.");
ABSL_FLAG(double, deviation_window, 1.0, "Window of the height-deviation map (m).");
ABSL_FLAG(double, tolerance_mm, 3, "Deviation beyond which the analysis marks a cell (mm).");
ABSL_FLAG(std::string, flatness, "",
          "Flatness limits: din18202-row1 .. din18202-row4, or a CSV file "
          "'distance_m,max_deviation_mm'.");
ABSL_FLAG(std::string, lanes, "",
          "AGV lanes to check flatness along (JSON or CSV file); default: the whole floor.");
ABSL_FLAG(bool, skip_las, false, "Do not write the classified LAS of the survey.");
ABSL_FLAG(bool, skip_e57, false, "Do not write the ground E57.");
ABSL_FLAG(int, threads, 2, "Worker threads.");
ABSL_FLAG(int64_t, cache_mib, 768,
          "Memory for the down-sampled candidates of phases 3-5 (MiB); tiles beyond it wait in "
          "scratch files.");

ABSL_DECLARE_FLAG(std::string, data_dir);

namespace scanforge::cli {
namespace {

constexpr char kCommand[] = "ground";

absl::StatusOr<v1::GroundParams> ParamsFromFlags(const std::string& survey_id) {
  v1::GroundParams params;
  params.set_survey_id(survey_id);
  params.set_max_slope(absl::GetFlag(FLAGS_max_slope));
  params.set_beta(absl::GetFlag(FLAGS_beta));
  params.set_phi1_deg(absl::GetFlag(FLAGS_phi1));
  params.set_band_width_deg(absl::GetFlag(FLAGS_band_width));
  params.set_voxel_size(absl::GetFlag(FLAGS_voxel_size));
  params.set_normal_radius(absl::GetFlag(FLAGS_normal_radius));
  params.set_nu(absl::GetFlag(FLAGS_nu));
  params.set_grow_radius(absl::GetFlag(FLAGS_grow_radius));
  params.set_range_noise_mm(absl::GetFlag(FLAGS_range_noise_mm));
  params.set_range_noise_ppm(absl::GetFlag(FLAGS_range_noise_ppm));
  params.set_grid_resolution(absl::GetFlag(FLAGS_grid_resolution));
  params.set_max_hole_area_m2(absl::GetFlag(FLAGS_max_hole_area));
  params.set_deviation_window(absl::GetFlag(FLAGS_deviation_window));
  params.set_tolerance_mm(absl::GetFlag(FLAGS_tolerance_mm));
  if (const std::string flatness = absl::GetFlag(FLAGS_flatness); !flatness.empty()) {
    if (LimitTablePreset(flatness).ok()) {
      params.set_flatness_preset(flatness);
    } else {
      absl::StatusOr<std::string> csv = ReadFileToString(flatness, "--flatness");
      if (!csv.ok()) return csv.status();
      params.set_flatness_table_csv(*csv);
    }
  }
  if (const std::string lanes = absl::GetFlag(FLAGS_lanes); !lanes.empty()) {
    absl::StatusOr<std::string> text = ReadFileToString(lanes, "--lanes");
    if (!text.ok()) return text.status();
    params.set_lanes(*text);
  }
  params.set_skip_classified_las(absl::GetFlag(FLAGS_skip_las));
  params.set_skip_ground_e57(absl::GetFlag(FLAGS_skip_e57));
  return params;
}

}  // namespace

int RunGroundCommand(int argc, char** argv) {
  const std::vector<std::string> args = ParseCommandLine(
      argc, argv,
      {.name = kCommand,
       .summary = "segments the floor of a survey (thesis ch. 3) and writes the ground analysis.",
       .usage = "(--survey=ID | --input=FILE[,FILE...]) --out=DIR [--data_dir=DIR] [options]\n\n"
                "Writes into DIR: classified.las (class 2 ground, 1 other), ground.e57 (coloured "
                "by height),\nheight_grid.f32 + height_grid.json, height_map.png, "
                "deviation_map.png, ground_analysis.png,\nground.json (virtual points, phases, "
                "regions, flatness). Runs offline on the data directory.",
       .flag_files = {"tools/cli/ground_command.cc", "tools/cli/local_ingest.cc",
                      "tools/cli/job_flags.cc", "gateway/gateway_flags.cc"}});
  if (!args.empty()) return UsageError(kCommand, "takes no arguments; files go in --input");
  const std::string out = absl::GetFlag(FLAGS_out);
  std::string survey_id = absl::GetFlag(FLAGS_survey);
  const std::string input = absl::GetFlag(FLAGS_input);
  if (out.empty()) return UsageError(kCommand, "--out is required");
  if (survey_id.empty() == input.empty()) {
    return UsageError(kCommand, "give one of --survey and --input");
  }
  absl::StatusOr<v1::GroundParams> params = ParamsFromFlags(survey_id);
  if (!params.ok()) return UsageError(kCommand, params.status().message());
  absl::StatusOr<GroundJobOptions> options = GroundJobOptionsFromParams(*params);
  if (!options.ok()) return UsageError(kCommand, options.status().message());
  const int threads = absl::GetFlag(FLAGS_threads);
  if (threads < 1 || threads > 256) return UsageError(kCommand, "--threads: 1 to 256");
  options->segmentation.threads = threads;
  const int64_t cache_mib = absl::GetFlag(FLAGS_cache_mib);
  if (cache_mib < 1 || cache_mib > (int64_t{1} << 20)) {
    return UsageError(kCommand, "--cache_mib: 1 to 1048576");
  }
  options->segmentation.tile_cache_bytes = cache_mib << 20;

  absl::StatusOr<LocalStoreSession> session =
      LocalStoreSession::Open(absl::GetFlag(FLAGS_data_dir));
  if (!session.ok()) return Fail(kCommand, session.status());
  if (!input.empty()) {
    absl::StatusOr<IngestOptions> ingest = IngestOptionsFromFlags();
    if (!ingest.ok()) return UsageError(kCommand, ingest.status().message());
    const std::vector<std::string> files = absl::StrSplit(input, ',', absl::SkipEmpty());
    absl::StatusOr<IngestOutcome> outcome = IngestLocalFiles(*session, files, *ingest);
    if (!outcome.ok()) return Fail(kCommand, outcome.status());
    survey_id = outcome->survey.id();
    std::fprintf(stderr, "survey %s: %llu points\n", survey_id.c_str(),
                 static_cast<unsigned long long>(outcome->survey.point_count()));
  }
  absl::StatusOr<SurveyReader> survey = SurveyReader::Open(session->store.get(), survey_id);
  if (!survey.ok()) return Fail(kCommand, survey.status());

  const bool tty = IsTty(stderr);
  GroundMonitor monitor;
  std::string last_phase;
  monitor.progress = [&](absl::string_view phase, double fraction, const std::string& message) {
    if (tty) {
      std::fprintf(stderr, "%s%-20s %s %s", kClearLine, std::string(phase).c_str(),
                   ProgressBar(fraction, 30).c_str(), message.c_str());
    } else if (phase != last_phase) {
      std::fprintf(stderr, "%s\n", std::string(phase).c_str());
    }
    last_phase = std::string(phase);
  };
  absl::StatusOr<v1::GroundReport> report = RunGroundJob(*survey, *options, out, monitor);
  if (tty) std::fprintf(stderr, "\n");
  if (!report.ok()) return Fail(kCommand, report.status());
  for (const std::string& warning : report->warnings()) {
    std::fprintf(stderr, "warning: %s\n", warning.c_str());
  }
  for (const v1::GroundPhaseReport& phase : report->phases()) {
    std::fprintf(stderr, "%-20s %12llu -> %12llu points %8.2f s\n", phase.name().c_str(),
                 static_cast<unsigned long long>(phase.points_in()),
                 static_cast<unsigned long long>(phase.points_out()), phase.seconds());
  }
  std::printf(
      "%s: %llu of %llu points ground, %d regions beyond %.1f mm, %.1f s (%.2f M points/s)\n",
      out.c_str(), static_cast<unsigned long long>(report->ground_points()),
      static_cast<unsigned long long>(report->survey_points()), report->regions_size(),
      report->tolerance_mm(), report->seconds(), report->points_per_second() / 1e6);
  return 0;
}

}  // namespace scanforge::cli
