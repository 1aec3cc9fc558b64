#ifndef SCANFORGE_SERVICES_INGEST_EXPORT_H_
#define SCANFORGE_SERVICES_INGEST_EXPORT_H_

#include <functional>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"
#include "common/survey/survey_reader.h"

namespace scanforge {

// ASPRS classes of an export that keeps the excluded points (LAS 1.4 R15 table 17; each fits the
// 0-31 of every point format).
inline constexpr uint8_t kUnclassifiedClass = 1;
inline constexpr uint8_t kCleanedClass = 7;  // "low point (noise)": removed by a cleaning
// "temporal exclusion: features excluded due to changes over time between data sources": what a
// moving object seen by one scan and not the others is.
inline constexpr uint8_t kMovingClass = 22;

struct ExportOptions {
  // Classify every point by the survey's exclusions (survey.mask()): cleaned and moving points
  // get the classes above, the others keep theirs (kUnclassifiedClass when they have none).
  // Open the reader with keep_cleaned and keep_moving so that it yields them.
  bool classify_exclusions = false;
};

// Writes a stored survey, scan by scan with its pose and origin, through `writer` (E57 and PTX
// keep the scans; single-cloud formats merge them in the world frame): the points `survey`
// yields, which by default leaves out the cleaned and moving ones. Returns the points written.
// `progress` hears the fraction done after each block; an error from it stops the export with
// that error (a job cancelled).
absl::StatusOr<uint64_t> ExportSurvey(const SurveyReader& survey, PointWriter& writer,
                                      const std::function<absl::Status(double fraction)>& progress,
                                      const ExportOptions& options = {});

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_EXPORT_H_
