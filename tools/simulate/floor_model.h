#ifndef SCANFORGE_TOOLS_SIMULATE_FLOOR_MODEL_H_
#define SCANFORGE_TOOLS_SIMULATE_FLOOR_MODEL_H_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/types/span.h"

namespace scanforge::simulate {

// What makes the simulated slab hard to segment (thesis §3): no dominant plane, slopes near the
// 2 % the method is rated for, mm-scale bumps and joints, a drain and a ramp. Every feature is
// written so the height stays an exact function of (x, y).
struct FloorOptions {
  // Tilted sections along x, joined without steps, alternating up and down like a slab drained
  // to valleys. Each section's |slope| is drawn in [min_slope, max_slope].
  double section_length = 15.0;  // mean length of a section (m), jittered by ±30 %
  double min_slope = 0.005;
  double max_slope = 0.02;
  // Across y: two sections meeting at a ridge at mid-width, slope drawn in [0, max_cross_slope].
  double max_cross_slope = 0.005;

  // A ramp across the whole width up to a raised level; ramp_rise 0 leaves it out.
  double ramp_rise = 0.3;    // m
  double ramp_slope = 0.06;  // forklift ramps run 5-10 %, well above the 2 % ground threshold
  double ramp_start = 0.55;  // foot of the ramp, as a fraction of the hall length

  // A dished drain channel across the width, where water from the ramp collects; width 0 leaves
  // it out.
  double gutter_width = 0.3;   // m
  double gutter_depth = 0.03;  // m
  double gutter_offset = 1.5;  // m before the ramp foot

  // A dock pit: a rectangular recess in front of a dock leveller, pit_depth deep (0 leaves it
  // out), its outline as fractions of the hall length (x) and width (y). Its sides fall over
  // pit_side_run metres horizontally: 0.01 is practically vertical (the floor stays a height
  // field), 0.5 a sloped side. The pit's bottom is floor, its sides are labelled ramp.
  double pit_depth = 0;
  double pit_x0 = 0.70;
  double pit_x1 = 0.76;
  double pit_y0 = 0.12;
  double pit_y1 = 0.18;
  double pit_side_run = 0.01;

  // Gaussian bumps and dips, |height| in [min, max], sigma in [min, max] (m).
  int bump_count = 30;
  double min_bump_height = 0.002;
  double max_bump_height = 0.006;
  double min_bump_sigma = 0.5;
  double max_bump_sigma = 2.0;

  // Construction joints crossing the hall: steps (one side higher by |offset| in [min, max])
  // and V-shaped cracks.
  int step_count = 3;
  double min_step = 0.002;
  double max_step = 0.005;
  int crack_count = 4;
  double crack_width = 0.006;
  double crack_depth = 0.003;

  // Grid pitch of the floor mesh (m). Feature edges get mesh lines of their own, so this only
  // bounds how well bumps are followed: at 0.25 m the mesh is within 0.2 mm of the function.
  double mesh_spacing = 0.25;

  // A perfectly level slab at z = 0, for tests that need exact expectations.
  static FloorOptions Flat();
  absl::Status Validate() const;
};

enum class Axis { kX, kY };

// The floor height function and its features. Height(x, y) is the ground truth; the floor mesh
// is built from it, not the other way round.
class FloorModel {
 public:
  struct Bump {
    Eigen::Vector2d center;
    double height;  // < 0: a dip
    double sigma;
  };
  // Along `axis`: x = at is a step (the floor beyond is higher by `offset`) or a crack.
  struct Joint {
    Axis axis;
    double at;
    double offset;  // steps: height change; cracks: depth (> 0)
  };
  struct Features {
    std::vector<double> x_knots, x_heights;  // tilted sections along x, linear between knots
    std::vector<double> y_knots, y_heights;  // the cross slope along y
    double ramp_start = 0, ramp_end = 0, ramp_rise = 0;
    double gutter_center = 0, gutter_width = 0, gutter_depth = 0;
    Eigen::AlignedBox2d pit;  // empty when there is no pit
    double pit_depth = 0, pit_side_run = 0;
    std::vector<Bump> bumps;
    std::vector<Joint> steps;
    std::vector<Joint> cracks;
    double crack_width = 0;
  };

  // Features are drawn inside a hall of `length` x `width` whose floor mesh spans `extent`.
  FloorModel(const FloorOptions& options, double length, double width,
             const Eigen::AlignedBox2d& extent, uint64_t seed);

  double Height(double x, double y) const {
    const double h = HeightX(x) + HeightY(y) + Bumps(x, y);
    return features_.pit_depth > 0 ? h + Pit(x, y) : h;
  }
  // The parts of Height that vary along one axis only, the bumps and the pit; rasters add them
  // up per row and column instead of evaluating every cell from scratch.
  double HeightX(double x) const;
  double HeightY(double y) const;
  double Bumps(double x, double y) const;
  double Pit(double x, double y) const;
  // Adds the bumps (the pit) to row[j], the cell at (x0 + j * dx, y).
  void AddBumpsAlongRow(double y, double x0, double dx, absl::Span<double> row) const;
  void AddPitAlongRow(double y, double x0, double dx, absl::Span<double> row) const;
  bool OnRamp(double x) const {
    return features_.ramp_rise > 0 && x > features_.ramp_start && x < features_.ramp_end;
  }
  // Strictly on one of the pit's sides, between its rim and its bottom.
  bool OnPitSide(double x, double y) const;
  // Whether the surface folds along a north-west to south-east line at (x, y), as it does in the
  // pit's south-east and north-west corners: the mesh splits such cells along that diagonal,
  // so the corners stay exact.
  bool FoldsNorthWestToSouthEast(double x, double y) const;

  // Coordinates along `axis` where the height has a kink or a fast change: the floor mesh puts a
  // grid line on each so joints stay sharp and sections stay exactly planar.
  std::vector<double> Breaks(Axis axis) const;
  // Intervals along `axis` where the mesh takes no grid lines but the breaks: across the pit's
  // sides, so each corner is one square whose diagonal is the fold.
  std::vector<std::pair<double, double>> Bands(Axis axis) const;
  const Features& features() const { return features_; }

 private:
  Features features_;
};

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_FLOOR_MODEL_H_
