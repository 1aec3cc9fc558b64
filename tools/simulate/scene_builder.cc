#include "tools/simulate/scene_builder.h"

#include <algorithm>
#include <limits>

namespace scanforge::simulate {
namespace {

std::vector<Eigen::Vector2d> Samples(const Polygon& polygon) {
  std::vector<Eigen::Vector2d> samples = polygon;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : polygon) centre += p;
  samples.push_back(centre / static_cast<double>(polygon.size()));
  return samples;
}

}  // namespace

double SceneBuilder::FloorUnder(const Polygon& polygon) const {
  double z = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : Samples(polygon)) z = std::min(z, floor.Height(p.x(), p.y()));
  return z;
}

double SceneBuilder::FloorOver(const Polygon& polygon) const {
  double z = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : Samples(polygon)) z = std::max(z, floor.Height(p.x(), p.y()));
  return z;
}

bool SceneBuilder::InsideHall(const Polygon& polygon, double margin) const {
  return std::all_of(polygon.begin(), polygon.end(),
                     [&](const Eigen::Vector2d& p) { return InsetDepth(hall, p) >= margin; });
}

bool SceneBuilder::Fits(const Polygon& polygon, double z0, double z1, double margin,
                        double clearance) const {
  return InsideHall(polygon, margin) && PlanIsClear(footprints, polygon, z0, z1, clearance);
}

}  // namespace scanforge::simulate
