#include "services/collision/pose_checker.h"

#include <cmath>
#include <limits>

#include "absl/container/inlined_vector.h"
#include "services/collision/convex_cells.h"

namespace scanforge {
namespace {

using Planes = absl::InlinedVector<HullPlane, 24>;

// Planes of the vehicle frame in the world at `pose`: n·p <= d becomes (R·n)·q <= d + (R·n)·t
// for q = R·p + t.
Planes ToWorld(absl::Span<const HullPlane> local, const VehiclePose& pose) {
  Planes world;
  for (const HullPlane& plane : local) {
    const Eigen::Vector3d normal = pose.rotation * plane.normal;
    world.push_back({normal, plane.offset + normal.dot(pose.position)});
  }
  return world;
}

// The world-axis box around `box` (vehicle frame) at `pose`, grown by `margin`.
void WorldAabb(const VehiclePose& pose, const OrientedBox& box, double margin, Eigen::Vector3d* lo,
               Eigen::Vector3d* hi) {
  const Eigen::Matrix3d& r = pose.rotation;
  const Eigen::Vector3d centre = r * box.center + pose.position;
  // |R·axes| · half on each world axis.
  const Eigen::Vector3d reach =
      (r * box.axes).cwiseAbs() * box.half + Eigen::Vector3d::Constant(margin);
  *lo = centre - reach;
  *hi = centre + reach;
}

// The cells of the world-axis box around `box` at `pose` grown by `margin` (and the tolerance):
// every cell that can hold a point near it.
bool CellsAround(const CorridorIndex& index, const VehiclePose& pose, const OrientedBox& box,
                 double margin, CorridorIndex::CellBox* cells) {
  Eigen::Vector3d lo, hi;
  WorldAabb(pose, box, margin + kBoundaryTolerance, &lo, &hi);
  return index.CellsOf(lo, hi, cells);
}

// The first point of a cell that `region` (inside `box` at `pose`) holds wholly; null when
// there is none. Only the cells wholly within the box's world-axis box can be wholly inside it:
// the rows and layers it only cuts are not asked.
const Eigen::Vector3d* FirstInInsideCell(const CorridorIndex& index, const ConvexCells& region,
                                         const VehiclePose& pose, const OrientedBox& box) {
  Eigen::Vector3d lo, hi;
  WorldAabb(pose, box, 0, &lo, &hi);
  CorridorIndex::CellBox cells;
  if (!index.CellsWithin(lo, hi, &cells)) return nullptr;
  const Eigen::Vector3d* found = nullptr;
  // Empty rows cost no planes.
  index.ForEachOccupiedRow(cells, [&](int y, int z) {
    const ConvexCells::Cells inside = region.Inside(y, z, cells.lo.x(), cells.hi.x());
    if (inside.empty()) return true;
    const CorridorIndex::Run run = index.RowRun(y, z, inside.first, inside.last);
    if (!run.empty()) found = &index.points()[run.begin];
    return found == nullptr;
  });
  return found;
}

// A world point in the vehicle frame: the one transform every exact test starts from.
Eigen::Vector3d ToVehicle(const VehiclePose& pose, const Eigen::Vector3d& p) {
  return pose.rotation.transpose() * (p - pose.position);
}

// A box of the vehicle frame at a pose, for rejecting world points in one product,
// (R·axes)ᵀ · (p − (R·centre + t)), where the exact test (OrientedBox::Contains on ToVehicle)
// takes two. It rounds differently, so it rejects only points beyond the tolerance by a margin
// far above rounding; the exact test decides the rest.
class WorldBox {
 public:
  WorldBox(const OrientedBox& box, const VehiclePose& pose)
      : to_box_((pose.rotation * box.axes).transpose()),
        centre_(pose.rotation * box.center + pose.position),
        reach_(box.half.array() + kBoundaryTolerance + kRejectMargin) {}
  bool MayHold(const Eigen::Vector3d& p) const {
    return ((to_box_ * (p - centre_)).cwiseAbs() - reach_).maxCoeff() <= 0;
  }

