#include "services/collision/obb_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace scanforge {
namespace {

int Depth(const ObbTree& tree, int node) {
  const ObbTree::Node& n = tree.nodes[node];
  if (n.part >= 0) return 1;
  return 1 + std::max(Depth(tree, n.left), Depth(tree, n.right));
}

// The box enclosing the boxes of `parts`, fitted to all their corners and grown like EnclosingBox.
OrientedBox EnclosingLeaves(const std::vector<OrientedBox>& boxes, const std::vector<int>& parts) {
  std::vector<Eigen::Vector3d> corners;
  for (int part : parts) {
    for (const Eigen::Vector3d& c : boxes[part].Corners()) corners.push_back(c);
  }
  OrientedBox box = FitOrientedBox(corners);
  box.half.array() += 2 * kBoundaryTolerance;
  return box;
}

int BuildMedianSplit(const std::vector<OrientedBox>& boxes, std::vector<int> parts, ObbTree& tree) {
  if (parts.size() == 1) {
    tree.nodes.push_back({.box = boxes[parts[0]], .part = parts[0]});
    return static_cast<int>(tree.nodes.size()) - 1;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int part : parts) {
    lo = lo.cwiseMin(boxes[part].center);
    hi = hi.cwiseMax(boxes[part].center);
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  const size_t half = parts.size() / 2;
  std::nth_element(parts.begin(), parts.begin() + half, parts.end(),
                   [&](int a, int b) { return boxes[a].center[axis] < boxes[b].center[axis]; });
  ObbTree::Node node{.box = EnclosingLeaves(boxes, parts)};
  node.left = BuildMedianSplit(boxes, std::vector<int>(parts.begin(), parts.begin() + half), tree);
  node.right = BuildMedianSplit(boxes, std::vector<int>(parts.begin() + half, parts.end()), tree);
  tree.nodes.push_back(node);
  return static_cast<int>(tree.nodes.size()) - 1;
}

}  // namespace

OrientedBox EnclosingBox(const OrientedBox& a, const OrientedBox& b) {
  std::vector<Eigen::Vector3d> corners;
  for (const Eigen::Vector3d& c : a.Corners()) corners.push_back(c);
  for (const Eigen::Vector3d& c : b.Corners()) corners.push_back(c);
  OrientedBox box = FitOrientedBox(corners);
  box.half.array() += 2 * kBoundaryTolerance;
  return box;
}

ObbTree BuildObbTree(const std::vector<OrientedBox>& part_boxes) {
  ObbTree tree;
  std::vector<int> open;  // nodes not merged yet
  for (size_t i = 0; i < part_boxes.size(); ++i) {
    tree.nodes.push_back({.box = part_boxes[i], .part = static_cast<int>(i)});
    open.push_back(static_cast<int>(i));
  }
  // O(n³) over at most a few hundred parts: built once per vehicle.
  while (open.size() > 1) {
    size_t best_i = 0, best_j = 1;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < open.size(); ++i) {
      for (size_t j = i + 1; j < open.size(); ++j) {
        const double d =
            (tree.nodes[open[i]].box.center - tree.nodes[open[j]].box.center).squaredNorm();
        if (d < best) {
          best = d;
          best_i = i;
          best_j = j;
        }
      }
    }
    const int a = open[best_i], b = open[best_j];
    tree.nodes.push_back(
        {.box = EnclosingBox(tree.nodes[a].box, tree.nodes[b].box), .left = a, .right = b});
    open.erase(open.begin() + static_cast<std::ptrdiff_t>(best_j));
    open[best_i] = static_cast<int>(tree.nodes.size()) - 1;
  }
  tree.root = open.empty() ? -1 : open[0];
  if (tree.root < 0) return tree;
  tree.depth = Depth(tree, tree.root);
  const int balanced_depth =
      static_cast<int>(std::ceil(std::log2(static_cast<double>(part_boxes.size())))) + 1;
  if (tree.depth > kMaxDepthFactor * (balanced_depth - 1) + 1) {
    ObbTree rebuilt;
    std::vector<int> parts(part_boxes.size());
    std::iota(parts.begin(), parts.end(), 0);
    rebuilt.root = BuildMedianSplit(part_boxes, parts, rebuilt);
    rebuilt.depth = Depth(rebuilt, rebuilt.root);
    rebuilt.rebuilt_balanced = true;
    return rebuilt;
  }
  return tree;
}

}  // namespace scanforge
