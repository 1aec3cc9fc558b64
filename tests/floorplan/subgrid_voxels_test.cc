#include "services/floorplan/subgrid_voxels.h"

#include <climits>
#include <random>
#include <vector>

#include "gtest/gtest.h"

namespace scanforge {
namespace {

struct Segment {
  Eigen::Vector3f origin, end;
};

// Every voxel's two bits after tracing `segments` whole: skipping marked bricks (no seen plane)
// or stepping through every voxel (a seen plane that never saturates).
std::vector<int> Trace(const VoxelFrame& frame, int cols, int rows,
                       const std::vector<Segment>& segments, bool skip_marked) {
  SubgridVoxels voxels(frame, 3, 5, cols, rows);
  SeenPlane seen(voxels);
  for (const Segment& s : segments) {
    voxels.Trace(s.origin, s.end, INT_MAX, skip_marked ? nullptr : &seen);
  }
  std::vector<int> states;
  for (int lj = 0; lj < voxels.rows(); ++lj) {
    for (int li = 0; li < voxels.cols(); ++li) {
      for (int k = 0; k < voxels.levels(); ++k) {
        const uint32_t local = voxels.Local(li, lj, k);
        states.push_back(2 * voxels.full(local) + voxels.traversed(local));
      }
    }
  }
  return states;
}

// Traces `segments` both ways: how many voxels the stepped grid has traversed, and in how many
// the two grids differ.
struct Comparison {
  size_t voxels = 0, traversed = 0, differing = 0;
};
Comparison CompareSkippedWithStepped(const VoxelFrame& frame, int cols, int rows,
                                     const std::vector<Segment>& segments) {
  const std::vector<int> stepped = Trace(frame, cols, rows, segments, false);
  const std::vector<int> skipped = Trace(frame, cols, rows, segments, true);
  EXPECT_EQ(stepped.size(), skipped.size());
  Comparison c;
  c.voxels = stepped.size();
  for (size_t v = 0; v < stepped.size() && v < skipped.size(); ++v) {
    c.traversed += stepped[v] & 1;
    c.differing += stepped[v] != skipped[v];
  }
  return c;
}

// A sub-grid whose sides are no multiple of its bricks': rows of rays along x and along y fill
// two bands of bricks first, then rays from inside and outside the sub-grid, axis-parallel ones,
// and ones at 45 degrees through voxel corners (a voxel of 0.5 m: their crossings tie exactly at
// every step) run through those bricks into the unmarked voxels beyond.
TEST(SubgridVoxelsTest, SkippingMarkedBricksGivesTheGridOfTracingEveryVoxel) {
  const VoxelFrame frame{.size = 0.5, .nx = 48, .ny = 40, .nz = 21};
  std::mt19937 random(11);
  std::uniform_real_distribution<float> x(0, 24), y(0, 20), z(0, 10.5);
  std::uniform_int_distribution<int> corner_x(0, 48), corner_y(0, 40), corner_z(0, 21);
  std::uniform_int_distribution<int> length(-30, 30);
  std::vector<Segment> segments;
  for (int k = 8; k < 16; ++k) {
    for (int j = 13; j < 29; ++j) {  // the sub-grid's rows 8 to 23: two bricks
      segments.push_back({{0.1f, (j + 0.5f) * 0.5f, (k + 0.5f) * 0.5f},
                          {23.9f, (j + 0.5f) * 0.5f, (k + 0.5f) * 0.5f}});
    }
  }
  for (int k = 0; k < 8; ++k) {
    for (int i = 19; i < 27; ++i) {  // the sub-grid's columns 16 to 23: one brick
      segments.push_back({{(i + 0.5f) * 0.5f, 19.9f, (k + 0.5f) * 0.5f},
                          {(i + 0.5f) * 0.5f, 0.1f, (k + 0.5f) * 0.5f}});
    }
  }
  const Eigen::Vector3f station(11.3f, 9.1f, 1.7f);
  for (int i = 0; i < 400; ++i) {
    segments.push_back({{x(random), y(random), z(random)}, {x(random), y(random), z(random)}});
    const Eigen::Vector3f a(corner_x(random) * 0.5f, corner_y(random) * 0.5f,
                            corner_z(random) * 0.5f);
    Eigen::Vector3f along = a;
    along[i % 3] = corner_x(random) * 0.5f;
    segments.push_back({a, along});
    // Two axes at the same slope, the third at any.
    const int n = length(random), m = length(random), sign = i % 2 == 0 ? 1 : -1;
    const Eigen::Vector3f diagonal = i % 3 == 0   ? Eigen::Vector3f(n, sign * n, m)
                                     : i % 3 == 1 ? Eigen::Vector3f(n, m, sign * n)
                                                  : Eigen::Vector3f(m, n, sign * n);
    segments.push_back({a, a + diagonal * 0.5f});
    segments.push_back({station, {x(random), y(random), z(random)}});
  }
  const Comparison c = CompareSkippedWithStepped(frame, 37, 29, segments);
  EXPECT_EQ(c.differing, 0u);
  EXPECT_GT(c.traversed, c.voxels / 4);
  EXPECT_LT(c.traversed, c.voxels * 9 / 10);  // voxels beyond the marked bricks stay U
}

// The same with a whole cube of 4 × 4 × 4 bricks marked first (rows of rays along x), which the
// rays after it cross as one.
TEST(SubgridVoxelsTest, SkippingMarkedCubesOfBricksGivesTheGridOfTracingEveryVoxel) {
  const VoxelFrame frame{.size = 0.5, .nx = 76, .ny = 48, .nz = 21};
  std::vector<Segment> segments;
  for (int j = 5; j < 37; ++j) {  // the sub-grid's rows 0 to 31, columns 0 to 32
    for (int k = 0; k < frame.nz; ++k) {
      segments.push_back({Eigen::Vector3f(35.5f, j + 0.5f, k + 0.5f) * 0.5f,
                          Eigen::Vector3f(1.5f, j + 0.5f, k + 0.5f) * 0.5f});
    }
  }
  std::mt19937 random(5);
  std::uniform_real_distribution<float> x(0, 38), y(0, 24), z(0, 10.5);
  for (int i = 0; i < 300; ++i) {
    segments.push_back({{x(random), y(random), z(random)}, {x(random), y(random), z(random)}});
  }
  const Comparison c = CompareSkippedWithStepped(frame, 70, 40, segments);
  EXPECT_EQ(c.differing, 0u);
  EXPECT_LT(c.traversed, c.voxels * 9 / 10);
}

}  // namespace
}  // namespace scanforge
