#include "services/collision/pose_checker.h"

#include <limits>

namespace scanforge {

template <typename Visit>
void PoseChecker::ForEachNear(const VehiclePose& pose, const OrientedBox& box, double margin,
                              Visit&& visit) const {
  const Eigen::Matrix3d& r = pose.rotation;
  const Eigen::Vector3d centre = r * box.center + pose.position;
  // The world box around the rotated box: |R·axes| · half on each world axis.
  const Eigen::Vector3d reach =
      (r * box.axes).cwiseAbs() * box.half + Eigen::Vector3d::Constant(margin + kBoundaryTolerance);
  const Eigen::Matrix3d to_vehicle = r.transpose();
  index_.ForEachInBox(centre - reach, centre + reach, [&](const Eigen::Vector3d& p) {
    return visit(p, Eigen::Vector3d(to_vehicle * (p - pose.position)));
  });
}

PoseResult PoseChecker::Check(const VehiclePose& pose, const SafetyZone* zone) const {
  PoseResult result;
  if (zone != nullptr) {
    ForEachNear(pose, zone->box(), 0, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& local) {
      if (!zone->Contains(local)) return true;
      result.events.push_back({.kind = CollisionEvent::Kind::kSafetyZone,
                               .index = static_cast<int>(zone - vehicle_.zones.data()),
                               .point = p});
      return false;
    });
  }

  // The OBB tree top down, one box query per node: an inner node whose box holds no point
  // prunes its subtree; a leaf's query stops at the first point its part's hull holds, keeping
  // the first its box holds otherwise. Each part's region is read once and most queries end at
  // their first point, where one query of the root's box read every point in it per pose.
  const ObbTree& tree = vehicle_.tree;
  const size_t parts = vehicle_.parts.size();
  std::vector<const Eigen::Vector3d*> in_hull(parts, nullptr), in_box(parts, nullptr);
  size_t hulls_hit = 0;
  // Sized for the deepest tree a vehicle gets (the balance check bounds it).
  std::vector<int> stack;
  stack.reserve(64);
  stack.push_back(tree.root);
  while (!stack.empty()) {
    const ObbTree::Node& node = tree.nodes[stack.back()];
    stack.pop_back();
    if (node.part < 0) {
      bool any = false;
      ForEachNear(pose, node.box, 0, [&](const Eigen::Vector3d&, const Eigen::Vector3d& local) {
        any = node.box.Contains(local);
        return !any;
      });
      if (any) {
        stack.push_back(node.left);
        stack.push_back(node.right);
      }
      continue;
    }
    const VehiclePart& part = vehicle_.parts[node.part];
    ForEachNear(pose, node.box, 0, [&](const Eigen::Vector3d& p, const Eigen::Vector3d& local) {
      if (!node.box.Contains(local)) return true;
      if (part.hull.Contains(local)) {
        in_hull[node.part] = &p;
        ++hulls_hit;
        return false;
      }
      if (in_box[node.part] == nullptr) in_box[node.part] = &p;
      return true;
    });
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
  ForEachNear(pose, root, options_.clearance_cap,
              [&](const Eigen::Vector3d&, const Eigen::Vector3d& local) {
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
