#ifndef SCANFORGE_SERVICES_INGEST_INGEST_H_
#define SCANFORGE_SERVICES_INGEST_INGEST_H_

#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "common/store/store.h"
#include "common/survey/survey_writer.h"
#include "scanforge/v1/ingest.pb.h"
#include "scanforge/v1/survey.pb.h"
#include "services/ingest/origins.h"

namespace scanforge {

struct IngestInput {
  std::string path;    // a local file; its extension gives the format
  std::string source;  // what the survey records it as (the upload's name, the path)
};

struct IngestOptions {
  std::string name;  // survey name; default: the first input's stem
  SurveyWriterOptions tiling;
  OriginTable origins;  // scanner positions for scans without them, by scan name or file stem
  size_t read_block_points = 1 << 16;
};

// Where a long ingest is; `check_stop` ends it early with its status.
struct IngestMonitor {
  std::function<void(double fraction, const std::string& message)> progress =
      [](double, const std::string&) {};
  std::function<absl::Status()> check_stop = [] { return absl::OkStatus(); };
};

struct IngestOutcome {
  v1::SurveyRecord survey;  // to commit: until it is written, nothing of the survey is visible
  v1::IngestReport report;
};

// Reads every input, scan by scan, and tiles it into `store` under `generation`. Reading runs on
// one thread while tiling and compression run on another. A bad file fails the whole ingest with
// the reader's located error; what was written stays invisible.
absl::StatusOr<IngestOutcome> IngestFiles(Store* store, const Fence& fence,
                                          const std::string& survey_id,
                                          const std::string& generation,
                                          absl::Span<const IngestInput> inputs,
                                          const IngestOptions& options,
                                          const IngestMonitor& monitor);

// The options of `params` (name, tiling) with the scanner positions already loaded;
// INVALID_ARGUMENT naming the field for a value out of range.
absl::StatusOr<IngestOptions> IngestOptionsFromParams(const v1::IngestParams& params,
                                                      OriginTable origins);

// What identifies a local file's contents for SurveyIdFor without reading it: path, size and
// modification time. NOT_FOUND naming `field` and the path if there is no such file.
absl::StatusOr<std::string> LocalFileContentId(const std::string& path, absl::string_view field);

// The survey id of an ingest, from what identifies its inputs' contents (digests, or path, size
// and mtime) and the tiling: ingesting the same files again gives the same survey.
std::string SurveyIdFor(absl::Span<const std::string> content_ids, const IngestOptions& options);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_INGEST_H_
