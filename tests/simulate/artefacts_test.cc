// Scanner artefacts and range noise, in a closed room where every ray's true range is known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "tests/simulate/collecting_sink.h"
#include "tools/simulate/scan_grid.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {
namespace {

constexpr double kLength = 12, kWidth = 9, kHeight = 4;

SurveyOptions RoomSurvey() {
  SurveyOptions options;
  options.scene = WarehouseOptions::EmptyRoom(kLength, kWidth, kHeight);
  options.scanner.step_mrad = 10;
  // Every ray returns: no grazing cut-off, no near limit.
  options.scanner.max_incidence_deg = 90;
  options.scanner.min_range = 0;
  options.stations.positions = {{kLength * 0.4, kWidth * 0.45}};
  return options;
}

struct Scanned {
  CollectingSink sink;
  std::optional<SurveyResult> survey;
  const CollectingSink::Scan& scan() const { return sink.scans[0]; }
  const Eigen::Vector3d& origin() const { return survey->stations[0].origin; }
};

void ScanRoom(const SurveyOptions& options, Scanned* out) {
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, out->sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_EQ(out->sink.scans.size(), 1u);
  out->survey.emplace(std::move(*survey));
}

// The distance from `origin` along the unit world direction `d` to the room's inside.
double RoomRange(const Eigen::Vector3d& origin, const Eigen::Vector3d& d) {
  const Eigen::Vector3d lo(0, 0, 0), hi(kLength, kWidth, kHeight);
  double t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] > 1e-12) t = std::min(t, (hi[k] - origin[k]) / d[k]);
    if (d[k] < -1e-12) t = std::min(t, (lo[k] - origin[k]) / d[k]);
  }
  return t;
}

// The world direction of grid cell (row, column), rows and columns past the edges included.
Eigen::Vector3d WorldDirection(const ScanGrid& grid, const Pose& pose, int64_t row,
                               int64_t column) {
  const double e = grid.Elevation(row), a = grid.Azimuth(column);
  return pose.rotation *
         Eigen::Vector3d(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
}

double Range(const PointBlock& p, size_t i) {
  return Eigen::Vector3d(p.x[i], p.y[i], p.z[i]).norm();
}

int64_t CountLabel(const CollectingSink::Scan& scan, Label label) {
  return std::count(scan.labels.begin(), scan.labels.end(), static_cast<uint8_t>(label));
}

// The room's surface a ray from `origin` along `d` meets: floor, ceiling or one of the walls
// (the four walls are one surface, kWall, as the room is built).
Label RoomLabel(const Eigen::Vector3d& origin, const Eigen::Vector3d& d) {
  const Eigen::Vector3d p = origin + RoomRange(origin, d) * d;
  if (p.z() < 1e-9) return Label::kFloor;
  if (p.z() > kHeight - 1e-9) return Label::kCeiling;
  return Label::kWall;
}

TEST(ArtefactsTest, MixedPixelsLieBetweenTheirSurfaceAndAnotherOne) {
  SurveyOptions options = RoomSurvey();
  options.scanner.mixed_pixel_fraction = 1;  // every edge ray
  Scanned scanned;
  ASSERT_NO_FATAL_FAILURE(ScanRoom(options, &scanned));
  const CollectingSink::Scan& scan = scanned.scan();
  const ScanGrid grid(options.scanner);
  const Eigen::Vector3d origin = scanned.origin();
  constexpr std::pair<int, int> kBeside[] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  const double mixed = static_cast<double>(CountLabel(scan, Label::kMixedPixel));

  // A ray blends with the one neighbour its footprint reaches into, drawn from the four: the
  // expected count is the share of each ray's neighbours on another surface.
  double expected = 0, variance = 0;
  int64_t off_surface = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const int64_t row = scan.points.row[i], column = scan.points.column[i];
    const Eigen::Vector3d d = WorldDirection(grid, scan.info.pose, row, column);
    const Label own_label = RoomLabel(origin, d);
    const double own = RoomRange(origin, d);
    int across = 0;
    double lo = own, hi = own;
    for (const auto& [dr, dc] : kBeside) {
      const Eigen::Vector3d b = WorldDirection(grid, scan.info.pose, row + dr, column + dc);
      across += RoomLabel(origin, b) != own_label;
      lo = std::min(lo, RoomRange(origin, b));
      hi = std::max(hi, RoomRange(origin, b));
    }
    const double p = across / 4.0;
    expected += p;
    variance += p * (1 - p);
    const auto label = static_cast<Label>(scan.labels[i]);
    if (label != Label::kMixedPixel) {
      ASSERT_EQ(label, own_label) << "point " << i;
      continue;
    }
    // Across one continuous surface a footprint returns that surface: no blend.
    ASSERT_GT(across, 0) << "mixed pixel " << i << " with every neighbour on its own surface";
    const double r = Range(scan.points, i);
    const double sigma = options.scanner.range_noise + options.scanner.range_noise_per_m * hi;
    ASSERT_GE(r, lo - 5 * sigma) << "point " << i;
    ASSERT_LE(r, hi + 5 * sigma) << "point " << i;
    off_surface += std::abs(r - own) > 5 * sigma;
  }
  ASSERT_GT(expected, 500);
  EXPECT_NEAR(mixed, expected, 5 * std::sqrt(variance));
  // Where a wall meets the floor or the ceiling, the blend leaves the surface.
  EXPECT_GT(static_cast<double>(off_surface), 0.3 * mixed);
}

