#ifndef SCANFORGE_SERVICES_GROUND_GROW_STEP_MAP_H_
#define SCANFORGE_SERVICES_GROUND_GROW_STEP_MAP_H_

#include <vector>

namespace scanforge {

// The region grow's step per place, on a survey whose farthest rings lie farther apart than one
// step reaches (ours, beside the thesis's single τ): where a station's rings are dense the step
// stays at τ (a longer one reaches from the floor past objects' feet onto their tops), and far
// from every station it grows with the rings it has to connect.
//
// A station h above the floor with angular step ω puts its rings (ρ² + h²) ω / h apart at
// horizontal distance ρ (PointSpacing). The step at a place is ring_factor × the finest such
// spacing any station gives there, within [min_step, max_step]; it is held on a raster of
// `cell` metres over the survey's footprint (outside it: max_step).
class GrowStepMap {
 public:
  struct Station {
    double x = 0, y = 0;  // the scanner's origin
    double height = 0;    // h, above its floor
    double step_rad = 0;  // ω
  };
  struct Options {
    double ring_factor = 2.5;
    double min_step = 0.05;
    double max_step = 0.05;
    double cell = 0.25;
  };

  GrowStepMap(const std::vector<Station>& stations, double min_x, double min_y, double max_x,
              double max_y, const Options& options);

  float At(double x, double y) const;
  double max_step() const { return options_.max_step; }

 private:
  Options options_;
  double min_x_ = 0, min_y_ = 0;
  int columns_ = 0, rows_ = 0;
  std::vector<float> steps_;
};

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_GROUND_GROW_STEP_MAP_H_
