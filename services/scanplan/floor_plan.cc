#include "services/scanplan/floor_plan.h"

namespace scanforge {

bool InsidePolygon(const Polygon2d& polygon, const Eigen::Vector2d& p) {
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d& u = polygon[i];
    const Eigen::Vector2d& v = polygon[j];
    if ((u.y() > p.y()) != (v.y() > p.y()) &&
        p.x() < u.x() + (p.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y())) {
      inside = !inside;
    }
  }
  return inside;
}

}  // namespace scanforge
