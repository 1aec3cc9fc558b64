#ifndef SCANFORGE_TOOLS_SIMULATE_SURVEY_MANIFEST_H_
#define SCANFORGE_TOOLS_SIMULATE_SURVEY_MANIFEST_H_

#include <string>

#include "absl/status/status.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {

// survey.json: how the survey was taken. The scanner settings, the label values, and per scan
// its station, true floor height under the tripod (the ideal "virtual point" of thesis §3.3.1),
// pose, counts and the index of its first point in labels.bin; then the moving objects with
// the scan each is present in.
absl::Status WriteSurveyManifest(const SurveyResult& survey, const SurveyOptions& options,
                                 const std::string& path);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_SURVEY_MANIFEST_H_
