#include "services/ingest/ingest.h"

#include <sys/stat.h>

#include <filesystem>
#include <thread>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "common/formats/registry.h"
#include "common/util/sha256.h"
#include "services/ingest/block_queue.h"

namespace scanforge {
namespace {

// Blocks in flight between the reading and the tiling thread.
constexpr size_t kQueueBlocks = 4;

std::string Stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// Reads the current scan of `reader` on its own thread into `writer`.
absl::Status PipeScan(PointReader& reader, SurveyWriter& writer, size_t block_points,
                      const IngestMonitor& monitor,
                      const std::function<void(uint64_t points)>& on_points) {
  BlockQueue queue(kQueueBlocks);
  std::thread producer([&] {
    while (true) {
      PointBlock block;
      absl::StatusOr<size_t> n = reader.Read(block_points, &block);
      if (!n.ok()) return queue.Close(n.status());
      if (*n == 0) return queue.Close(absl::OkStatus());
      if (!queue.Push(std::move(block))) return;
    }
  });
  absl::Status status;
  PointBlock block;
  while (queue.Pop(&block)) {
    status = monitor.check_stop();
    if (status.ok()) status = writer.Add(block);
    if (!status.ok()) {
      queue.Close(status);
      break;
    }
    on_points(block.size());
  }
  producer.join();
  if (!status.ok()) return status;
  return queue.status();
}

}  // namespace

absl::StatusOr<IngestOptions> IngestOptionsFromParams(const v1::IngestParams& params,
                                                      OriginTable origins) {
  if (params.tile_size() < 0 || params.tile_size() > 1000 ||
      (params.tile_size() > 0 && params.tile_size() < 0.5)) {
    return absl::InvalidArgumentError(
        absl::StrCat("tile_size: ", params.tile_size(), " m; 0 (10 m) or 0.5 to 1000 m"));
  }
  IngestOptions options;
  options.name = params.name();
  if (params.tile_size() > 0) options.tiling.tile_size = params.tile_size();
  options.origins = std::move(origins);
  return options;
}

absl::StatusOr<std::string> LocalFileContentId(const std::string& path, absl::string_view field) {
  struct stat st;
  if (stat(path.c_str(), &st) != 0) {
    return absl::NotFoundError(absl::StrCat(field, ": no file ", path));
  }
  return absl::StrCat(path, " ", st.st_size, " ", st.st_mtime);
}

std::string SurveyIdFor(absl::Span<const std::string> content_ids, const IngestOptions& options) {
  Sha256 hash;
  for (const std::string& id : content_ids) hash.Update(absl::StrCat(id, "\n"));
  hash.Update(absl::StrFormat("tile %.6f name %s", options.tiling.tile_size, options.name));
  for (const auto& [name, origin] : options.origins) {
    hash.Update(
        absl::StrFormat("origin %s %.6f %.6f %.6f", name, origin.x(), origin.y(), origin.z()));
  }
  return absl::StrCat("s", hash.FinishHex().substr(0, 20));
}

absl::StatusOr<IngestOutcome> IngestFiles(Store* store, const Fence& fence,
                                          const std::string& survey_id,
                                          const std::string& generation,
                                          absl::Span<const IngestInput> inputs,
                                          const IngestOptions& options,
                                          const IngestMonitor& monitor) {
  if (inputs.empty()) return absl::InvalidArgumentError("no input files");
  const absl::Time start = absl::Now();
  std::vector<uint64_t> sizes;
  uint64_t total_bytes = 0;
  for (const IngestInput& input : inputs) {
    std::error_code error;
    sizes.push_back(std::filesystem::file_size(input.path, error));
    if (error) return absl::NotFoundError(absl::StrCat(input.source, ": ", error.message()));
    total_bytes += sizes.back();
  }

  SurveyWriter writer(store, fence, survey_id, generation, options.tiling);
  IngestOutcome outcome;
  std::vector<std::string> warnings;
  uint64_t bytes_before = 0;
  uint64_t points = 0;
  for (size_t f = 0; f < inputs.size(); ++f) {
    const IngestInput& input = inputs[f];
    absl::StatusOr<std::unique_ptr<ByteSource>> source = OpenFileSource(input.path);
    if (!source.ok()) return source.status();
    absl::StatusOr<std::unique_ptr<PointReader>> reader = OpenPointReader(*std::move(source));
    if (!reader.ok()) return reader.status();
    while (true) {
      absl::StatusOr<std::optional<ScanInfo>> scan = (*reader)->NextScan();
      if (!scan.ok()) return scan.status();
      if (!scan->has_value()) break;
      ScanInfo& info = **scan;
      if (!info.origin.has_value()) {
        auto it = options.origins.find(info.name);
        if (it == options.origins.end()) it = options.origins.find(Stem(input.path));
        if (it != options.origins.end()) {
          info.origin = it->second;
        } else {
          warnings.push_back(absl::StrCat(
              input.source, ": scan '", info.name,
              "' has no scanner position; ground segmentation and ray tracing need one "
              "(give the stations as an origins CSV/JSON)"));
        }
      }
      if (absl::Status s = writer.BeginScan(info, input.source); !s.ok()) return s;
      uint64_t scan_points = 0;
      const double file_start =
          static_cast<double>(bytes_before) / std::max<uint64_t>(1, total_bytes);
      const double file_share = static_cast<double>(sizes[f]) / std::max<uint64_t>(1, total_bytes);
      absl::Status status =
          PipeScan(**reader, writer, options.read_block_points, monitor, [&](uint64_t n) {
            scan_points += n;
            points += n;
            const double within =
                info.point_count.value_or(0) > 0
                    ? std::min(1.0, static_cast<double>(scan_points) / *info.point_count)
                    : 0.5;
            monitor.progress(file_start + file_share * within,
                             absl::StrFormat("file %d/%d, scan '%s': %d points", f + 1,
                                             inputs.size(), info.name, scan_points));
          });
      if (!status.ok()) return status;
      if (absl::Status s = writer.EndScan(); !s.ok()) return s;
    }
    bytes_before += sizes[f];
  }

  const std::string name = options.name.empty() ? Stem(inputs[0].path) : options.name;
  absl::StatusOr<v1::SurveyRecord> survey = writer.Finish(name, absl::ToUnixMillis(absl::Now()));
  if (!survey.ok()) return survey.status();
  for (const std::string& warning : warnings) survey->add_warnings(warning);
  if (!survey->has_origins()) {
    survey->add_warnings("the survey has scans without scanner positions");
  }
  const double seconds = absl::ToDoubleSeconds(absl::Now() - start);
  v1::IngestReport& report = outcome.report;
  report.set_survey_id(survey_id);
  report.set_point_count(points);
  report.set_bytes_read(total_bytes);
  report.set_seconds(seconds);
  report.set_points_per_second(seconds > 0 ? points / seconds : 0);
  report.set_scans(survey->scan_count());
  report.set_tiles(survey->tiles_size());
  for (const std::string& warning : survey->warnings()) report.add_warnings(warning);
  outcome.survey = *std::move(survey);
  monitor.progress(1.0, absl::StrFormat("%d points in %d scans", points, report.scans()));
  return outcome;
}

}  // namespace scanforge
