#ifndef SCANFORGE_SERVICES_INGEST_EXPORT_H_
#define SCANFORGE_SERVICES_INGEST_EXPORT_H_

#include <functional>

#include "absl/status/statusor.h"
#include "common/formats/point_reader.h"
#include "common/survey/survey_reader.h"

namespace scanforge {

// Writes a stored survey, scan by scan with its pose and origin, through `writer` (E57 and PTX
// keep the scans; single-cloud formats merge them in the world frame). Returns the points written.
absl::StatusOr<uint64_t> ExportSurvey(const SurveyReader& survey, PointWriter& writer,
                                      const std::function<void(double fraction)>& progress);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_INGEST_EXPORT_H_
