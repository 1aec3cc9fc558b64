#include "tools/simulate/simulate_command.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "common/formats/registry.h"
#include "tools/simulate/binary_point_writer.h"
#include "tools/simulate/ground_truth.h"
#include "tools/simulate/label_file.h"
#include "tools/simulate/simulate_flags.h"
#include "tools/simulate/sinks.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {
namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// --format: any format of the repository's registry, the simulator's own sfb, or none (ground
// truth only). New formats come in through the registry without a change here.
constexpr char kOwnFormat[] = "sfb";
constexpr char kNoPoints[] = "none";

absl::Status CheckFormat(const std::string& name) {
  if (name == kOwnFormat || name == kNoPoints) return absl::OkStatus();
  return ParseFormat(name).status();
}

absl::StatusOr<std::unique_ptr<PointWriter>> OpenWriter(const std::string& name,
                                                        const std::string& dir) {
  if (name == kOwnFormat) return OpenBinaryPointWriter(absl::StrCat(dir, "/points.sfb"));
  absl::StatusOr<PointFormat> format = ParseFormat(name);
  if (!format.ok()) return format.status();
  return OpenPointWriter(absl::StrCat(dir, "/points.", FormatName(*format)), *format);
}

// As FlagSet::Parse reports its own usage errors, naming the program as it was run.
int UsageError(const char* program, absl::string_view message) {
  std::fprintf(stderr, "%s: %s\nSee: %s --help\n", program, std::string(message).c_str(), program);
  return kExitUsage;
}

int Fail(const char* program, const absl::Status& status) {
  std::fprintf(stderr, "%s: %s\n", program, status.ToString().c_str());
  return kExitFailure;
}

void PrintProgress(const ScanReport& r) {
  std::fprintf(stderr,
               "scan %d/%d at (%.2f, %.2f): %.2f M rays, %.2f M points, %d moving, %.2f s, "
               "%.2f M rays/s\n",
               r.index + 1, r.count, r.station.xy.x(), r.station.xy.y(),
               static_cast<double>(r.stats.rays) * 1e-6, static_cast<double>(r.stats.points) * 1e-6,
               r.moving_objects, r.seconds,
               r.seconds > 0 ? static_cast<double>(r.stats.rays) * 1e-6 / r.seconds : 0.0);
}

}  // namespace

int RunSimulateCommand(int argc, char** argv) {
  const char* program = argc > 0 ? argv[0] : "scanforge-simulate";
  SimulateFlags flags;
  const cli::FlagSet flag_set = SimulateFlagSet(program, &flags);
  const cli::ParsedCommandLine line = flag_set.Parse(argc, argv);
  if (line.done()) return line.exit_code();
  if (absl::Status status = CheckSimulateCommandLine(line.args(), flags); !status.ok()) {
    return UsageError(program, status.message());
  }
  if (absl::Status status = CheckFormat(flags.format); !status.ok()) {
    return UsageError(program, absl::StrCat("--format: ", status.message()));
  }
  const std::string& dir = flags.out_dir;
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    return Fail(program, absl::InvalidArgumentError(
                             absl::StrCat("cannot create ", dir, ": ", error.message())));
  }
  std::unique_ptr<ScanSink> points;
  if (flags.format != kNoPoints) {
    absl::StatusOr<std::unique_ptr<PointWriter>> writer = OpenWriter(flags.format, dir);
    if (!writer.ok()) return Fail(program, writer.status());
    points = std::make_unique<PointWriterSink>(std::move(*writer));
  }
  absl::StatusOr<std::unique_ptr<LabelFileSink>> labels =
      LabelFileSink::Create(absl::StrCat(dir, "/", kLabelsFile));
  if (!labels.ok()) return Fail(program, labels.status());
  std::vector<ScanSink*> sinks = {labels->get()};
  if (points != nullptr) sinks.push_back(points.get());
  TeeSink sink(sinks);

  flags.survey.on_scan = PrintProgress;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(flags.survey, sink);
  if (!survey.ok()) return Fail(program, survey.status());
  int64_t rays = 0, point_count = 0;
  for (const ScanStats& scan : survey->scans) {
    rays += scan.rays;
    point_count += scan.points;
  }
  std::fprintf(stderr,
               "%zu scans, %zu triangles: %.1f M rays, %.1f M points in %.1f s, %.2f M rays/s "
               "on %d threads\n",
               survey->stations.size(), survey->warehouse.mesh.triangle_count(),
               static_cast<double>(rays) * 1e-6, static_cast<double>(point_count) * 1e-6,
               survey->seconds, static_cast<double>(rays) * 1e-6 / survey->seconds,
               flags.survey.threads);

  const absl::Time start = absl::Now();
  if (absl::Status s = WriteGroundTruth(*survey, flags.survey, flags.ground_truth, dir); !s.ok()) {
    return Fail(program, s);
  }
  std::fprintf(stderr, "ground truth in %.1f s; wrote %s\n",
               absl::ToDoubleSeconds(absl::Now() - start), dir.c_str());
  return 0;
}

}  // namespace scanforge::simulate
