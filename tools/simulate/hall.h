#ifndef SCANFORGE_TOOLS_SIMULATE_HALL_H_
#define SCANFORGE_TOOLS_SIMULATE_HALL_H_

#include "tools/simulate/footprint.h"
#include "tools/simulate/scene_builder.h"

namespace scanforge::simulate {

// The building shell. The south (y = 0) and west (x = 0) walls are straight; the east and north
// walls are skewed and the north-east corner is cut, because floor-plan extraction must not
// assume orthogonal walls (thesis §4).
struct HallOptions {
  double length = 60.0;    // along x, m
  double width = 40.0;     // along y, m
  double height = 10.0;    // eaves height above the datum (floor at the south-west corner)
  double roof_rise = 0.6;  // gable ridge along mid-width, above the eaves: ceilings are not flat
  double wall_thickness = 0.3;
  double east_wall_skew_deg = 3.0;    // east wall turned off the y axis
  double north_wall_skew_deg = -1.5;  // north wall turned off the x axis
  double corner_chamfer = 4.0;        // north-east corner cut back this far along both walls
  // Structural columns on a grid (spacing 0: none), left out where something else stands.
  double column_spacing_x = 12.0;
  double column_spacing_y = 10.0;
  double column_size = 0.4;
};

// The interior outline, counter-clockwise. Convex for any sensible skew and chamfer; the
// generator checks.
Polygon HallPolygon(const HallOptions& options);
// Ceiling height over the line y (the gable runs along x).
double CeilingHeight(const HallOptions& options, double y);

// Walls (outside the interior outline, reaching below the floor and above the roof so there are
// no gaps) and the ceiling.
void AddShell(const HallOptions& options, SceneBuilder* scene);
// Columns on the grid where they fit; call after the fixtures they must keep clear of.
void AddColumns(const HallOptions& options, SceneBuilder* scene);

}  // namespace scanforge::simulate

#endif  // SCANFORGE_TOOLS_SIMULATE_HALL_H_
