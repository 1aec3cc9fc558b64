#ifndef SCANFORGE_TOOLS_SIMULATE_GROUND_TRUTH_H_
#define SCANFORGE_TOOLS_SIMULATE_GROUND_TRUTH_H_

#include <string>

#include "absl/status/status.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {

// The ground-truth files of a survey directory (README.md documents each format). labels.bin is
// streamed during the survey by a LabelFileSink; the rest is written once it is done.
inline constexpr char kLabelsFile[] = "labels.bin";
inline constexpr char kFloorGridFile[] = "floor_height.f32";
inline constexpr char kFloorGridSidecar[] = "floor_height.json";
inline constexpr char kFloorPlanFile[] = "floor_plan.json";
inline constexpr char kSurveyFile[] = "survey.json";

struct GroundTruthOptions {
  // Cell size of the true floor height grid, m. 1 cm is the thesis' fine grid (§3.4) and makes
  // 24 M cells for the default hall.
  double grid_resolution = 0.01;
};

// Writes the floor height grid, the floor plan and the survey manifest into `dir`.
absl::Status WriteGroundTruth(const SurveyResult& survey, const SurveyOptions& survey_options,
                              const GroundTruthOptions& options, const std::string& dir);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_GROUND_TRUTH_H_
