#include "services/ground/virtual_points.h"

#include <cmath>

#include "gtest/gtest.h"
#include "services/ground/virtual_point_filter.h"

namespace scanforge {
namespace {

constexpr double kBin = 0.005;

int32_t BinOf(double z) { return static_cast<int32_t>(std::floor(z / kBin)); }

// A scan at (x, y) whose near-station returns form `peaks` (height, count, spread in bins) in
// elevation degree `degree`.
v1::ScanRecord Scan(uint32_t index, double x, double y,
                    std::vector<std::tuple<double, uint64_t, int>> peaks, int degree = -60) {
  v1::ScanRecord scan;
  scan.set_index(index);
  scan.set_name("s" + std::to_string(index));
  scan.mutable_origin()->set_x(x);
  scan.mutable_origin()->set_y(y);
  scan.mutable_origin()->set_z(1.5);
  scan.mutable_near_heights()->set_bin_size(kBin);
  std::map<int32_t, uint64_t> bins;
  for (const auto& [height, count, spread] : peaks) {
    for (int k = -spread; k <= spread; ++k) bins[BinOf(height) + k] += count / (1 + std::abs(k));
  }
  auto* band = scan.mutable_near_heights()->add_bands();
  band->set_elevation_deg(degree);
  for (const auto& [bin, count] : bins) {
    band->add_bins(bin);
    band->add_counts(count);
  }
  return scan;
}

TEST(VirtualPointTest, WeightedHeightOfThePeak) {
  absl::StatusOr<VirtualPoint> p = ExtractVirtualPoint(Scan(0, 3, 4, {{0.1025, 1000, 2}}), {});
  ASSERT_TRUE(p.ok()) << p.status();
  EXPECT_NEAR(p->point.z(), 0.1025, 0.5 * kBin);
  EXPECT_EQ(p->point.x(), 3);
  EXPECT_EQ(p->point.y(), 4);
  EXPECT_EQ(p->peak_width, 5);
  EXPECT_EQ(p->peak_count, 1000u);
}

TEST(VirtualPointTest, NearbySecondaryPeakJoinsAFarOneDoesNot) {
  // Floor in bin 0 (1000 returns); a pallet edge in bin 2 joins across the empty bin 1; a box
  // 10 cm up stays out.
  VirtualPointOptions options;
  absl::StatusOr<VirtualPoint> near =
      ExtractVirtualPoint(Scan(0, 0, 0, {{0.0026, 1000, 0}, {0.0126, 600, 0}}), options);
  ASSERT_TRUE(near.ok());
  EXPECT_EQ(near->peak_width, 3);
  EXPECT_NEAR(near->point.z(), (1000 * 0.0025 + 600 * 0.0125) / 1600, 1e-9);
  absl::StatusOr<VirtualPoint> far =
      ExtractVirtualPoint(Scan(0, 0, 0, {{0.0026, 1000, 0}, {0.1026, 600, 0}}), options);
  ASSERT_TRUE(far.ok());
  EXPECT_EQ(far->peak_width, 1);
  EXPECT_NEAR(far->point.z(), 0.0025, 1e-9);
}

TEST(VirtualPointTest, AutoBandStartsAtTheBlindCone) {
  v1::ScanRecord scan = Scan(0, 0, 0, {{0.0, 1000, 1}}, -58);
  // Returns 20 degrees further up (a rack) must not count.
  auto* higher = scan.mutable_near_heights()->add_bands();
  higher->set_elevation_deg(-38);
  higher->add_bins(BinOf(2.0));
  higher->add_counts(100000);
  absl::StatusOr<VirtualPoint> p = ExtractVirtualPoint(scan, {});
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p->point.z(), 0.0, kBin);
  // The band's outer ring, at -58° + 10°, lies 1.5 m / tan 48° from the station.
  EXPECT_NEAR(p->ring_radius, (1.5 - p->point.z()) / std::tan(48 * M_PI / 180), 1e-9);
  VirtualPointOptions wide;
  wide.band_width_deg = 30;
  EXPECT_NEAR(ExtractVirtualPoint(scan, wide)->point.z(), 2.0, kBin);
}

TEST(VirtualPointTest, ClearErrorsNameTheScan) {
  v1::ScanRecord no_origin = Scan(7, 0, 0, {{0.0, 10, 0}});
  no_origin.clear_origin();
  absl::Status status = ExtractVirtualPoint(no_origin, {}).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kNotFound);
  EXPECT_NE(status.message().find("scan 7"), absl::string_view::npos);

