#ifndef SCANFORGE_SERVICES_FLOORPLAN_POLYLINE_H_
#define SCANFORGE_SERVICES_FLOORPLAN_POLYLINE_H_

#include <vector>

#include "Eigen/Core"

namespace scanforge {

// A floor plan's polyline in world metres (x, y). A closed one returns from its last vertex to
// its first; that vertex is not repeated.
struct Polyline {
  std::vector<Eigen::Vector2d> points;
  bool closed = true;
};

// Douglas–Peucker: the fewest vertices of `line` such that no vertex dropped lies farther than
// `tolerance` from the simplified polyline, so no corner sharper than that is lost. A closed
// polyline is split at its first vertex and the vertex farthest from it.
Polyline SimplifyPolyline(const Polyline& line, double tolerance);

// The largest distance from a vertex of `dense` to the polyline `coarse`.
double MaxDeviation(const Polyline& dense, const Polyline& coarse);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_POLYLINE_H_
