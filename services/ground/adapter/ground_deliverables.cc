#include "services/ground/adapter/ground_deliverables.h"

#include <google/protobuf/util/json_util.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "absl/strings/str_cat.h"
#include "common/raster/grid_file.h"
#include "common/survey/survey_results.h"
#include "common/util/file.h"
#include "services/ground/adapter/ground_job.h"

namespace scanforge {
namespace {

namespace fs = std::filesystem;

// The deliverables the services downstream read; the others (maps, LAS, E57) stay in the store.
constexpr const char* kFilesRead[] = {kGroundReportFile, kHeightGridFile, kHeightGridMetaFile,
                                      kHeightGridProvenanceFile};

GridFrame FrameOf(const v1::GroundGridReport& grid) {
  return {.origin_x = grid.origin_x(),
          .origin_y = grid.origin_y(),
          .resolution = grid.resolution(),
          .width = grid.width(),
          .height = grid.height()};
}

absl::Status DownloadBlob(Store& store, const std::string& blob_id, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return absl::UnavailableError(absl::StrCat(path, ": cannot create"));
  absl::Status read = store.ReadBlob(blob_id, [&](absl::string_view chunk) {
    out.write(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    return out.good() ? absl::OkStatus() : absl::UnavailableError(absl::StrCat(path, ": write"));
  });
  if (!read.ok()) return read;
  out.close();
  if (!out) return absl::UnavailableError(absl::StrCat(path, ": write"));
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<GroundDeliverables> ReadGroundDeliverables(const std::string& dir) {
  const std::string report_path = (fs::path(dir) / kGroundReportFile).string();
  absl::StatusOr<std::string> json = ReadFileToString(report_path, "ground report");
  if (!json.ok()) return json.status();
  GroundDeliverables result;
  result.dir = dir;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;
  if (!google::protobuf::util::JsonStringToMessage(*json, &result.report, options).ok()) {
    return absl::DataLossError(absl::StrCat(report_path, ": not a ground report"));
  }
  const GridFrame frame = FrameOf(result.report.grid());
  if (frame.cells() <= 0 || !(frame.resolution > 0)) {
    return absl::DataLossError(absl::StrCat(report_path, ": grid: the report has no height grid"));
  }
  const fs::path grid = fs::path(dir) / kHeightGridFile;
  std::error_code error;
  const uintmax_t size = fs::file_size(grid, error);
  if (error) return absl::NotFoundError(absl::StrCat(grid.string(), ": ", error.message()));
  if (size != static_cast<uintmax_t>(frame.cells()) * sizeof(float)) {
    return absl::DataLossError(absl::StrCat(grid.string(), ": ", size, " bytes, the report's grid ",
                                            frame.width, " x ", frame.height, " needs ",
                                            frame.cells() * sizeof(float)));
  }
  return result;
}

absl::StatusOr<FloorSurface> LoadFloorSurface(const GroundDeliverables& result, double resolution) {
  absl::StatusOr<std::unique_ptr<GridFile>> grid = GridFile::Open(
      (fs::path(result.dir) / kHeightGridFile).string(), FrameOf(result.report.grid()));
  if (!grid.ok()) return grid.status();
  return FloorSurface::Resample(**grid, resolution);
}

absl::StatusOr<std::optional<GroundDeliverables>> FetchLatestGroundDeliverables(
    Store& store, absl::string_view survey_id, const std::string& dir) {
  absl::StatusOr<std::optional<JobResults>> newest = NewestJobResults(store, survey_id, "ground");
  if (!newest.ok()) return newest.status();
  if (!newest->has_value()) return std::nullopt;
  const std::string& job_id = (*newest)->job_id;
  const std::map<std::string, std::string>& blobs = (*newest)->blob_ids;
  std::error_code error;
  fs::create_directories(dir, error);
  if (error) return absl::UnavailableError(absl::StrCat(dir, ": ", error.message()));
  for (const char* name : kFilesRead) {
    auto blob = blobs.find(name);
    if (blob == blobs.end()) continue;  // older jobs had no provenance raster
    if (absl::Status s = DownloadBlob(store, blob->second, (fs::path(dir) / name).string());
        !s.ok()) {
      return s;
    }
  }
  absl::StatusOr<GroundDeliverables> result = ReadGroundDeliverables(dir);
  if (!result.ok()) {
    return absl::DataLossError(absl::StrCat("ground job ", job_id, " of survey ", survey_id, ": ",
                                            result.status().message()));
  }
  result->job_id = job_id;
  return *std::move(result);
}

absl::StatusOr<GroundDeliverables> ObtainGroundDeliverables(Store& store,
                                                            const SurveyReader& survey,
                                                            const std::string& dir,
                                                            const GroundMonitor& monitor) {
  absl::StatusOr<std::optional<GroundDeliverables>> stored =
      FetchLatestGroundDeliverables(store, survey.record().id(), dir);
  if (!stored.ok()) return stored.status();
  if (stored->has_value()) return **std::move(stored);
  absl::StatusOr<GroundJobOptions> options = GroundJobOptionsFromParams(v1::GroundParams());
  if (!options.ok()) return options.status();
  absl::StatusOr<v1::GroundReport> report = RunGroundJob(survey, *options, dir, monitor);
  if (!report.ok()) return report.status();
  return ReadGroundDeliverables(dir);
}

}  // namespace scanforge
