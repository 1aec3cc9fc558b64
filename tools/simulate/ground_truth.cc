#include "tools/simulate/ground_truth.h"

#include "absl/strings/str_cat.h"
#include "tools/simulate/floor_grid.h"
#include "tools/simulate/floor_plan.h"
#include "tools/simulate/survey_manifest.h"

namespace scanforge::simulate {

absl::Status WriteGroundTruth(const SurveyResult& survey, const SurveyOptions& survey_options,
                              const GroundTruthOptions& options, const std::string& dir) {
  const auto in_dir = [&dir](const char* name) { return absl::StrCat(dir, "/", name); };
  if (absl::Status s = WriteFloorGrid(survey.warehouse, options.grid_resolution,
                                      in_dir(kFloorGridFile), in_dir(kFloorGridSidecar));
      !s.ok()) {
    return s;
  }
  if (absl::Status s = WriteFloorPlan(survey.warehouse, in_dir(kFloorPlanFile)); !s.ok()) {
    return s;
  }
  return WriteSurveyManifest(survey, survey_options, in_dir(kSurveyFile));
}

}  // namespace scanforge::simulate
