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
// The same, as the indices of the vertices of `line` it keeps, in order.
std::vector<size_t> SimplifiedIndices(const Polyline& line, double tolerance);

// Restores the corners that (4.3) cuts: a vertex there snaps to the nearest point, which lies on
// one of the two walls, not where they meet, so the corner becomes a short chamfer. Two edges of
// the line's `tolerance` simplification at least `min_edge` long, next to each other or across a
// chamfer of shorter edges no longer than `max_move` in all, that turn by 30° or more meet at
// the crossing of the lines fitted to their vertices (those farther than `exclude` from their
// ends), if it lies within `max_move` of the first one's end: the vertices between the two fits
// give way to it.
Polyline SharpenCorners(const Polyline& line, double tolerance, double min_edge, double exclude,
                        double max_move);

// The largest distance from a vertex of `dense` to the polyline `coarse`.
double MaxDeviation(const Polyline& dense, const Polyline& coarse);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_FLOORPLAN_POLYLINE_H_
