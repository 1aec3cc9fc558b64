// One scan of a small closed room with a level floor at z = 0, where every expectation is exact.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/simulate/collecting_sink.h"
#include "tools/simulate/scan_grid.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {
namespace {

constexpr double kDegrees = M_PI / 180;

SurveyOptions RoomSurvey(double length, double width, double height) {
  SurveyOptions options;
  options.scene = WarehouseOptions::EmptyRoom(length, width, height);
  options.scanner.step_mrad = 10;
  options.stations.positions = {{length * 0.4, width * 0.45}};
  return options;
}

struct Scanned {
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = absl::UnknownError("not run");
};

void Scan(const SurveyOptions& options, Scanned* out) {
  out->survey = SimulateSurvey(options, out->sink);
  ASSERT_TRUE(out->survey.ok()) << out->survey.status();
  ASSERT_EQ(out->sink.scans.size(), 1u);
}

TEST(ScannerTest, GridHasTheStepsOfItsFieldOfView) {
  ScannerOptions options;
  options.step_mrad = 10;
  const ScanGrid grid(options);
  // 150 degrees of elevation in 10 mrad steps, both ends included; the circle in 628 columns.
  EXPECT_EQ(grid.rows(), static_cast<int64_t>(std::floor(150 * kDegrees / 0.01)) + 1);
  EXPECT_EQ(grid.columns(), 628);
  EXPECT_NEAR(grid.Elevation(0), M_PI / 2, 1e-12);
  EXPECT_GE(grid.Elevation(grid.rows() - 1), -60 * kDegrees);
  EXPECT_LT(grid.Elevation(grid.rows() - 1), -60 * kDegrees + 0.01);
}

TEST(ScannerTest, ClosedRoomReturnsEveryRayAndFloorPointsLieOnTheFloor) {
  SurveyOptions options = RoomSurvey(12, 9, 4);
  // Without the grazing-angle cut-off and the near limit every ray of a closed room returns.
  options.scanner.max_incidence_deg = 90;
  options.scanner.min_range = 0;
  Scanned scanned;
  Scan(options, &scanned);
  const CollectingSink::Scan& scan = scanned.sink.scans[0];
  const ScanGrid grid(options.scanner);
  EXPECT_EQ(scan.info.rows, grid.rows());
  EXPECT_EQ(scan.info.columns, grid.columns());
  EXPECT_EQ(static_cast<int64_t>(scan.points.size()), grid.rays());
  EXPECT_EQ(scanned.survey->scans[0].rays, grid.rays());
  EXPECT_TRUE(scan.ended);
  EXPECT_TRUE(scanned.sink.finished);

  const Pose& pose = scan.info.pose;
  const Station& station = scanned.survey->stations[0];
  EXPECT_NEAR(station.origin.z(), 1.5, 1e-12);
  EXPECT_TRUE(pose.translation.isApprox(station.origin));
  int floor_points = 0;
  double sum = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector3d local(scan.points.x[i], scan.points.y[i], scan.points.z[i]);
    const Eigen::Vector3d world = pose.Apply(local);
    const auto label = static_cast<Label>(scan.labels[i]);
    ASSERT_TRUE(label == Label::kFloor || label == Label::kWall || label == Label::kCeiling);
    ASSERT_GE(scan.points.intensity[i], 0.0f);
    ASSERT_LE(scan.points.intensity[i], 1.0f);
    if (label != Label::kFloor) continue;
    ++floor_points;
    // 5 sigma of the range noise, projected on z it can only shrink.
    const double sigma =
        options.scanner.range_noise + options.scanner.range_noise_per_m * local.norm();
    ASSERT_NEAR(world.z(), scanned.survey->warehouse.FloorHeight(world.x(), world.y()), 5 * sigma)
        << "point " << i;
    sum += world.z();
  }
  EXPECT_GT(floor_points, 10000);
  EXPECT_NEAR(sum / floor_points, 0.0, 1e-4);  // unbiased
}

