#ifndef SCANFORGE_SERVICES_COLLISION_OBB_TREE_H_
#define SCANFORGE_SERVICES_COLLISION_OBB_TREE_H_

#include <vector>

#include "services/collision/oriented_box.h"

namespace scanforge {

// The vehicle's bounding-box hierarchy (thesis §5.2.1): leaves are the parts' boxes, each inner
// node's box encloses the boxes below it, grown by twice the boundary tolerance, so a point that
// a part's box holds (within the tolerance) is held by every box above it.
struct ObbTree {
  struct Node {
    OrientedBox box;
    int part = -1;  // a leaf's part; -1 for inner nodes
    int left = -1, right = -1;
  };
  std::vector<Node> nodes;  // the root is the last
  int root = -1;
  int depth = 0;  // leaves-only tree: 1
  // The agglomerative tree (5.1) was deeper than kMaxDepthFactor * ceil(log2 parts) + 1 and was
  // replaced by a median split of the same leaves.
  bool rebuilt_balanced = false;
};

// A tree is adequate (thesis: "the result must be checked") while its depth is within this factor
// of a balanced tree's.
inline constexpr int kMaxDepthFactor = 2;

// Builds the tree bottom-up, merging the two nodes with the closest box centres (5.1), then
// checks its balance; an unbalanced one is rebuilt top down by median splits along the widest
// spread of the centres.
ObbTree BuildObbTree(const std::vector<OrientedBox>& part_boxes);

// The box enclosing both boxes (fitted to their corners), grown by 2 * kBoundaryTolerance.
OrientedBox EnclosingBox(const OrientedBox& a, const OrientedBox& b);

}  // namespace scanforge

#endif  // SCANFORGE_SERVICES_COLLISION_OBB_TREE_H_
