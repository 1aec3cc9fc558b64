#include "services/collision/convex_hull.h"

#include <cstdio>
#include <limits>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"

extern "C" {
#include "libqhull_r/qhull_ra.h"
}

namespace scanforge {
namespace {

// Hulls whose volume is below this (m³) are flat for any vehicle part.
constexpr double kMinVolume = 1e-12;

// The distance from p to triangle (a, b, c): the closest point by its Voronoi region (vertex,
// edge or face), as in Ericson, Real-Time Collision Detection §5.1.5.
double PointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  }
  const double denom = 1.0 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

}  // namespace

double ConvexHull::PlaneDistance(const Eigen::Vector3d& p) const {
  double worst = -std::numeric_limits<double>::infinity();
  for (const HullPlane& plane : planes) worst = std::max(worst, plane.normal.dot(p) - plane.offset);
  return worst;
}

double ConvexHull::Distance(const Eigen::Vector3d& p) const {
  if (PlaneDistance(p) <= 0) return 0;
  // Outside, the closest point lies on a face p sees.
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < triangles.size(); ++i) {
    if (planes[i].normal.dot(p) - planes[i].offset <= 0) continue;
    const std::array<int, 3>& t = triangles[i];
    best = std::min(best, PointTriangleDistance(p, vertices[t[0]], vertices[t[1]], vertices[t[2]]));
  }
  return best;
}

absl::StatusOr<ConvexHull> BuildConvexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    return absl::FailedPreconditionError(
        absl::StrCat(points.size(), " vertices span no volume (a part needs at least 4)"));
  }
  std::vector<coordT> coords;
  coords.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});

  // Qhull reports to a FILE; keep its message for the error.
  char* message = nullptr;
  size_t message_size = 0;
  FILE* errors = open_memstream(&message, &message_size);
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, errors);
  char command[] = "qhull Qt FA";
  const int exit_code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False,
                                     command, nullptr, errors);
  ConvexHull hull;
  if (exit_code == 0) {
    absl::flat_hash_map<int, int> vertex_of_point;  // Qhull point id -> our vertex index
    vertexT* vertex;
    FORALLvertices {
      vertex_of_point[qh_pointid(qh, vertex->point)] = static_cast<int>(hull.vertices.size());
      hull.vertices.emplace_back(vertex->point[0], vertex->point[1], vertex->point[2]);
    }
    facetT* facet;
    FORALLfacets {
      std::array<int, 3> triangle{};
      int k = 0;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) {
        if (k < 3) triangle[k] = vertex_of_point[qh_pointid(qh, vertex->point)];
        ++k;
      }
      hull.triangles.push_back(triangle);
      hull.planes.push_back(
          {Eigen::Vector3d(facet->normal[0], facet->normal[1], facet->normal[2]), -facet->offset});
    }
    hull.volume = qh->totvol;
  }
  qh_freeqhull(qh, !qh_ALL);
  int long_count = 0, long_bytes = 0;
  qh_memfreeshort(qh, &long_count, &long_bytes);
  std::fclose(errors);
  const std::string qhull_message(message == nullptr ? "" : message);
  std::free(message);
  if (exit_code != 0 || hull.volume < kMinVolume) {
    const std::string first_line = qhull_message.substr(0, qhull_message.find('\n'));
    return absl::FailedPreconditionError(
        absl::StrCat("its ", points.size(), " vertices span no volume",
                     first_line.empty()
                         ? ""
                         : absl::StrCat(" (Qhull: ", absl::StripAsciiWhitespace(first_line), ")")));
  }
  return hull;
}

}  // namespace scanforge
