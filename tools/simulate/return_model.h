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

 private:
  ScannerOptions options_;
  double min_cos_incidence_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_RETURN_MODEL_H_