TEST(ScannerTest, PointsFollowTheirRowAndColumn) {
  Scanned scanned;
  Scan(RoomSurvey(12, 9, 4), &scanned);
  const CollectingSink::Scan& scan = scanned.sink.scans[0];
  const ScanGrid grid(RoomSurvey(12, 9, 4).scanner);
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const Eigen::Vector3d p(scan.points.x[i], scan.points.y[i], scan.points.z[i]);
    ASSERT_LT((p.normalized() - grid.Direction(scan.points.row[i], scan.points.column[i])).norm(),
              1e-9);
  }
  // Column by column, rows ascending: the order structured formats (PTX) expect.
  for (size_t i = 1; i < scan.points.size(); ++i) {
    const bool same_column = scan.points.column[i] == scan.points.column[i - 1];
    ASSERT_TRUE(same_column ? scan.points.row[i] > scan.points.row[i - 1]
                            : scan.points.column[i] > scan.points.column[i - 1]);
  }
}

TEST(ScannerTest, BlindConeUnderTheTripodHasNoPoints) {
  Scanned scanned;
  Scan(RoomSurvey(12, 9, 4), &scanned);
  const CollectingSink::Scan& scan = scanned.sink.scans[0];
  double lowest = M_PI;
  double nearest_floor = 1e9;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const double horizontal = std::hypot(scan.points.x[i], scan.points.y[i]);
    lowest = std::min(lowest, std::atan2(scan.points.z[i], horizontal));
    if (static_cast<Label>(scan.labels[i]) == Label::kFloor) {
      nearest_floor = std::min(nearest_floor, horizontal);
    }
  }
  EXPECT_GE(lowest, -60 * kDegrees - 1e-9);
  EXPECT_LT(lowest, -60 * kDegrees + 0.01);
  // The cone's foot on the floor: 1.5 m * tan(30 degrees) around the station.
  EXPECT_GT(nearest_floor, 1.5 * std::tan(30 * kDegrees) - 0.005);
  EXPECT_LT(nearest_floor, 1.5 * std::tan(30 * kDegrees) + 0.05);
}

TEST(ScannerTest, NothingBeyondTheRangeLimit) {
  SurveyOptions options = RoomSurvey(60, 40, 10);
  options.scanner.max_range = 15;
  Scanned scanned;
  Scan(options, &scanned);
  const CollectingSink::Scan& scan = scanned.sink.scans[0];
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const double range =
        std::sqrt(scan.points.x[i] * scan.points.x[i] + scan.points.y[i] * scan.points.y[i] +
                  scan.points.z[i] * scan.points.z[i]);
    ASSERT_LT(range, 15 + 5 * (0.001 + 15e-5));
  }
  // The walls are 24-36 m away, so only rows steep enough to meet the floor (1.5 m below) or
  // the ceiling (8.5 m above) within 15 m return, every column of them. Rows at the limit may
  // go either way with the noise.
  const ScanGrid grid(options.scanner);
  int64_t returning_rows = 0;
  for (int64_t r = 0; r < grid.rows(); ++r) {
    const double s = std::sin(grid.Elevation(r));
    if ((s > 0 && 8.5 / s < 15) || (s < 0 && 1.5 / -s < 15)) ++returning_rows;
  }
  EXPECT_NEAR(static_cast<double>(scan.points.size()),
              static_cast<double>(returning_rows * grid.columns()), 2.0 * grid.columns());
}

TEST(ScannerTest, GrazingAndNearRaysAreDropped) {
  SurveyOptions options = RoomSurvey(60, 40, 10);
  options.scanner.max_incidence_deg = 80;
  Scanned scanned;
  Scan(options, &scanned);
  const CollectingSink::Scan& scan = scanned.sink.scans[0];
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (static_cast<Label>(scan.labels[i]) != Label::kFloor) continue;
    // On the floor the incidence is the angle from the vertical: beyond 1.5 m * tan(80) none.
    ASSERT_LT(std::hypot(scan.points.x[i], scan.points.y[i]), 1.5 * std::tan(80 * kDegrees) + 0.01);
  }
}

}  // namespace
}  // namespace scanforge::simulate