 private:
  static constexpr double kRejectMargin = 1e-9;
  Eigen::Matrix3d to_box_;
  Eigen::Vector3d centre_;
  Eigen::Vector3d reach_;
};

// Planes equal to within this (unit normals, metres) are one face's triangles: dropping the
// repeats moves the region by far less than kBoundaryTolerance.
constexpr double kSamePlane = 1e-12;

std::vector<HullPlane> DistinctPlanes(const std::vector<HullPlane>& planes) {
  std::vector<HullPlane> distinct;
  for (const HullPlane& plane : planes) {
    bool repeat = false;
    for (const HullPlane& kept : distinct) {
      repeat = repeat || ((kept.normal - plane.normal).lpNorm<Eigen::Infinity>() <= kSamePlane &&
                          std::abs(kept.offset - plane.offset) <= kSamePlane);
    }
    if (!repeat) distinct.push_back(plane);
  }
  return distinct;
}

}  // namespace

PoseChecker::PoseChecker(const Vehicle& vehicle, const CorridorIndex& index,
                         PoseCheckOptions options)
    : vehicle_(vehicle), index_(index), options_(options) {
  for (const VehiclePart& part : vehicle_.parts) {
    hull_planes_.push_back(DistinctPlanes(part.hull.planes));
  }
}

template <typename Visit>
void PoseChecker::ForEachNear(const CorridorIndex::CellBox& cells, const ConvexCells& region,
                              const double* slack, Visit&& visit) const {
  const std::vector<Eigen::Vector3d>& points = index_.points();
  index_.ForEachOccupiedRow(cells, [&](int y, int z) {
    const ConvexCells::Near near =
        region.Touching(y, z, cells.lo.x(), cells.hi.x(), *slack + kBoundaryTolerance);
    if (near.cells.empty()) return true;
    const CorridorIndex::Run run = index_.RowRun(y, z, near.cells.first, near.cells.last);
    for (uint32_t i = run.begin; i < run.end; ++i) {
      // Six comparisons put by most of the points of a wall beside a face.
      if ((points[i].array() < near.lo.array()).any() ||
          (points[i].array() > near.hi.array()).any()) {
        continue;
      }
      if (!visit(points[i])) return false;
    }
    return true;
  });
}

const Eigen::Vector3d* PoseChecker::FirstInBox(const VehiclePose& pose,
                                               const OrientedBox& box) const {
  CorridorIndex::CellBox cells;
  if (!CellsAround(index_, pose, box, 0, &cells)) return nullptr;
  // A point in a cell the box holds wholly is in it without testing the point.
  const ConvexCells region(index_, ToWorld(BoxPlanes(box), pose));
  if (const Eigen::Vector3d* p = FirstInInsideCell(index_, region, pose, box)) return p;
  const Eigen::Vector3d* found = nullptr;
  const double slack = 0;
  const WorldBox world_box(box, pose);
  ForEachNear(cells, region, &slack, [&](const Eigen::Vector3d& p) {
    if (world_box.MayHold(p) && box.Contains(ToVehicle(pose, p))) found = &p;
    return found == nullptr;
  });
  return found;
}

void PoseChecker::CheckPart(const VehiclePose& pose, int part, const Eigen::Vector3d** in_hull,
                            const Eigen::Vector3d** in_box) const {
  const VehiclePart& vehicle_part = vehicle_.parts[part];
  CorridorIndex::CellBox cells;
  if (!CellsAround(index_, pose, vehicle_part.box, 0, &cells)) return;
  // A cell wholly inside the hull is inside the box too (the box is fitted to the hull's
  // vertices; rounding there is far below kBoundaryTolerance): a kPart hit as it stands.
  const ConvexCells hull(index_, ToWorld(hull_planes_[part], pose));
  if (const Eigen::Vector3d* p = FirstInInsideCell(index_, hull, pose, vehicle_part.box)) {
    *in_hull = p;
    return;
  }
  const ConvexCells box(index_, ToWorld(BoxPlanes(vehicle_part.box), pose));
  const double slack = 0;
  const WorldBox world_box(vehicle_part.box, pose);
  ForEachNear(cells, box, &slack, [&](const Eigen::Vector3d& p) {
    if (!world_box.MayHold(p)) return true;
    const Eigen::Vector3d local = ToVehicle(pose, p);
    if (!vehicle_part.box.Contains(local)) return true;
    if (vehicle_part.hull.Contains(local)) {
      *in_hull = &p;
      return false;
    }
    if (*in_box == nullptr) *in_box = &p;
    return true;
  });
}

PoseResult PoseChecker::Check(const VehiclePose& pose, const SafetyZone* zone) const {
  PoseResult result;
  if (zone != nullptr) {
    CorridorIndex::CellBox cells;
    const double slack = 0;
    if (CellsAround(index_, pose, zone->box(), 0, &cells)) {
      ForEachNear(
          cells, ConvexCells(index_, ToWorld(BoxPlanes(zone->box()), pose)), &slack,
          [&](const Eigen::Vector3d& p) {
            if (!zone->Contains(ToVehicle(pose, p))) return true;
            result.events.push_back({.kind = CollisionEvent::Kind::kSafetyZone,
                                     .index = static_cast<int>(zone - vehicle_.zones.data()),
                                     .point = p});
            return false;
          });
    }
  }

  // The OBB tree top down, one query per node: an inner node whose box holds no point prunes
  // its subtree; a leaf's query stops at the first point its part's hull holds, keeping the
  // first its box holds otherwise.
  const ObbTree& tree = vehicle_.tree;
  const size_t parts = vehicle_.parts.size();
  absl::InlinedVector<const Eigen::Vector3d*, 16> in_hull(parts, nullptr), in_box(parts, nullptr);
  size_t hulls_hit = 0;
  // Sized for the deepest tree a vehicle gets (the balance check bounds it).
  absl::InlinedVector<int, 64> stack = {tree.root};
  while (!stack.empty()) {
    const ObbTree::Node& node = tree.nodes[stack.back()];
    stack.pop_back();
    if (node.part < 0) {
      if (FirstInBox(pose, node.box) != nullptr) {
        stack.push_back(node.left);
        stack.push_back(node.right);
      }
      continue;
    }
    CheckPart(pose, node.part, &in_hull[node.part], &in_box[node.part]);
    hulls_hit += in_hull[node.part] != nullptr;
  }
  for (size_t part = 0; part < parts; ++part) {
    if (in_hull[part] != nullptr) {
      result.events.push_back({.kind = CollisionEvent::Kind::kPart,
                               .index = static_cast<int>(part),
                               .point = *in_hull[part]});
    } else if (in_box[part] != nullptr) {
      result.events.push_back({.kind = CollisionEvent::Kind::kPartObb,
                               .index = static_cast<int>(part),
                               .point = *in_box[part]});
    }
  }
  if (options_.clearance) {
    result.clearance = hulls_hit > 0 ? std::optional<double>(0.0) : Clearance(pose);
  }
  return result;
}

std::optional<double> PoseChecker::Clearance(const VehiclePose& pose) const {
  const ObbTree& tree = vehicle_.tree;
  const OrientedBox& root = tree.nodes[tree.root].box;
  double best = options_.clearance_cap;
  CorridorIndex::CellBox cells;
  if (!CellsAround(index_, pose, root, best, &cells)) return std::nullopt;
  // Rows are cut to the root box grown by the best distance so far: a point farther from the
  // box than that is farther from every hull in it.
  ForEachNear(cells, ConvexCells(index_, ToWorld(BoxPlanes(root), pose)), &best,
              [&](const Eigen::Vector3d& p) {
                const Eigen::Vector3d local = ToVehicle(pose, p);
                // Boxes hold their hulls: their distances bound the hulls' from below.
                if (root.Distance(local) >= best) return true;
                for (const VehiclePart& part : vehicle_.parts) {
                  if (part.box.Distance(local) >= best) continue;
                  best = std::min(best, part.hull.Distance(local));
                }
                return true;
              });
  if (best >= options_.clearance_cap) return std::nullopt;
  return best;
}

}  // namespace scanforge
