#ifndef SCANFORGE_TOOLS_EVALUATE_GROUND_QUALITY_H_
#define SCANFORGE_TOOLS_EVALUATE_GROUND_QUALITY_H_

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "common/store/store.h"
#include "services/ground/ground_segmentation.h"
#include "tools/simulate/survey.h"

namespace scanforge {

// Point-wise agreement of a ground segmentation with the simulator's labels: ground truth is
// every point labelled floor or ramp.
struct Confusion {
  uint64_t true_positive = 0, false_positive = 0, false_negative = 0, true_negative = 0;
  // False positives and negatives by simulator label (simulate::Label values).
  std::array<uint64_t, 32> false_positive_by_label{};
  std::array<uint64_t, 32> false_negative_by_label{};

  std::array<uint64_t, 32> points_by_label{};
  // Ground points lost, by the phase that dropped them (PointVerdict values).
  std::array<uint64_t, 5> false_negative_by_phase{};

  void Add(bool truth, uint8_t label, PointVerdict verdict);
  // "ground points lost: N outside the cones, N by normals, N not reached, N as a wall's foot"
  std::string LostSummary() const;
  uint64_t total() const;
  double precision() const;
  double recall() const;
  double f1() const;
  double accuracy() const;
};

// Where a segmentation's strict mistakes lie: by height above the true floor and by horizontal
// distance to the nearest surface of something standing on it (a scene triangle other than
// floor, ramp or ceiling, cut to its part within kFootBand of the floor). Separates a wall's or
// a box's foot (within range noise of both) from noise on open floor and from lifted surfaces.
struct ErrorBreakdown {
  // Upper bin edges (m); a last bin holds everything beyond.
  static constexpr std::array<double, 8> kHeightEdges = {-0.002, 0,     0.001, 0.002,
                                                         0.003,  0.005, 0.01,  0.02};
  static constexpr std::array<double, 8> kDistanceEdges = {0.0005, 0.001, 0.002, 0.005,
                                                           0.01,   0.02,  0.05,  0.1};
  static constexpr size_t kHeightBins = kHeightEdges.size() + 1;
  static constexpr size_t kDistanceBins = kDistanceEdges.size() + 1;
  static constexpr double kFootBand = 0.05;

  // Strict false positives by label (simulate::Label values) and bin, and all of them by height
  // and distance together.
  std::array<std::array<uint64_t, kHeightBins>, 32> false_positive_by_height{};
  std::array<std::array<uint64_t, kDistanceBins>, 32> false_positive_by_distance{};
  std::array<std::array<uint64_t, kDistanceBins>, kHeightBins> false_positive{};
  // Floor and ramp points by distance, and those not taken for ground: what a rule near
  // surfaces costs in recall.
  std::array<uint64_t, kDistanceBins> ground_by_distance{};
  std::array<uint64_t, kDistanceBins> ground_lost_by_distance{};

  // `height` above the true floor, `distance` to the nearest surface (m, infinity for none near).
  void Add(bool truth, uint8_t label, PointVerdict verdict, double height, double distance);
  // The tables as text, one row per line, heights and distances in mm.
  std::string Format() const;
};

// The height grid against the true floor, on cells with data where the floor is exposed.
struct GridError {
  int64_t cells = 0;
  double rms = 0, p99 = 0, max = 0;  // |grid - true floor| at the cell centre, m
};

// 2 σ of the simulated range noise.
inline constexpr double kSurfaceTolerance = 0.002;

struct GroundQuality {
  std::optional<simulate::SurveyResult> survey;
  GroundResult result;
  // Against the labels as they are: a wall's or a box's lowest millimetres count as not ground.
  Confusion confusion;
  // Taking any point within kSurfaceTolerance of the true floor for floor, as a hand labeller
  // would: within the scanner's noise no method can tell a wall's foot from the floor beside it.
  Confusion tolerant;
  ErrorBreakdown breakdown;
  GridError grid;
  // Points the segmentation got wrong, where and why (kept when keep_lost is set): ground
  // points lost (verdict != kGround) and other points taken for ground (verdict == kGround).
  struct LostPoint {
    float x, y, z;
    PointVerdict verdict;
  };
  std::vector<LostPoint> lost;
  double ingest_seconds = 0, segment_seconds = 0, classify_seconds = 0;
  GroundOptions options;  // as run
};

// Simulates `scene` into survey `survey_id` of `store`, committed, each point's simulator label
// in its classification column.
absl::StatusOr<simulate::SurveyResult> SimulateIntoStore(const simulate::SurveyOptions& scene,
                                                         Store* store,
                                                         const std::string& survey_id);

// Simulates `scene` into a survey in a store under `work_dir` (the truth label of each point in
// its classification column), segments it with `options` and scores it. With derive_lengths the
// voxel, the radii and the grid cell follow the survey's spacing (DeriveLengths), as the job's
// defaults do; `lengths` then says what they were.
absl::StatusOr<GroundQuality> EvaluateGround(const simulate::SurveyOptions& scene,
                                             const GroundOptions& options,
                                             const std::string& work_dir, bool keep_lost = false,
                                             bool derive_lengths = false);

// The scene the quality tests and the bench share: the default warehouse (bumps, joints,
// mezzanine, dock with a truck bed, racks, clutter, moving objects) in a hall of the given size,
// with slopes and a ramp within the method's rated 2 % and no drain channel (the default 6 %
// ramp and the drain's 20 % flanks are steeper than I_max: the bench reports them apart).
simulate::SurveyOptions QualityScene(double length, double width, double step_mrad);

}  // namespace scanforge

#endif  // SCANFORGE_TOOLS_EVALUATE_GROUND_QUALITY_H_
