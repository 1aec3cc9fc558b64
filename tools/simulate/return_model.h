#ifndef SCANFORGE_TOOLS_SIMULATE_RETURN_MODEL_H_
#define SCANFORGE_TOOLS_SIMULATE_RETURN_MODEL_H_

#include <optional>

#include "tools/simulate/labels.h"
#include "tools/simulate/random.h"
#include "tools/simulate/scanner_options.h"

namespace scanforge::simulate {

// What the scanner records for one ray that hit a surface: the noisy range and the intensity.
struct Measurement {
  double range;
  float intensity;
};

// Turns a geometric hit into a measurement, or into no return (too near, too grazing).
class ReturnModel {
 public:
  explicit ReturnModel(const ScannerOptions& options);

  // `distance` to the hit along the unit ray, `cos_incidence` = |cos| of the angle between the
  // ray and the surface normal. `noise` is the block's own stream, so results do not depend
  // on which thread cast the block.
  std::optional<Measurement> Measure(double distance, double cos_incidence, Label label,
                                     Random& noise) const;
  // A mixed pixel: the beam falls on this ray's surface (`distance`, ...) and on a second one,
  // and range and intensity come out `weight` (in [0, 1]) of the way from the first to the
  // second. No return where the first surface alone gives none.
  std::optional<Measurement> MeasureMixed(double distance, double cos_incidence, Label label,
                                          double second_distance, double second_cos_incidence,
                                          Label second_label, double weight, Random& noise) const;
  // A spurious return: a uniformly random range within the scanner's limits, weak.
  Measurement MeasureOutlier(Random& noise) const;

 private:
  // What the surface sends back before noise.
  double Reflected(double distance, double cos_incidence, Label label) const;

  ScannerOptions options_;
  double min_cos_incidence_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_RETURN_MODEL_H_
