// Residual tilt and registration error: the points stay in the true scan frame, the pose written
// with them is off.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/simulate/collecting_sink.h"
#include "tools/simulate/survey.h"

namespace scanforge::simulate {
namespace {

constexpr double kDegrees = M_PI / 180;

// A 40 x 30 m room with a level floor: far floor points show a tilt best.
SurveyOptions RoomSurvey(int stations) {
  SurveyOptions options;
  options.scene = WarehouseOptions::EmptyRoom(40, 30, 6);
  options.scanner.step_mrad = 10;
  options.stations.count = stations;
  return options;
}

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.inverse() * b).angle();
}

TEST(PoseErrorsTest, TiltMovesFarFloorPointsByRangeTimesTanTilt) {
  SurveyOptions options = RoomSurvey(1);
  options.scanner.max_tilt_deg = 0.05;
  CollectingSink sink;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, sink);
  ASSERT_TRUE(survey.ok()) << survey.status();
  const Station& station = survey->stations[0];
  const double tilt = Eigen::AngleAxisd(station.tilt).angle();
  EXPECT_GT(tilt, 0);
  EXPECT_LE(tilt, 0.05 * kDegrees + 1e-12);
  // The tilt is about a horizontal axis.
  EXPECT_NEAR(Eigen::AngleAxisd(station.tilt).axis().z(), 0, 1e-9);

  const CollectingSink::Scan& scan = sink.scans[0];
  // The written pose is level: yaw and origin only.
  EXPECT_LT(AngleBetween(scan.info.pose.rotation, Eigen::Quaterniond(Eigen::AngleAxisd(
                                                      station.yaw, Eigen::Vector3d::UnitZ()))),
            1e-12);
  const Pose truth = station.TruePose();
  // The written floor is a plane z = a dx + b dy + c about the station, fitted by least squares.
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  int far_points = 0;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (static_cast<Label>(scan.labels[i]) != Label::kFloor) continue;
    const Eigen::Vector3d local(scan.points.x[i], scan.points.y[i], scan.points.z[i]);
    const double sigma =
        options.scanner.range_noise + options.scanner.range_noise_per_m * local.norm();
    // With the true pose the floor is where it is.
    ASSERT_NEAR(truth.Apply(local).z(), 0, 5 * sigma) << "point " << i;
    const Eigen::Vector3d written = scan.info.pose.Apply(local);
    const Eigen::Vector2d offset = (written - station.origin).head<2>();
    const double d = offset.norm();
    // With the level pose it is off by up to d * tan(tilt), depending on the azimuth.
    ASSERT_LE(std::abs(written.z()), d * std::tan(tilt) + 5 * sigma) << "point " << i;
    if (d < 10) continue;
    ++far_points;
    const Eigen::Vector3d row(offset.x(), offset.y(), 1);
    normal += row * row.transpose();
    rhs += row * written.z();
  }
  EXPECT_GT(far_points, 1000);
  const Eigen::Vector3d plane = normal.ldlt().solve(rhs);
  EXPECT_NEAR(plane.head<2>().norm(), std::tan(tilt), 0.03 * std::tan(tilt));
}

TEST(PoseErrorsTest, RegistrationErrorMovesWrittenPosesWithinTheBoundsOnly) {
  SurveyOptions options = RoomSurvey(4);
  CollectingSink exact;
  ASSERT_TRUE(SimulateSurvey(options, exact).ok());
  options.max_registration_shift = 0.002;
  options.max_registration_turn_deg = 0.005;
  CollectingSink registered;
  absl::StatusOr<SurveyResult> survey = SimulateSurvey(options, registered);
  ASSERT_TRUE(survey.ok()) << survey.status();
  ASSERT_EQ(registered.scans.size(), 4u);
  double largest_shift = 0, largest_turn = 0;
  for (size_t s = 0; s < registered.scans.size(); ++s) {
    const Station& station = survey->stations[s];
    const Pose& pose = registered.scans[s].info.pose;
    const double shift = (pose.translation - station.origin).norm();
    const double turn =
        AngleBetween(pose.rotation,
                     Eigen::Quaterniond(Eigen::AngleAxisd(station.yaw, Eigen::Vector3d::UnitZ())));
    EXPECT_LE(shift, 0.002 + 1e-12) << "scan " << s;
    EXPECT_LE(turn, 0.005 * kDegrees + 1e-12) << "scan " << s;
    largest_shift = std::max(largest_shift, shift);
    largest_turn = std::max(largest_turn, turn);
    EXPECT_TRUE(pose.translation == station.registered.translation);
    // The points are the exact survey's: only the registration is off.
    const CollectingSink::Scan& a = exact.scans[s];
    const CollectingSink::Scan& b = registered.scans[s];
    EXPECT_TRUE(a.points.x == b.points.x && a.points.y == b.points.y && a.points.z == b.points.z)
        << "scan " << s;
    EXPECT_TRUE(a.labels == b.labels) << "scan " << s;
  }
  EXPECT_GT(largest_shift, 0);
  EXPECT_GT(largest_turn, 0);
}

}  // namespace
}  // namespace scanforge::simulate