  std::vector<std::tuple<double, uint64_t, int>> noise;
  for (int i = 0; i < 40; ++i) noise.push_back({i * 0.05, 100, 0});
  EXPECT_EQ(ExtractVirtualPoint(Scan(8, 0, 0, noise), {}).status().code(),
            absl::StatusCode::kFailedPrecondition);
  v1::ScanRecord empty = Scan(9, 0, 0, {});
  EXPECT_EQ(ExtractVirtualPoint(empty, {}).status().code(), absl::StatusCode::kNotFound);
}

TEST(VirtualPointTest, AccuracyFollowsPeakHeightAndWidth) {
  std::vector<VirtualPoint> points(2);
  points[0].peak_count = 1000;
  points[0].peak_width = 2;
  points[1].peak_count = 500;
  points[1].peak_width = 4;
  ScoreVirtualPoints(points);
  EXPECT_DOUBLE_EQ(points[0].accuracy, 1.0);
  EXPECT_DOUBLE_EQ(points[1].accuracy, 0.5 * 0.5 + 0.5 * 0.5);
}

VirtualPoint At(uint32_t scan, double x, double y, double z, double accuracy = 1) {
  VirtualPoint p;
  p.scan = scan;
  p.point = Eigen::Vector3d(x, y, z);
  p.accuracy = accuracy;
  return p;
}

TEST(VirtualPointFilterTest, RemovesAStationOnAMezzanineAndKeepsTheSlopedFloor) {
  std::vector<VirtualPoint> points;
  // A 1 % slope along x: consistent with I_max = 2 %.
  for (int i = 0; i < 6; ++i) points.push_back(At(i, 10.0 * i, 5.0 * (i % 2), 0.01 * 10.0 * i));
  points.push_back(At(6, 25, 2.5, 3.0));  // on the mezzanine
  VirtualPointSelection selection = FilterVirtualPoints(points, {});
  ASSERT_EQ(selection.removed.size(), 1u);
  EXPECT_EQ(selection.removed[0].point.scan, 6u);
  EXPECT_NE(selection.removed[0].reason.find("I_max"), std::string::npos);
  EXPECT_EQ(selection.inliers.size(), 6u);
}

TEST(VirtualPointFilterTest, KeepsTheBestScanOfAStationAndDropsResidualPairs) {
  VirtualPointSelection same = FilterVirtualPoints(
      {At(0, 0, 0, 0, 0.6), At(1, 0.01, 0, 0.002, 0.9), At(2, 10, 0, 0.001, 0.8)}, {});
  ASSERT_EQ(same.removed.size(), 1u);
  EXPECT_EQ(same.removed[0].point.scan, 0u);
  EXPECT_EQ(same.inliers.size(), 2u);

  // Two stations that disagree and nobody to arbitrate: both go, in the single final pass.
  VirtualPointSelection pair = FilterVirtualPoints({At(0, 0, 0, 0), At(1, 10, 0, 0.5)}, {});
  EXPECT_TRUE(pair.inliers.empty());
  EXPECT_EQ(pair.removed.size(), 2u);
  EXPECT_DOUBLE_EQ(VirtualPointSlope(At(0, 0, 0, 0), At(1, 3, 4, 0.1)), 0.02);
}

}  // namespace
}  // namespace scanforge