TEST(ArtefactsTest, OutliersAreAtRandomRangesAlongTheirRay) {
  SurveyOptions options = RoomSurvey();
  options.scanner.outlier_fraction = 0.01;
  Scanned scanned;
  ASSERT_NO_FATAL_FAILURE(ScanRoom(options, &scanned));
  const CollectingSink::Scan& scan = scanned.scan();
  const ScanGrid grid(options.scanner);
  const double outliers = static_cast<double>(CountLabel(scan, Label::kOutlier));
  EXPECT_NEAR(outliers / static_cast<double>(grid.rays()), 0.01, 0.002);
  int64_t beyond_the_walls = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (static_cast<Label>(scan.labels[i]) != Label::kOutlier) continue;
    const Eigen::Vector3d p(scan.points.x[i], scan.points.y[i], scan.points.z[i]);
    ASSERT_LT((p.normalized() - grid.Direction(scan.points.row[i], scan.points.column[i])).norm(),
              1e-6);
    ASSERT_LE(p.norm(), options.scanner.max_range + 1e-3);
    const double wall =
        RoomRange(scanned.origin(),
                  WorldDirection(grid, scan.info.pose, scan.points.row[i], scan.points.column[i]));
    beyond_the_walls += p.norm() > wall + 0.01;
  }
  // Uniform up to 120 m in a room at most 15 m across: most are outside it.
  EXPECT_GT(static_cast<double>(beyond_the_walls), 0.7 * outliers);
}

TEST(ArtefactsTest, ArtefactsLeaveTheOtherPointsAsTheyWere) {
  Scanned clean_scan, noisy_scan;
  ASSERT_NO_FATAL_FAILURE(ScanRoom(RoomSurvey(), &clean_scan));
  SurveyOptions options = RoomSurvey();
  options.scanner.mixed_pixel_fraction = 0.05;
  options.scanner.outlier_fraction = 0.01;
  ASSERT_NO_FATAL_FAILURE(ScanRoom(options, &noisy_scan));
  const CollectingSink::Scan& clean = clean_scan.scan();
  const CollectingSink::Scan& noisy = noisy_scan.scan();
  std::map<std::pair<int32_t, int32_t>, size_t> clean_index;
  for (size_t i = 0; i < clean.points.size(); ++i) {
    clean_index[{clean.points.row[i], clean.points.column[i]}] = i;
  }
  int64_t untouched = 0;
  for (size_t i = 0; i < noisy.points.size(); ++i) {
    const auto label = static_cast<Label>(noisy.labels[i]);
    if (label == Label::kMixedPixel || label == Label::kOutlier) continue;
    const auto it = clean_index.find({noisy.points.row[i], noisy.points.column[i]});
    ASSERT_NE(it, clean_index.end());
    const size_t j = it->second;
    ASSERT_EQ(noisy.points.x[i], clean.points.x[j]);
    ASSERT_EQ(noisy.points.y[i], clean.points.y[j]);
    ASSERT_EQ(noisy.points.z[i], clean.points.z[j]);
    ASSERT_EQ(noisy.points.intensity[i], clean.points.intensity[j]);
    ASSERT_EQ(noisy.labels[i], clean.labels[j]);
    ++untouched;
  }
  // 1 % outliers, and mixed pixels only at the room's edges.
  EXPECT_NEAR(static_cast<double>(untouched) / static_cast<double>(clean.points.size()), 0.99,
              0.002);
}

TEST(ArtefactsTest, RangeNoiseHasItsSigma) {
  for (const auto& [fixed, per_m] : {std::pair(0.005, 0.0), std::pair(0.0, 1e-3)}) {
    SurveyOptions options = RoomSurvey();
    options.scanner.range_noise = fixed;
    options.scanner.range_noise_per_m = per_m;
    Scanned scanned;
    ASSERT_NO_FATAL_FAILURE(ScanRoom(options, &scanned));
    const CollectingSink::Scan& scan = scanned.scan();
    const ScanGrid grid(options.scanner);
    double sum = 0, sum2 = 0;
    for (size_t i = 0; i < scan.points.size(); ++i) {
      const double truth = RoomRange(
          scanned.origin(),
          WorldDirection(grid, scan.info.pose, scan.points.row[i], scan.points.column[i]));
      // In units of the expected sigma, the error is a standard normal.
      const double z = (Range(scan.points, i) - truth) / (fixed + per_m * truth);
      sum += z;
      sum2 += z * z;
    }
    const auto n = static_cast<double>(scan.points.size());
    EXPECT_NEAR(sum / n, 0, 0.02) << fixed << " + " << per_m;
    EXPECT_NEAR(std::sqrt(sum2 / n), 1, 0.03) << fixed << " + " << per_m;
  }
}

}  // namespace
}  // namespace scanforge::simulate
